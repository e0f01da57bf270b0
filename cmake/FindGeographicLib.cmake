# FindGeographicLib: GeographicLib as the imported target GeographicLib::GeographicLib.
#
# GeographicLib's own CMake package (geographiclib-config.cmake, installed by its CMake
# build since 2.0) is used when present. Distributions that ship only a find module that
# sets GeographicLib_LIBRARIES to an absolute path (Debian 12) get the target made here
# from the header and the library, so nothing that links it, skylit's exported package
# included, carries a path of the machine it was built on.
#
# Defines GeographicLib::GeographicLib, GeographicLib_FOUND, GeographicLib_INCLUDE_DIRS
# and GeographicLib_LIBRARIES (the target), for either route. Hints: GeographicLib_ROOT.
# Installed beside skylitConfig.cmake, which finds GeographicLib through it for the static
# library's users.
if(TARGET GeographicLib::GeographicLib)
  set(GeographicLib_FOUND TRUE)
  return()
endif()

find_package(GeographicLib CONFIG QUIET NAMES GeographicLib geographiclib)
if(GeographicLib_FOUND AND TARGET GeographicLib::GeographicLib)
  get_target_property(GeographicLib_INCLUDE_DIRS GeographicLib::GeographicLib INTERFACE_INCLUDE_DIRECTORIES)
  set(GeographicLib_LIBRARIES GeographicLib::GeographicLib)
  include(FindPackageHandleStandardArgs)
  find_package_handle_standard_args(GeographicLib CONFIG_MODE)
  return()
endif()

find_path(GeographicLib_INCLUDE_DIR GeographicLib/Config.h)
find_library(GeographicLib_LIBRARY NAMES GeographicLib Geographic)
mark_as_advanced(GeographicLib_INCLUDE_DIR GeographicLib_LIBRARY)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GeographicLib REQUIRED_VARS GeographicLib_LIBRARY GeographicLib_INCLUDE_DIR)
if(GeographicLib_FOUND)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIR}")
  set(GeographicLib_INCLUDE_DIRS "${GeographicLib_INCLUDE_DIR}")
  set(GeographicLib_LIBRARIES GeographicLib::GeographicLib)
endif()
