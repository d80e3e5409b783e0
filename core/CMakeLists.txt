add_library(hoverlab_core
  csv.cpp
  csv_writer.cpp
  atomic_output.cpp)
target_include_directories(hoverlab_core PUBLIC ${PROJECT_SOURCE_DIR})
hoverlab_target_defaults(hoverlab_core)
