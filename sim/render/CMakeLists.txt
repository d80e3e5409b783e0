# MathGL's exported CMake target lists every library its build saw (libltdl, libcurl, hdf4, ...)
# as link dependencies, most of them -dev packages nobody installs; the shared libmgl.so already
# names what it needs, so we link it directly. OpenCV comes as Debian's per-module packages
# (core, imgproc, imgcodecs, videoio), which carry no CMake or pkg-config files of their own.
find_library(MGL_LIBRARY mgl REQUIRED)
find_path(MGL_INCLUDE_DIR mgl2/mgl.h REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs videoio)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND OPENCV_SUBSET_LIBRARIES ${OPENCV_${module}_LIBRARY})
endforeach()
set(OPENCV_SUBSET_LIBRARIES ${OPENCV_SUBSET_LIBRARIES} PARENT_SCOPE)
set(OPENCV_INCLUDE_DIR ${OPENCV_INCLUDE_DIR} PARENT_SCOPE)

add_library(hoverlab_render
  line_plot.cpp
  moth_scene.cpp
  gl_camera.cpp
  grey_image.cpp
  osmesa_renderer.cpp
  camera_rig.cpp
  video_writer.cpp
  synthetic_trial.cpp)
target_link_libraries(hoverlab_render PUBLIC hoverlab_core hoverlab_model hoverlab_calib
                                      PRIVATE ${MGL_LIBRARY} PkgConfig::OSMESA ${OPENCV_SUBSET_LIBRARIES})
target_include_directories(hoverlab_render SYSTEM PRIVATE ${MGL_INCLUDE_DIR} ${OPENCV_INCLUDE_DIR})
hoverlab_target_defaults(hoverlab_render)
