add_library(hoverlab_fitting)
# Controller gains, latencies and the perturbation from measured kinematics (issue 6).
target_sources(hoverlab_fitting PRIVATE measured_pitch.cpp controller_fit.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(hoverlab_fitting PRIVATE OpenMP::OpenMP_CXX)
target_link_libraries(hoverlab_fitting PUBLIC hoverlab_flight hoverlab_core Ceres::ceres)
hoverlab_target_defaults(hoverlab_fitting)
