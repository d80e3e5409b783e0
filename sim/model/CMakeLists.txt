add_library(hoverlab_model
  fourier.cpp
  moth_model.cpp
  mass_properties.cpp)
target_link_libraries(hoverlab_model PUBLIC hoverlab_core Eigen3::Eigen)
hoverlab_target_defaults(hoverlab_model)
