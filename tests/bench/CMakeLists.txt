find_package(benchmark REQUIRED)
add_executable(reconstruct_bench reconstruct_bench.cpp)
target_link_libraries(reconstruct_bench PRIVATE hoverlab_test_support benchmark::benchmark)
hoverlab_target_defaults(reconstruct_bench)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE hoverlab_render hoverlab_test_support benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(render_bench)

add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE hoverlab_flight benchmark::benchmark)
target_compile_definitions(sweep_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(sweep_bench)

# hoverlab_cfd: time per step and per cell-step, its split, and memory per cell.
add_executable(cfd_bench cfd_bench.cpp)
target_link_libraries(cfd_bench PRIVATE hoverlab_cfd benchmark::benchmark)
target_compile_definitions(cfd_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(cfd_bench)

add_executable(periodic_bench periodic_bench.cpp)
target_link_libraries(periodic_bench PRIVATE hoverlab_flight benchmark::benchmark)
target_compile_definitions(periodic_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(periodic_bench)

# hoverlab_fitting: a complete controller fit with its multi-start (goal ≤ 5 s).
add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE hoverlab_fitting benchmark::benchmark)
target_compile_definitions(fit_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(fit_bench)

# The flying moth in the CFD (issue 8): wall time per wingbeat of the fixed-body hover case.
add_executable(moth_hover_bench moth_hover_bench.cpp)
target_link_libraries(moth_hover_bench PRIVATE hoverlab_cfd benchmark::benchmark)
target_compile_definitions(moth_hover_bench PRIVATE HOVERLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hoverlab_target_defaults(moth_hover_bench)
