# Google Benchmark kernels. Whole-frame benches are `skylit bench ...` in app/.
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE skylit::app benchmark::benchmark)
  skylit_target_defaults(${name})
endforeach()
# The stage benchmarks run render's internal stages alone: they see render/src, the
# public API is unchanged.
target_include_directories(bench_stages PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../render/src)
target_include_directories(bench_background PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../render/src)
# GCC 12 reports -Wfree-nonheap-object inside std::vector's deallocation once the hold-out
# statistics are inlined into the spacing sweep (a known false positive of its value-range
# analysis on inlined allocator code); the code frees only what it allocated.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(bench_trajectory_holdout PRIVATE -Wno-free-nonheap-object)
endif()
