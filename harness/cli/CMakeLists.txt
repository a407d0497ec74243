glc_folder_library(glc_cli LINK glc_case glc_backends glc_compare glc_report glc_image glfw)
target_compile_definitions(glc_cli PRIVATE GLC_VERSION="${PROJECT_VERSION}"
  GLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(glconform ${PROJECT_SOURCE_DIR}/harness/glconform_main.cpp)
target_link_libraries(glconform PRIVATE glc_cli)
set_target_properties(glconform PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
