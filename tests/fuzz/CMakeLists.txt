# libFuzzer targets for the trajectory loaders and the native-FDM packet parser: a separate, small CMake project (so the
# main build is untouched) that builds skylit_sim with clang, ASan and UBSan, and one
# fuzz_<loader> executable per loader. Off unless SKYLIT_FUZZ=ON; tests/fuzz/run.sh
# configures, builds and runs them. Needs clang (14 is what the project installs).
cmake_minimum_required(VERSION 3.25)
project(skylit_fuzz LANGUAGES CXX)
option(SKYLIT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT SKYLIT_FUZZ)
  message(STATUS "skylit_fuzz: SKYLIT_FUZZ is OFF, nothing to build")
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "skylit_fuzz: libFuzzer needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SKYLIT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
list(APPEND CMAKE_MODULE_PATH "${SKYLIT_ROOT}/cmake" "/usr/share/cmake/geographiclib")
include(SkylitWarnings)
find_package(glm CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
# Instrument everything, including the library under test; link libFuzzer's main only
# into the targets.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
add_subdirectory(${SKYLIT_ROOT}/sim sim)
foreach(loader acmi acmi_zip igc gpx csv detect)
  add_executable(fuzz_${loader} fuzz_trajectory.cpp)
  string(TOUPPER ${loader} upper)
  target_compile_definitions(fuzz_${loader} PRIVATE SKYLIT_FUZZ_${upper}=1)
  target_link_libraries(fuzz_${loader} PRIVATE skylit::sim)
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
  skylit_target_defaults(fuzz_${loader})
endforeach()
# The native-FDM packet parser and the live pose buffer (docs/live-input.md).
add_executable(fuzz_net_fdm fuzz_net_fdm.cpp)
target_link_libraries(fuzz_net_fdm PRIVATE skylit::sim)
target_link_options(fuzz_net_fdm PRIVATE -fsanitize=fuzzer)
skylit_target_defaults(fuzz_net_fdm)
