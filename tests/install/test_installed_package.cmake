# The installed-package test (ctest: Install.ExampleAgainstInstalledPackage). Installs the
# build tree to a fresh prefix, configures and builds examples/embed against it with
# find_package(skylit), runs the example and checks that its PNG is a real frame (size and
# enough distinct colours, so a blank or clear-colour image fails). Also checks that the
# install holds the `skylit` program (bin/) and that it runs, and that the exported targets
# name no library by an absolute path of the build machine (GeographicLib, say, must come
# in as an imported target). Works on a static and a BUILD_SHARED_LIBS=ON build alike; for
# the shared one it checks that the example really loads the installed libskylit.so.
# Inputs (-D): BUILD_DIR SOURCE_DIR WORK_DIR BUILD_TYPE CXX GENERATOR SANITIZE CHECK_PNG.
# Under SANITIZE the example is compiled and linked with the same -fsanitize flags, since
# the installed archives were built with them.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok\n${out}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("install to ${prefix}" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/include/skylit/skylit.h")
  message(FATAL_ERROR "the install has no include/skylit/skylit.h")
endif()
if(EXISTS "${prefix}/include/render" OR EXISTS "${prefix}/include/scene" OR EXISTS "${prefix}/include/sim")
  message(FATAL_ERROR "the install leaks internal headers")
endif()
if(NOT EXISTS "${prefix}/bin/skylit")
  message(FATAL_ERROR "the install has no bin/skylit")
endif()
run_step("run the installed skylit" "${prefix}/bin/skylit" --help)
file(GLOB_RECURSE target_files "${prefix}/*/skylitTargets*.cmake")
if(NOT target_files)
  message(FATAL_ERROR "the install has no skylitTargets.cmake")
endif()
foreach(f IN LISTS target_files)
  file(STRINGS "${f}" abs_libs REGEX "INTERFACE_LINK_LIBRARIES.*\"[^\"]*/[^\"]*\\.(so|a)[;\"]")
  if(abs_libs)
    message(FATAL_ERROR "${f} links a library by absolute path:\n${abs_libs}")
  endif()
endforeach()
file(GLOB shared_lib "${prefix}/lib*/libskylit.so")

set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE} -fno-omit-frame-pointer"
            "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
run_step("configure examples/embed" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${WORK_DIR}/build"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX}
  "-DCMAKE_PREFIX_PATH=${prefix}" ${flags})
run_step("build examples/embed" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
if(shared_lib)
  # The example must load the installed libskylit.so, not a copy linked in.
  execute_process(COMMAND ldd "${WORK_DIR}/build/embed_example" OUTPUT_VARIABLE ldd_out RESULT_VARIABLE ldd_rc)
  string(FIND "${ldd_out}" "${prefix}" at)
  if(NOT ldd_rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "the example does not load libskylit.so from ${prefix}:\n${ldd_out}")
  endif()
  message(STATUS "the example loads the shared libskylit from ${prefix}")
endif()
run_step("run the example" "${WORK_DIR}/build/embed_example" "${WORK_DIR}/frame.png")
# The airliner over the ground under a sky: at least 200 distinct colours at 640x360.
run_step("check the PNG" "${CHECK_PNG}" "${WORK_DIR}/frame.png" 640 360 200)
