# render: pixels from a snapshot. Float, camera-relative; knows nothing of time,
# GeographicLib or OpenMesh. Tile-binned rasterizer on worker threads.
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skylit_render STATIC ${RENDER_SOURCES})
add_library(skylit::render ALIAS skylit_render)
target_include_directories(skylit_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylit_render PUBLIC skylit::scene glm::glm Threads::Threads)
skylit_target_defaults(skylit_render)
