cmake_minimum_required(VERSION 3.25)
project(hoverlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HOVERLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOVERLAB_BENCHMARKS "Build the benchmarks in tests/bench" ON)

include(cmake/warnings.cmake)

# Unity builds: several sources per compiler run, so the heavy headers (CLI11's inline
# implementation, Eigen, Ceres, nlohmann/json, gtest) are compiled once per batch instead of once
# per file. Clean builds (CI) get faster; incremental ones recompile a whole batch, so turn it off
# while editing one file at a time.
option(HOVERLAB_UNITY_BUILD "Compile sources in batches (of 8, or one per target below)" ON)
if(HOVERLAB_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_subdirectory(core)
add_subdirectory(codecs)
add_subdirectory(calib)
add_subdirectory(tracking)
add_subdirectory(sim/model)
add_subdirectory(sim/flight)
add_subdirectory(sim/cfd)
add_subdirectory(sim/render)
add_subdirectory(fitting)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)

# One batch for the targets whose sources share most of their compiled code (CLI11's and
# nlohmann/json's inline functions, Eigen's and Ceres's solvers): each batch generates that code
# again. Measured under the sanitizers, each target's batches against one file of all its sources,
# compiled side by side: hoverlab 156 → 86 s, app_test 71 → 35 s, hoverlab_calib 92 → 68 s,
# calib_test 48 → 28 s, hoverlab_flight 80 → 64 s. The others gain nothing from it (hoverlab_cfd
# 168 → 176 s, flight_test 94 → 93 s, hoverlab_render 31 → 34 s) and keep their batches, which
# the two cores compile in parallel.
if(HOVERLAB_UNITY_BUILD)
  set_target_properties(hoverlab app_test hoverlab_calib calib_test hoverlab_flight PROPERTIES UNITY_BUILD_BATCH_SIZE 0)
endif()
