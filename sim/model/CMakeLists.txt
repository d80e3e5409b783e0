add_library(hoverlab_model
  fourier.cpp
  moth_model.cpp
  body_shape.cpp
  mass_properties.cpp
  mesh.cpp
  moth_meshes.cpp)
target_link_libraries(hoverlab_model PUBLIC hoverlab_core Eigen3::Eigen)
hoverlab_target_defaults(hoverlab_model)
