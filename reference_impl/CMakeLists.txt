glc_folder_library(glc_reference LINK glc_scene glm::glm)

# Lighting cost against the number of lights; run by hand, not a ctest test.
add_executable(glc_lighting_bench bench/lighting_bench.cpp)
target_link_libraries(glc_lighting_bench PRIVATE glc_reference Catch2::Catch2)

# The fast path's lane loops (lanes.h) vectorize under GCC's default cost model at -O3, not
# under -O2's very cheap one. Vectorizing keeps each element's IEEE operations; no flag here
# changes a floating-point result (docs/fast-reference.md "Identity").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(fast_lighting.cpp fast_fragments.cpp PROPERTIES
    COMPILE_OPTIONS "-O3")
endif()
