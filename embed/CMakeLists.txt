# embed: the library API that simulators link (include/skylit/, exported as skylit::skylit)
# and the parts of the frame loop it shares with the command line (the governor). Sits
# between render and app: sim <- scene <- render <- embed <- app.
file(GLOB_RECURSE EMBED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skylit_embed STATIC ${EMBED_SOURCES})
add_library(skylit::embed ALIAS skylit_embed)
# embed/include holds headers for the tree only (app, tests); they are not installed.
target_include_directories(skylit_embed
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylit_embed PRIVATE skylit::render skylit::scene skylit::sim)
skylit_target_defaults(skylit_embed)
