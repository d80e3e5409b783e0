find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
include(${PROJECT_SOURCE_DIR}/cmake/opencv_subset.cmake)

add_library(hoverlab_tracking
  gap_filling.cpp
  smoothing.cpp
  half_strokes.cpp
  lab_frame.cpp
  stroke_plane.cpp
  wing_angles.cpp
  kinematics.cpp
  kinematics_files.cpp
  trial.cpp
  video_source.cpp
  cine_video_source.cpp
  point_tracker.cpp
  wingtip_finder.cpp)
target_link_libraries(hoverlab_tracking PUBLIC hoverlab_calib hoverlab_codecs PkgConfig::GSL PRIVATE ${OPENCV_SUBSET_LIBRARIES})
target_include_directories(hoverlab_tracking SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
hoverlab_target_defaults(hoverlab_tracking)
