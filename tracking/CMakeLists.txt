find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

add_library(hoverlab_tracking
  gap_filling.cpp
  smoothing.cpp
  half_strokes.cpp
  lab_frame.cpp
  stroke_plane.cpp
  wing_angles.cpp
  kinematics.cpp
  kinematics_files.cpp
  trial.cpp)
target_link_libraries(hoverlab_tracking PUBLIC hoverlab_calib PkgConfig::GSL)
hoverlab_target_defaults(hoverlab_tracking)
