add_library(hoverlab_cfd
  grid.cpp
  flow_state.cpp
  multigrid.cpp
  boundary.cpp
  momentum.cpp
  diagnostics.cpp
  initial_conditions.cpp
  case_file.cpp
  body_meshes.cpp
  checkpoint.cpp
  vtk_output.cpp
  projection.cpp
  location_grid.cpp
  ray_parity.cpp
  closest_point.cpp
  ghost_cells.cpp
  surface_forces.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(hoverlab_cfd PUBLIC hoverlab_model OpenMP::OpenMP_CXX)
hoverlab_target_defaults(hoverlab_cfd)
