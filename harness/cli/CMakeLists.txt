glc_folder_library(glc_cli LINK glc_case glc_backends glc_compare glc_report glc_image glfw)
target_compile_definitions(glc_cli PRIVATE GLC_VERSION="${PROJECT_VERSION}"
  GLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(glconform ${PROJECT_SOURCE_DIR}/harness/glconform_main.cpp)
target_link_libraries(glconform PRIVATE glc_cli)
set_target_properties(glconform PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The child of every isolated render. It never writes a PNG, so --as-needed (set for every
# target at the top level) keeps OpenImageIO and its ~250 shared libraries out of it; that
# halves the cost of a Mesa render.
add_executable(glconform-worker ${PROJECT_SOURCE_DIR}/harness/worker_main.cpp)
target_link_libraries(glconform-worker PRIVATE glc_cli)
set_target_properties(glconform-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(glconform glconform-worker)
