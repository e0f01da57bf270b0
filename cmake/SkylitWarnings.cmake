# Warning and sanitizer flags shared by every skylit target.
# Floating point: no -ffast-math anywhere; IEEE semantics are relied on by the
# rasterizer's fill rule and by the reference comparisons. -ffp-contract=off keeps
# results identical between the fast path and its tests regardless of FMA contraction.
function(skylit_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wconversion
    -Wno-sign-conversion -ffp-contract=off)
  if(SKYLIT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SKYLIT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's -Wmaybe-uninitialized misfires under the sanitizers' instrumentation (seen in
    # OpenMesh's PropertyT::push_back); the Release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

if(SKYLIT_SANITIZE)
  add_compile_options(-fsanitize=${SKYLIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SKYLIT_SANITIZE})
endif()
