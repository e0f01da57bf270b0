# base: the project-wide error type for bad input (InputError) and the checks for broken
# invariants (SKYLIT_CHECK and its operand-printing and debug-only forms). Header-only and
# free of third-party libraries, so that every module, the fuzz build and the tools can
# stand on it.
add_library(skylit_base INTERFACE)
add_library(skylit::base ALIAS skylit_base)
target_include_directories(skylit_base INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(skylit_base INTERFACE cxx_std_20)
