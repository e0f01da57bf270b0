# embed: the library API that simulators link (include/skylit/, exported as skylit::skylit)
# and the parts of the frame loop it shares with the command line (FrameLoop, the governor). Sits
# between render and app: base <- sim <- scene <- render <- embed <- app.
#
# skylit_embed is the static libskylit.a that the tree itself links (app, tests). With
# BUILD_SHARED_LIBS=ON a second target, skylit_shared, builds libskylit.so from the same
# sources for the install: it exports include/skylit alone (its classes carry SKYLIT_API,
# default visibility; everything else is hidden, and --exclude-libs keeps the symbols of the
# static modules linked into it, render, scene and sim, from being exported again). app
# keeps the static one because it also uses embed's internal headers (the governor).
include(GNUInstallDirs)
file(GLOB_RECURSE EMBED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# include/skylit is the public API (installed); embed/include holds headers for the tree
# only (app, tests), not installed. The lower modules stay private: no OpenMesh,
# GeographicLib or GLM type crosses include/skylit.
function(skylit_embed_library target type)
  add_library(${target} ${type} ${EMBED_SOURCES})
  set_target_properties(${target} PROPERTIES EXPORT_NAME skylit OUTPUT_NAME skylit)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE skylit_render skylit_scene skylit_sim PNG::PNG)
  skylit_target_defaults(${target})
endfunction()

skylit_embed_library(skylit_embed STATIC)
add_library(skylit::embed ALIAS skylit_embed)
if(BUILD_SHARED_LIBS)
  skylit_embed_library(skylit_shared SHARED)
  set_target_properties(skylit_shared PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_link_options(skylit_shared PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
  add_library(skylit::skylit ALIAS skylit_shared)  # the name an installed package's users see
else()
  add_library(skylit::skylit ALIAS skylit_embed)
endif()

# --- install and export ----------------------------------------------------------------
# find_package(skylit CONFIG) + target_link_libraries(app PRIVATE skylit::skylit). Static
# (the default): the archives below skylit (render, scene, sim; base is header-only, an
# empty target that sim names) and their own link-only dependencies travel with it, and
# skylitConfig.cmake finds those again (GeographicLib through the FindGeographicLib.cmake
# installed beside it). Shared: libskylit.so holds the modules and names its shared
# dependencies itself, so the package needs none. The lower modules' headers are not
# installed; their targets carry no include path once installed. The `skylit` program goes
# to bin/ (app/CMakeLists.txt).
include(CMakePackageConfigHelpers)
set_target_properties(skylit_render PROPERTIES EXPORT_NAME render)
set_target_properties(skylit_scene PROPERTIES EXPORT_NAME scene)
set_target_properties(skylit_sim PROPERTIES EXPORT_NAME sim)
set_target_properties(skylit_base PROPERTIES EXPORT_NAME base)
set(SKYLIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/skylit)
set(SKYLIT_MODELS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/skylit/models)
if(BUILD_SHARED_LIBS)
  set(SKYLIT_SHARED ON)
  install(TARGETS skylit_shared EXPORT skylitTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  set(SKYLIT_SHARED OFF)
  install(TARGETS skylit_embed skylit_render skylit_scene skylit_sim skylit_base EXPORT skylitTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/FindGeographicLib.cmake DESTINATION ${SKYLIT_CMAKE_DIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/skylit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT skylitTargets NAMESPACE skylit:: DESTINATION ${SKYLIT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/skylitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/skylitConfig.cmake
  INSTALL_DESTINATION ${SKYLIT_CMAKE_DIR}
  PATH_VARS SKYLIT_MODELS_INSTALL_DIR)
# 0.x: a new minor version may break the API, so only the same minor one is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skylitConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skylitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/skylitConfigVersion.cmake
  DESTINATION ${SKYLIT_CMAKE_DIR})
# The built-in models (models/README.md: provenance, units, axes), for addObject.
file(GLOB SKYLIT_MODEL_FILES ${PROJECT_SOURCE_DIR}/models/*.obj)
install(FILES ${SKYLIT_MODEL_FILES} ${PROJECT_SOURCE_DIR}/models/README.md DESTINATION ${SKYLIT_MODELS_INSTALL_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/skylit)

# --- API reference ---------------------------------------------------------------------
# `cmake --build build --target docs` writes build/docs/html/index.html from the public
# headers, with docs/embedding.md as its front page. Not part of `all`; only where Doxygen
# is installed (scripts/install-deps.sh installs it).
find_package(Doxygen)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME skylit)
  set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE ${PROJECT_SOURCE_DIR}/docs/embedding.md)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR}/include)
  set(DOXYGEN_EXCLUDE_SYMBOLS "*::Impl")
  set(DOXYGEN_HIDE_UNDOC_MEMBERS NO)
  # Members declared together on one line (x, y, z) are documented by their struct.
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  doxygen_add_docs(docs ${PROJECT_SOURCE_DIR}/include/skylit ${PROJECT_SOURCE_DIR}/docs/embedding.md
    COMMENT "skylit API reference: ${PROJECT_BINARY_DIR}/docs/html/index.html")
endif()
