# Integration tests that drive build/glconform end to end (bad input corpus, CLI contracts).
file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(integration_tests)
  add_executable(glc_integration_test ${integration_tests})
  target_link_libraries(glc_integration_test PRIVATE glc_cli Catch2::Catch2WithMain)
  target_compile_definitions(glc_integration_test PRIVATE
    GLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    GLC_PROGRAM="$<TARGET_FILE:glconform>")
  add_dependencies(glc_integration_test glconform)
  catch_discover_tests(glc_integration_test TEST_PREFIX "integration: " PROPERTIES LABELS integration)
endif()

# One golden check (no GL) and one run on the Mesa backends per case file, labelled with the
# case's folder, so that `ctest -L spot` runs everything about spotlights and `ctest -L golden`
# every golden check. Each run writes its own report under build/ctest-runs/.
file(GLOB_RECURSE case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(case_file ${case_files})
  file(RELATIVE_PATH case_rel ${PROJECT_SOURCE_DIR}/cases ${case_file})
  string(REGEX REPLACE "\\.yaml$" "" case_name ${case_rel})
  get_filename_component(case_folder ${case_rel} DIRECTORY)
  if(case_folder STREQUAL "")
    set(case_folder cases)
  endif()
  add_test(NAME "golden: ${case_name}"
    COMMAND glconform goldens --check cases/${case_rel}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("golden: ${case_name}" PROPERTIES LABELS "${case_folder};golden")
  add_test(NAME "mesa: ${case_name}"
    COMMAND glconform run cases/${case_rel} --out ${PROJECT_BINARY_DIR}/ctest-runs/${case_name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("mesa: ${case_name}" PROPERTIES LABELS "${case_folder};mesa" TIMEOUT 300)
endforeach()

# Every C++ file as .clang-format says (docs/conventions.md); the check fails on the first
# difference.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME "format: clang-format --dry-run --Werror"
    COMMAND sh -c "git ls-files -z '*.cpp' '*.h' | xargs -0 '${CLANG_FORMAT}' --dry-run --Werror"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("format: clang-format --dry-run --Werror" PROPERTIES LABELS format)
endif()
