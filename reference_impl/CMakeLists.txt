glc_folder_library(glc_reference LINK glc_scene glm::glm)

# Lighting cost against the number of lights; run by hand, not a ctest test.
add_executable(glc_lighting_bench bench/lighting_bench.cpp)
target_link_libraries(glc_lighting_bench PRIVATE glc_reference Catch2::Catch2)
