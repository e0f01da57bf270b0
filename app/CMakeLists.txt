# app: the skylit command line, output writers, the GLFW window and the GL backend.
# GLFW and OpenGL (through libepoxy) are linked here alone, privately, so no other module
# can include them.
file(GLOB_RECURSE APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER APP_LIB_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_library(skylit_app STATIC ${APP_LIB_SOURCES})
add_library(skylit::app ALIAS skylit_app)
target_include_directories(skylit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(skylit_app PUBLIC skylit::embed skylit::render skylit::scene skylit::sim
  PRIVATE PNG::PNG CLI11::CLI11 nlohmann_json::nlohmann_json glfw PkgConfig::EPOXY)
skylit_target_defaults(skylit_app)

add_executable(skylit ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(skylit PRIVATE skylit_app CLI11::CLI11)
skylit_target_defaults(skylit)
# `cmake --install` puts the program in bin/ (it links the static libraries, whichever
# libskylit the install holds).
include(GNUInstallDirs)
install(TARGETS skylit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
