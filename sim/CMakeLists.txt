# sim: time scales, geodesy, the sun, trajectories and the fixed-step loop. Doubles, no graphics.
# Sources are globbed so that new files join the library without editing this list.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skylit_sim STATIC ${SIM_SOURCES})
set_target_properties(skylit_sim PROPERTIES LINKER_LANGUAGE CXX)
add_library(skylit::sim ALIAS skylit_sim)
target_include_directories(skylit_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylit_sim PUBLIC skylit::base glm::glm PRIVATE GeographicLib::GeographicLib)
skylit_target_defaults(skylit_sim)

# Trajectory loaders: libzip for zipped ACMI, pugixml for GPX (both private to sim).
# libzip through pkg-config: Debian's libzip CMake config also imports the zipcmp/zipmerge
# tools, which live in another package, and fails without them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml CONFIG REQUIRED)
target_link_libraries(skylit_sim PRIVATE PkgConfig::LIBZIP pugixml::pugixml)
