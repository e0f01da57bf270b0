# scene: meshes (OpenMesh, private), materials, objects bound to sim state, cameras,
# scene files. Hands render an immutable snapshot; no OpenMesh type crosses its headers.
file(GLOB_RECURSE SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skylit_scene STATIC ${SCENE_SOURCES})
add_library(skylit::scene ALIAS skylit_scene)
target_include_directories(skylit_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylit_scene PUBLIC skylit::sim glm::glm
  PRIVATE OpenMeshCore OpenMeshTools tomlplusplus::tomlplusplus)
# OpenMesh's headers trip -Wshadow/-Wconversion; keep them out of our warnings.
get_target_property(_om_inc OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
if(_om_inc)
  target_include_directories(skylit_scene SYSTEM PRIVATE ${_om_inc})
endif()
skylit_target_defaults(skylit_scene)
