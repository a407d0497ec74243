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

find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Debian 12's OpenImageIO config lists /usr/include/opencv4 on its imported target even though
# nothing of OpenCV is needed to use it; CMake then refuses a missing include directory. Drop it.
find_package(OpenImageIO REQUIRED)
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

include(CTest)
include(Catch)

# One library per folder: every *.cpp except *_test.cpp; tests beside the code go into one
# Catch2 executable per folder.
function(glc_folder_library name)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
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
    target_link_libraries(${name}_test PRIVATE ${name} Catch2::Catch2WithMain)
    target_compile_definitions(${name}_test PRIVATE
      GLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLC_BINARY_DIR="${PROJECT_BINARY_DIR}")
    catch_discover_tests(${name}_test TEST_PREFIX "${name}: " PROPERTIES LABELS ${name})
  endif()
endfunction()

add_subdirectory(reference_impl)
add_subdirectory(harness)
add_subdirectory(tests)
