# The folders in data-flow order: each is one library (glc_folder_library) that links only
# folders above it in this list.
add_subdirectory(text)
add_subdirectory(image)
add_subdirectory(case)
add_subdirectory(compare)
add_subdirectory(backends)
add_subdirectory(builtins)
add_subdirectory(isolation)
add_subdirectory(report)
add_subdirectory(suite)
add_subdirectory(grade)
add_subdirectory(bench)
add_subdirectory(stability)
add_subdirectory(explore)
add_subdirectory(coverage)
add_subdirectory(view)
add_subdirectory(cli)

add_executable(glconform glconform_main.cpp)
target_link_libraries(glconform PRIVATE glc_cli)
set_target_properties(glconform PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The child of every isolated render (harness/isolation/worker.h). It never writes a PNG, so
# --as-needed (set for every target at the top level) keeps OpenImageIO and its ~250 shared
# libraries out of it; that halves the cost of a Mesa render.
add_executable(glconform-worker worker_main.cpp)
target_link_libraries(glconform-worker PRIVATE glc_isolation)
set_target_properties(glconform-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(glconform glconform-worker)
