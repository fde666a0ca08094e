# Size-oriented flags for the browser module (a first visit of at most 450
# KiB gzip, so a lecture-hall Wi-Fi loads a demo quickly). Everything the page runs is compiled for size, except
# the spline math, which keeps the speed flags it is benchmarked with
# (tests/bench links splinelab_math only, at -O3). Exceptions are off in
# emscripten's default build already (no catching); the core reports errors
# as values (splinelab::Result) and never catches, so the page's own code is
# compiled without them too. splinelab_state is shared with the wasm unit
# tests, which are built with exceptions for doctest: size only there, and
# likewise for splinelab_exercise, which the unit tests also link.
# RTTI is off too: nothing asks for a type at run time (no dynamic_cast or
# typeid), and every std::function's lambda otherwise carries its mangled
# type name in the data (about 400 of them, 56 KB).
function(splinelab_size_optimize)
  foreach(target ${ARGN})
    target_compile_options(${target} PRIVATE -Oz)
    if(NOT target STREQUAL "splinelab_state" AND NOT target STREQUAL "splinelab_exercise")
      target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
    endif()
  endforeach()
endfunction()
