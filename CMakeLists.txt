# skylit: a C++ scene module for flight and VR simulation.
# Modules depend one way, base <- sim <- scene <- render <- embed <- app (base: the error
# type and the checks, header-only); each links its third-party libraries privately so that
# a back-edge or a leaked dependency fails to build.
cmake_minimum_required(VERSION 3.25)
project(skylit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SKYLIT_WERROR "Treat warnings as errors (CI turns this on)" OFF)
set(SKYLIT_SANITIZE "" CACHE STRING "Sanitizers: empty, address,undefined or thread")
option(SKYLIT_BUILD_TESTS "Build the unit tests" ON)
option(SKYLIT_BUILD_BENCH "Build the Google Benchmark kernels" ON)
# The model generator (models/) is a maintainer's tool that no test runs (the tests read the
# committed .obj files); the sanitizer passes turn it off to save its build.
option(SKYLIT_BUILD_MODEL_GENERATOR "Build skylit_make_models, the generator of models/*.obj" ON)
# The CIGI Class Library (third_party/, LGPL-2.1) is built only for the tests: they check
# skylit's own CIGI codec against it and drive skylit from a host written with it.
option(SKYLIT_BUILD_CCL "Build the vendored CIGI Class Library and the CIGI tests that need it" ON)

# BUILD_SHARED_LIBS=ON makes the embed library a shared libskylit.so; the modules below it
# stay static archives linked into it, so they are compiled position-independent.
option(BUILD_SHARED_LIBS "Build libskylit (the embed library) as a shared library" OFF)
if(BUILD_SHARED_LIBS)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# cmake/FindGeographicLib.cmake: GeographicLib as an imported target, from its own CMake
# package where installed.
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SkylitWarnings)

find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_subdirectory(base)
add_subdirectory(sim)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(embed)
add_subdirectory(app)
if(SKYLIT_BUILD_MODEL_GENERATOR)
  add_subdirectory(models)
endif()

if(SKYLIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  if(SKYLIT_BUILD_CCL)
    add_subdirectory(third_party/cigi-ccl-3.3.3)
  endif()
  add_subdirectory(tests)
endif()
if(SKYLIT_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
