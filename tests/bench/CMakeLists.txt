# ---- the benchmark: a program, not a timed test (speed never fails a build).
# It is built in every normal build (SPLINELAB_BENCH defaults to ON) so it
# cannot rot; scripts/bench.sh runs it natively and as wasm under node.
# The CLI-path cases (bench_cli_path.hpp) run the CLI's own commands.
add_executable(splinelab_bench bench_main.cpp
  "${PROJECT_SOURCE_DIR}/native/cli/commands.cpp" "${PROJECT_SOURCE_DIR}/native/cli/svg_figure.cpp")
target_include_directories(splinelab_bench PRIVATE "${PROJECT_SOURCE_DIR}/native")
target_link_libraries(splinelab_bench PRIVATE splinelab_exercise splinelab_state splinelab_warnings)
if(EMSCRIPTEN)
  target_compile_options(splinelab_bench PRIVATE -O3)
  target_link_options(splinelab_bench PRIVATE -O3
    -sENVIRONMENT=node -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1)
endif()
add_custom_target(bench DEPENDS splinelab_bench)

# Only checks that the program runs to the end; the times are not looked at.
if(SPLINELAB_TESTS)
  if(EMSCRIPTEN)
    add_test(NAME bench-smoke-wasm
      COMMAND node --no-experimental-fetch $<TARGET_FILE:splinelab_bench> --quick)
  else()
    add_test(NAME bench-smoke COMMAND splinelab_bench --quick)
    # The wasm build's bench too, when this ctest drives a wasm tree (scripts/test.sh).
    if(SPLINELAB_WASM_BUILD_DIR)
      add_test(NAME bench-smoke-wasm
        COMMAND "${NODE}" --no-experimental-fetch "${SPLINELAB_WASM_BUILD_DIR}/tests/bench/splinelab_bench.js" --quick)
    endif()
  endif()
endif()

# The CLI itself as wasm under node (reading files through node's fs), so that
# scripts/cli_memory.sh measures the same commands natively and as wasm.
if(EMSCRIPTEN)
  add_executable(splinelab_cli_wasm "${PROJECT_SOURCE_DIR}/native/cli/main.cpp"
    "${PROJECT_SOURCE_DIR}/native/cli/arguments.cpp" "${PROJECT_SOURCE_DIR}/native/cli/commands.cpp"
    "${PROJECT_SOURCE_DIR}/native/cli/svg_figure.cpp" "${PROJECT_SOURCE_DIR}/native/cli/compare_samples.cpp"
    "${PROJECT_SOURCE_DIR}/native/cli/csv_reader.cpp" "${PROJECT_SOURCE_DIR}/native/cli/exercise_commands.cpp"
    "${PROJECT_SOURCE_DIR}/native/cli/answer_document.cpp")
  target_link_libraries(splinelab_cli_wasm PRIVATE splinelab_exercise splinelab_state splinelab_warnings)
  target_compile_options(splinelab_cli_wasm PRIVATE -O3)
  # The heap grows 1 MiB at a time, not by emscripten's default 20% steps, so
  # that its final size is what the commands used (cli_memory.sh's "wasm
  # heap" column), not what the growth policy reserved ahead of them.
  target_link_options(splinelab_cli_wasm PRIVATE -O3 -sENVIRONMENT=node -sEXIT_RUNTIME=1
    -sALLOW_MEMORY_GROWTH=1 -sMEMORY_GROWTH_LINEAR_STEP=1048576 -sMAXIMUM_MEMORY=4GB -sNODERAWFS=1)
endif()
