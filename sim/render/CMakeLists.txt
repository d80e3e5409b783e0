# MathGL's exported CMake target lists every library its build saw (libltdl, libcurl, hdf4, ...)
# as link dependencies, most of them -dev packages nobody installs; the shared libmgl.so already
# names what it needs, so we link it directly.
find_library(MGL_LIBRARY mgl REQUIRED)
find_path(MGL_INCLUDE_DIR mgl2/mgl.h REQUIRED)
add_library(hoverlab_render line_plot.cpp)
target_link_libraries(hoverlab_render PUBLIC hoverlab_core PRIVATE ${MGL_LIBRARY})
target_include_directories(hoverlab_render SYSTEM PRIVATE ${MGL_INCLUDE_DIR})
hoverlab_target_defaults(hoverlab_render)
