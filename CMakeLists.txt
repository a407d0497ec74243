cmake_minimum_required(VERSION 3.25)
project(glconform VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Every program and test links only the shared libraries it calls: a test that never writes a
# PNG then starts without OpenImageIO's ~250 libraries (0.34 s a start here), and ctest starts
# each test case as its own process.
add_link_options(LINKER:--as-needed)
if("$ENV{CI}" STREQUAL "true")
  add_compile_options(-Werror)
endif()

# Sanitizers and fuzzing (docs/fuzzing-and-sanitizers.md). GLC_SANITIZE lists the sanitizers
# every target is built with (`address,undefined`; ON means that list); a report ends the
# program, so it fails the test that met it. With AddressSanitizer, whose shadow memory alone
# reserves terabytes of address space, no RLIMIT_AS or RLIMIT_DATA bound can hold: the build
# defines GLC_ADDRESS_SANITIZER, and the isolation code bounds a worker's memory with ASan's
# hard_rss_limit_mb instead (harness/isolation/child_process.h).
set(GLC_SANITIZE "" CACHE STRING "Sanitizers to build every target with, e.g. address,undefined")
if(GLC_SANITIZE STREQUAL "ON")
  set(GLC_SANITIZE "address,undefined")
endif()
if(GLC_SANITIZE)
  add_compile_options(-fsanitize=${GLC_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GLC_SANITIZE})
  # Under the sanitizers' instrumentation GCC 12's -Wmaybe-uninitialized fires inside libstdc++'s
  # <regex> (std::function members of its _StateT), which -Werror would turn into errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  if(GLC_SANITIZE MATCHES "address")
    add_compile_definitions(GLC_ADDRESS_SANITIZER)
  endif()
endif()
# GLC_FUZZ builds the case loader's libFuzzer target, glc_case_fuzz (harness/case/fuzz/); clang
# only, normally with GLC_SANITIZE=address,undefined (tools/fuzz does both).
option(GLC_FUZZ "Build the case loader's libFuzzer target (needs clang)" OFF)
if(GLC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLC_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is "
      "part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)

# Mesa is opened at run time (harness/backends/dynamic_library.h), never linked: the build needs
# only the headers of GL/gl.h, GL/osmesa.h and EGL/egl.h, which these pkg-config modules stand
# for (libgl-dev, libosmesa6-dev, libegl-dev). CMake's FindOpenGL would also demand libOpenGL.so
# (libopengl-dev), a library nothing here links.
pkg_check_modules(MESA_HEADERS REQUIRED gl osmesa egl)

# OpenImageIO through its pkg-config file, not its CMake package config: Debian 12's config
# declares the command-line tools (iconvert, idiff, iv...) as imported targets and stops the
# configure step when openimageio-tools, which pulls in Qt 5, is not installed; it also lists
# /usr/include/opencv4 as an include directory of the library. The .pc file names exactly the
# two libraries and the include directory.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

include(CTest)
include(Catch)

# One library per folder: every *.cpp except *_test.cpp; tests beside the code go into one
# Catch2 executable per folder, which may link more than the library does (TEST_LINK: e.g. the
# case loader's tests load cases with the real backend catalog's names).
function(glc_folder_library name)
  cmake_parse_arguments(ARG "" "" "LINK;TEST_LINK" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "_test\\.cpp$")
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_LINK})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARG_LINK})
  endif()
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(tests)
    add_executable(${name}_test ${tests})
    target_link_libraries(${name}_test PRIVATE ${name} ${ARG_TEST_LINK} Catch2::Catch2WithMain)
    target_compile_definitions(${name}_test PRIVATE
      GLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLC_BINARY_DIR="${PROJECT_BINARY_DIR}")
    catch_discover_tests(${name}_test TEST_PREFIX "${name}: " PROPERTIES LABELS ${name})
  endif()
endfunction()

add_subdirectory(scene)
add_subdirectory(reference_impl)
add_subdirectory(ground_truth)
add_subdirectory(harness)
add_subdirectory(tests)
