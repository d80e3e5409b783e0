# OpenCV comes as Debian's per-module packages (core, imgproc, imgcodecs, videoio), which carry no
# CMake or pkg-config files of their own (those are in libopencv-dev, with 590 MB of modules we
# do not use). This finds the four modules; include() it where they are needed.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(OPENCV_SUBSET_LIBRARIES "")
foreach(module core imgproc imgcodecs videoio)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND OPENCV_SUBSET_LIBRARIES ${OPENCV_${module}_LIBRARY})
endforeach()
