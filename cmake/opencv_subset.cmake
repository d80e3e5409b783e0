# OpenCV comes as Debian's per-module packages (core, imgproc, imgcodecs, videoio), which carry no
# CMake or pkg-config files of their own (those are in libopencv-dev, with 590 MB of modules we
# do not use). This finds the four modules; include() it where they are needed.
# OPENCV_SUBSET_LIBRARIES: core and imgproc, for the libraries. OPENCV_CODEC_LIBRARIES: imgcodecs
# and videoio, only for the codec module (codecs/codecs.h) and tests that read images themselves.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(OPENCV_SUBSET_LIBRARIES "")
set(OPENCV_CODEC_LIBRARIES "")
foreach(module core imgproc imgcodecs videoio)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  if(module MATCHES "^(core|imgproc)$")
    list(APPEND OPENCV_SUBSET_LIBRARIES ${OPENCV_${module}_LIBRARY})
  else()
    list(APPEND OPENCV_CODEC_LIBRARIES ${OPENCV_${module}_LIBRARY})
  endif()
endforeach()
