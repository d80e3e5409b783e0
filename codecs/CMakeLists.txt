include(${PROJECT_SOURCE_DIR}/cmake/opencv_subset.cmake)

# The codec module (codecs/codecs.h): OpenCV's image codecs and video backend in a shared object
# that hoverlab_codecs opens on first use, so that the ≈ 250 libraries behind them are not loaded at
# every start. It sits beside the hoverlab executable; test binaries find it by its build path.
add_library(hoverlab_opencv_codecs MODULE opencv_codecs.cpp)
target_link_libraries(hoverlab_opencv_codecs PRIVATE hoverlab_core ${OPENCV_SUBSET_LIBRARIES} ${OPENCV_CODEC_LIBRARIES})
target_include_directories(hoverlab_opencv_codecs SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
set_target_properties(hoverlab_opencv_codecs PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app PREFIX lib)
hoverlab_target_defaults(hoverlab_opencv_codecs)

add_library(hoverlab_codecs codec_loader.cpp)
target_link_libraries(hoverlab_codecs PUBLIC hoverlab_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(hoverlab_codecs PRIVATE HOVERLAB_CODECS_MODULE_PATH="$<TARGET_FILE:hoverlab_opencv_codecs>")
# Whatever links the loader has the module built beside it.
add_dependencies(hoverlab_codecs hoverlab_opencv_codecs)
hoverlab_target_defaults(hoverlab_codecs)
