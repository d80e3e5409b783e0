add_executable(hoverlab
  main.cpp
  calibrate_command.cpp
  reconstruct_command.cpp
  camera_command.cpp
  kinematics_command.cpp
  trim_command.cpp
  derivatives_command.cpp
  figure_command.cpp
  mesh_command.cpp
  cfd_command.cpp
  cfd_moth_run.cpp
  simulate_command.cpp
  flight_figures.cpp
  sweep_command.cpp
  mpi_world.cpp
  synth_command.cpp
  track_command.cpp
  fit_command.cpp
  replay_command.cpp
  replay_figures.cpp
  dispatch.cpp)
target_link_libraries(hoverlab PRIVATE hoverlab_fitting hoverlab_cfd hoverlab_calib hoverlab_tracking hoverlab_render hoverlab_flight CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
target_compile_definitions(hoverlab PRIVATE HOVERLAB_VERSION="${PROJECT_VERSION}")
hoverlab_target_defaults(hoverlab)
# MPI only to spread a sweep's cells over the ranks of `mpirun -np N` (app/mpi_world.h); the
# libraries stay free of it (DESIGN.md §2). Only MPI's C API is used; its deprecated C++ bindings
# are skipped.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(hoverlab PRIVATE MPI::MPI_CXX)
