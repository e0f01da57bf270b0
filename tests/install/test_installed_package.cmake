# The installed-package test (ctest: Install.ExampleAgainstInstalledPackage). Installs the
# build tree to a fresh prefix, configures and builds examples/embed against it with
# find_package(skylit), runs the example and checks that its PNG is a real frame (size and
# enough distinct colours, so a blank or clear-colour image fails).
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

set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE} -fno-omit-frame-pointer"
            "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
run_step("configure examples/embed" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${WORK_DIR}/build"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX}
  "-DCMAKE_PREFIX_PATH=${prefix}" ${flags})
run_step("build examples/embed" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_step("run the example" "${WORK_DIR}/build/embed_example" "${WORK_DIR}/frame.png")
# The airliner over the ground under a sky: at least 200 distinct colours at 640x360.
run_step("check the PNG" "${CHECK_PNG}" "${WORK_DIR}/frame.png" 640 360 200)
