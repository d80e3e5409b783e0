# MathGL's exported CMake target lists every library its build saw (libltdl, libcurl, hdf4, ...)
# as link dependencies, most of them -dev packages nobody installs; the shared libmgl.so already
# names what it needs, so we link it directly.
find_library(MGL_LIBRARY mgl REQUIRED)
find_path(MGL_INCLUDE_DIR mgl2/mgl.h REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(hoverlab_render
  line_plot.cpp
  heat_map.cpp
  moth_scene.cpp
  gl_camera.cpp
  grey_image.cpp
  osmesa_renderer.cpp
  camera_rig.cpp
  video_writer.cpp
  synthetic_trial.cpp
  isosurface.cpp
  replay_views.cpp)
target_link_libraries(hoverlab_render PUBLIC hoverlab_core hoverlab_codecs hoverlab_model hoverlab_calib
                                      PRIVATE ${MGL_LIBRARY} PkgConfig::OSMESA)
target_include_directories(hoverlab_render SYSTEM PRIVATE ${MGL_INCLUDE_DIR})
hoverlab_target_defaults(hoverlab_render)
