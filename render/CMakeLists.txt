# render: pixels from a snapshot. Float, camera-relative; knows nothing of time,
# GeographicLib or OpenMesh. Tile-binned rasterizer on worker threads.
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skylit_render STATIC ${RENDER_SOURCES})
add_library(skylit::render ALIAS skylit_render)
target_include_directories(skylit_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylit_render PUBLIC skylit::scene glm::glm Threads::Threads)
skylit_target_defaults(skylit_render)
# The raster kernels are built twice: baseline x86-64 and x86-64-v3 (AVX2), chosen at run
# time. -ffp-contract=off (every target) keeps FMA out, so both builds round identically.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-march=x86-64-v3" SKYLIT_CXX_HAS_X86_64_V3)
if(SKYLIT_CXX_HAS_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/raster_avx2.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3;-Wno-psabi")
  target_compile_definitions(skylit_render PRIVATE SKYLIT_HAVE_AVX2_KERNELS)
else()
  list(REMOVE_ITEM RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/raster_avx2.cpp)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/raster_avx2.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/raster.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
