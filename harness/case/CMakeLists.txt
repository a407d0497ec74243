# The loader knows backends only as the names it is given (scene/backend_names.h).
glc_folder_library(glc_case LINK glc_scene glc_text yaml-cpp TEST_LINK glc_backends)

# The loader's libFuzzer target (GLC_FUZZ=ON, clang; tools/fuzz builds and runs it). It loads
# with the real catalog's vocabulary, as the loader's tests do.
if(GLC_FUZZ)
  add_executable(glc_case_fuzz fuzz/load_case_fuzz.cpp)
  target_link_libraries(glc_case_fuzz PRIVATE glc_case glc_backends)
  target_link_options(glc_case_fuzz PRIVATE -fsanitize=fuzzer)
endif()
