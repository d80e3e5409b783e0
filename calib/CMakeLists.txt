add_library(hoverlab_calib
  dlt.cpp
  pinhole.cpp
  calibration.cpp
  triangulation.cpp
  distortion.cpp
  frame_offsets.cpp
  image_origin.cpp
  dltdv_files.cpp
  reconstruction.cpp
  residual_summary.cpp
  point_tracks.cpp)
target_link_libraries(hoverlab_calib PUBLIC hoverlab_core Eigen3::Eigen Ceres::ceres)
hoverlab_target_defaults(hoverlab_calib)
