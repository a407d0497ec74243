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
