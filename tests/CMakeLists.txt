# One test binary per module, each globbing tests/<module>/*.cpp, so tests sit beside the
# behaviour they pin and new files need no edit here. Every file a test reads lives in
# tests/data, so the suite runs in a clone that stands alone.
#
# SKYLIT_SHARED_DIR is an optional extra-data folder: where it holds
# data/trajectories/{g1000-csv,gpx,jsbsim-csv} (the GPL/LGPL reference recordings that
# tests/data replaces with synthetic files), tests/sim also runs its checks on those
# (TrajectoryFilesExtra.*). Absent, nothing is skipped: those tests are not built.
include(GoogleTest)
set(SKYLIT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
  "Optional folder of extra test data (data/trajectories/...); unused when absent")
set(_extra_recordings OFF)
if(EXISTS "${SKYLIT_SHARED_DIR}/data/trajectories/g1000-csv/garmin_g1000.csv"
   AND EXISTS "${SKYLIT_SHARED_DIR}/data/trajectories/gpx/garmin_g1000_gpsbabel.gpx"
   AND EXISTS "${SKYLIT_SHARED_DIR}/data/trajectories/jsbsim-csv/JSBout172B.csv"
   AND EXISTS "${SKYLIT_SHARED_DIR}/data/trajectories/jsbsim-csv/BallOut.csv")
  set(_extra_recordings ON)
