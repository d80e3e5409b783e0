add_library(hoverlab_cfd
  grid.cpp
  flow_state.cpp
  multigrid.cpp
  multigrid_krylov.cpp
  poisson_solver.cpp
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
  image_point_system.cpp
  ghost_cells.cpp
  surface_forces.cpp
  rigid_motion.cpp
  triangle_bvh.cpp
  moving_body.cpp
  moving_surface_forces.cpp
  moth_bodies.cpp
  six_dof_dynamics.cpp
  rigid_body_coupling.cpp
  moth_case.cpp
  moth_flow.cpp
  cfd_derivatives.cpp
  cfd_trim.cpp
  momentum_balance.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(hoverlab_cfd PUBLIC hoverlab_model hoverlab_flight OpenMP::OpenMP_CXX)
hoverlab_target_defaults(hoverlab_cfd)
# HYPRE's Struct PFMG as an alternative Poisson solver ("poisson": {"solver": "hypre"}), with the
# MPI it needs; only this library links them (DESIGN.md §2). Only MPI's C API is used.
option(HOVERLAB_HYPRE "Build the HYPRE Struct Poisson solver into hoverlab_cfd" ON)
if(HOVERLAB_HYPRE)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre REQUIRED)
  find_library(HYPRE_LIBRARY HYPRE REQUIRED)
  target_sources(hoverlab_cfd PRIVATE hypre_poisson.cpp)
  target_include_directories(hoverlab_cfd SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(hoverlab_cfd PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
  target_compile_definitions(hoverlab_cfd PUBLIC HOVERLAB_HAVE_HYPRE)
endif()
