# One test binary per module, each globbing tests/<module>/*.cpp, so tests sit beside the
# behaviour they pin and new files need no edit here. Data for tests lives in tests/data;
# the shared third-party recordings are read from ../shared via SKYLIT_SHARED_DIR.
include(GoogleTest)
set(SKYLIT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")
foreach(mod sim scene render app)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/*.cpp)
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
    gtest_discover_tests(test_${mod} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
if(TARGET test_sim)
  target_include_directories(test_sim PRIVATE ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(test_sim PRIVATE ${GeographicLib_LIBRARIES})
endif()

# The viewer's end-to-end tests (tests/view): they run the skylit binary itself, under
# xvfb-run where they need a window, and skip visibly where xvfb-run is absent.
file(GLOB _view_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
if(_view_srcs)
  add_executable(test_view ${_view_srcs})
  target_link_libraries(test_view PRIVATE skylit::app GTest::gtest GTest::gtest_main)
  add_dependencies(test_view skylit)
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