endif()
message(STATUS "skylit tests: extra recordings in ${SKYLIT_SHARED_DIR}: ${_extra_recordings}")
foreach(mod base sim scene render embed app)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/*.cpp)
  # The naming rule (tests/README.md): a file of tests is test_<what it tests>.cpp; other
  # sources are helpers named here. Anything else fails the configure, so a misnamed file
  # cannot sit unnoticed beside the tests.
  foreach(_src ${_srcs})
    get_filename_component(_name ${_src} NAME)
    if(NOT _name MATCHES "^test_[a-z0-9_]+\\.cpp$" AND NOT _name STREQUAL "reference_rasterizer.cpp")
      message(FATAL_ERROR "tests/${mod}/${_name}: test files are named test_<name>.cpp "
                          "(lower case), see tests/README.md")
    endif()
  endforeach()
  if(_srcs)
    add_executable(test_${mod} ${_srcs})
    target_link_libraries(test_${mod} PRIVATE skylit::${mod} GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(test_${mod} PRIVATE
      SKYLIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      SKYLIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SKYLIT_SHARED_DIR="${SKYLIT_SHARED_DIR}")
    target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${mod} ${CMAKE_CURRENT_SOURCE_DIR}/common)
    skylit_target_defaults(test_${mod})
    # NO_PRETTY_VALUES: parameter values printed as raw bytes (pointers) would make names unstable.
    # SKIP_REGULAR_EXPRESSION: ctest reports a skipped test as skipped (scripts/test.sh fails
    # on that under CI=true), not as passed.
    gtest_discover_tests(test_${mod} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endif()
endforeach()
# test_app also runs the built command line (tests/app/test_cli.cpp).
if(TARGET test_app)
  add_dependencies(test_app skylit)
  target_compile_definitions(test_app PRIVATE SKYLIT_BIN="$<TARGET_FILE:skylit>")
endif()
# embed links the lower modules privately; its tests also reach them (and app, to compare
# the API's frames with those of `skylit run`).
if(TARGET test_embed)
  target_link_libraries(test_embed PRIVATE skylit::render skylit::scene skylit::sim skylit::app)
endif()
# The background pass (render/src/background.h) is internal to render; its tests reach it.
if(TARGET test_render)
  target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
endif()
if(TARGET test_sim)
  if(_extra_recordings)
    target_compile_definitions(test_sim PRIVATE SKYLIT_HAVE_EXTRA_RECORDINGS=1)
  endif()
  # bench/trajectory_holdout.h: the hold-out computation the bench and its test share.
  target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(test_sim PRIVATE GeographicLib::GeographicLib)
endif()

# Frame allocations (tests/alloc): this binary replaces the global operator new to count
# heap allocations, so it is kept apart from the module binaries.
add_executable(test_alloc ${CMAKE_CURRENT_SOURCE_DIR}/alloc/test_frame_allocations.cpp)
target_link_libraries(test_alloc PRIVATE skylit::render skylit::scene GTest::gtest GTest::gtest_main)
target_compile_definitions(test_alloc PRIVATE SKYLIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
skylit_target_defaults(test_alloc)
# Its operator new and delete replace the global ones with malloc and free, a matched pair
# that GCC's -Wmismatched-new-delete cannot see through where it inlines the replacement
# delete into a caller of new (the sanitizer builds' -O1 inlines differently from -O2).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(test_alloc PRIVATE -Wno-mismatched-new-delete)
endif()
gtest_discover_tests(test_alloc NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# Skips go through SKYLIT_SKIP (tests/common/skip.h), which fails under CI=true; this test
# fails on any raw GTEST_SKIP left in a test source.
add_test(NAME Tests.NoRawGtestSkip
  COMMAND ${CMAKE_COMMAND} -DTESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_raw_skip.cmake)

# The installed package: `cmake --install` to a temporary prefix, then examples/embed built
# against it with find_package(skylit) and run (tests/install/test_installed_package.cmake).
# Single-config generators only (the build type is passed on to the example).
add_executable(check_png ${CMAKE_CURRENT_SOURCE_DIR}/install/check_png.cpp)
target_link_libraries(check_png PRIVATE skylit::app)
skylit_target_defaults(check_png)
add_test(NAME Install.ExampleAgainstInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR} -DSANITIZE=${SKYLIT_SANITIZE}
    -DCHECK_PNG=$<TARGET_FILE:check_png>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/test_installed_package.cmake)
set_tests_properties(Install.ExampleAgainstInstalledPackage PROPERTIES TIMEOUT 300)

# The viewer's end-to-end tests (tests/view): they run the skylit binary itself, under
# xvfb-run where they need a window, and skip visibly where xvfb-run is absent.
file(GLOB _view_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
if(_view_srcs)
  add_executable(test_view ${_view_srcs})
  target_link_libraries(test_view PRIVATE skylit::app GTest::gtest GTest::gtest_main)
  add_dependencies(test_view skylit)
  target_include_directories(test_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(test_view PRIVATE
    SKYLIT_BIN="$<TARGET_FILE:skylit>"
    SKYLIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKYLIT_LSAN_SUPP="${CMAKE_CURRENT_SOURCE_DIR}/view/lsan_mesa.supp")
  skylit_target_defaults(test_view)
  gtest_discover_tests(test_view NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
    # xvfb-run -a picks a free display number racily: one Xvfb at a time.
    RESOURCE_LOCK xvfb)
endif()

# CIGI against the field's reference implementation (tests/cigi), only where the vendored
# CIGI Class Library is built (SKYLIT_BUILD_CCL): skylit_ccl_host plays a scripted scenario to
# `skylit listen cigi:...`, and test_cigi checks skylit's codec against the CCL byte for byte.
if(TARGET skylit_cigi_ccl)
  add_executable(skylit_ccl_host ${CMAKE_CURRENT_SOURCE_DIR}/cigi/ccl_host.cpp)
  target_link_libraries(skylit_ccl_host PRIVATE skylit_cigi_ccl GeographicLib::GeographicLib)
  skylit_target_defaults(skylit_ccl_host)
  file(GLOB _cigi_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cigi/test_*.cpp)
  if(_cigi_srcs)
    add_executable(test_cigi ${_cigi_srcs})
    target_link_libraries(test_cigi PRIVATE skylit::sim skylit_cigi_ccl GeographicLib::GeographicLib
      GTest::gtest GTest::gtest_main)
    add_dependencies(test_cigi skylit skylit_ccl_host)
    target_include_directories(test_cigi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
    target_compile_definitions(test_cigi PRIVATE
      SKYLIT_BIN="$<TARGET_FILE:skylit>"
      SKYLIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SKYLIT_CCL_HOST="$<TARGET_FILE:skylit_ccl_host>")
    skylit_target_defaults(test_cigi)
    # RUN_SERIAL: the host tests time frames on the wall clock (the synchronous IGs' frames
    # against the host's sends), which other tests beside them on a 2-core machine would skew.
    gtest_discover_tests(test_cigi NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endif()
endif()
