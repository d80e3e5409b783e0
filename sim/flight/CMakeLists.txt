add_library(hoverlab_flight)
# Aerodynamics: the derivatives file, quasi-steady blade elements, trim, derivatives (issue 4).
target_sources(hoverlab_flight PRIVATE
  aero_derivatives.cpp
  quasi_steady.cpp
  trim.cpp
  derivatives.cpp)
# Reduced longitudinal dynamics, controllers, sweeps (issue 5).
target_sources(hoverlab_flight PRIVATE
  reduced_model.cpp
  controller.cpp
  stability_measure.cpp
  flight_run.cpp
  delay_roots.cpp
  linearisation.cpp
  scenario.cpp
  sweep.cpp
  map_agreement.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(hoverlab_flight PRIVATE OpenMP::OpenMP_CXX)
target_link_libraries(hoverlab_flight PUBLIC hoverlab_model Ceres::ceres)
hoverlab_target_defaults(hoverlab_flight)
