# ---- doctest unit tests: the same sources, natively and as wasm under node
file(GLOB unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(splinelab_unit_tests ${unit_sources})
target_link_libraries(splinelab_unit_tests PRIVATE splinelab_exercise splinelab_state splinelab_i18n splinelab_warnings)
target_compile_definitions(splinelab_unit_tests PRIVATE
  SPLINELAB_STATE_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/state-format.md"
  SPLINELAB_LIMITS_HEADER="${PROJECT_SOURCE_DIR}/core/state/limits.hpp"
  SPLINELAB_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regression"
  SPLINELAB_EXERCISES_DIR="${PROJECT_SOURCE_DIR}/exercises"
  SPLINELAB_EXERCISE_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/exercise-format.md"
  SPLINELAB_EXERCISE_LIMITS_HEADER="${PROJECT_SOURCE_DIR}/core/exercise/exercise_limits.hpp")
if(EMSCRIPTEN)
  target_compile_options(splinelab_unit_tests PRIVATE -fexceptions)
  target_link_options(splinelab_unit_tests PRIVATE -fexceptions
    -sENVIRONMENT=node -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1 -sNODERAWFS=1)
  add_test(NAME unit-wasm COMMAND node --no-experimental-fetch $<TARGET_FILE:splinelab_unit_tests>)
else()
  add_test(NAME unit-native COMMAND splinelab_unit_tests)
endif()

# ---- the exercise library with one scene support, as a page module links it
if(NOT EMSCRIPTEN)
  add_executable(splinelab_one_support_tests supports/test_one_scene_support.cpp)
  target_link_libraries(splinelab_one_support_tests PRIVATE splinelab_exercise splinelab_state splinelab_warnings)
  add_test(NAME unit-one-support COMMAND splinelab_one_support_tests)
endif()

if(NOT EMSCRIPTEN)
  # ---- tests that drive the wasm build (built first by scripts/test.sh) from
  # this ctest run, so one summary covers every layer.
  set(SPLINELAB_WASM_BUILD_DIR "" CACHE PATH "A wasm build tree whose tests this native ctest also runs")
  find_program(NODE node REQUIRED)
  if(SPLINELAB_WASM_BUILD_DIR)
    add_test(NAME unit-wasm
      COMMAND "${NODE}" --no-experimental-fetch "${SPLINELAB_WASM_BUILD_DIR}/tests/splinelab_unit_tests.js")
    add_test(NAME browser
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/run.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site"
              --out "${CMAKE_BINARY_DIR}/screenshots/browser")
    add_test(NAME browser-monkey
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/monkey.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site" --report "${CMAKE_BINARY_DIR}/monkey.json")
    add_test(NAME web-budgets
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/budgets.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site" --report "${CMAKE_BINARY_DIR}/budgets.json"
              --markdown "${CMAKE_BINARY_DIR}/budgets.md")
    add_test(NAME browser-offline
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/offline.mjs" --site "${SPLINELAB_WASM_BUILD_DIR}/site")
    set_tests_properties(browser-offline PROPERTIES TIMEOUT 1500)
    add_test(NAME browser-a11y
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/a11y.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site" --out "${CMAKE_BINARY_DIR}/screenshots/a11y")
    set_tests_properties(browser-a11y PROPERTIES TIMEOUT 1500)
    # The keyboard walk's length on every page and embed, and Escape from each group.
    add_test(NAME browser-keyboard
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/keyboard_walk.mjs" --site "${SPLINELAB_WASM_BUILD_DIR}/site")
    set_tests_properties(browser-keyboard PROPERTIES TIMEOUT 2400)
    add_test(NAME browser-hostile
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/hostile_input.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site")
    set_tests_properties(browser-hostile PROPERTIES TIMEOUT 900)
    add_test(NAME browser-exercises
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/exercises.mjs"
              --site "${SPLINELAB_WASM_BUILD_DIR}/site" --out "${CMAKE_BINARY_DIR}/screenshots/exercises")
    add_test(NAME browser-scorm
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/scorm.mjs" --site "${SPLINELAB_WASM_BUILD_DIR}/site")
    add_test(NAME browser-i18n
      COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/i18n.mjs" --site "${SPLINELAB_WASM_BUILD_DIR}/site")
    set_tests_properties(browser-exercises browser-scorm PROPERTIES TIMEOUT 900)
    set_tests_properties(browser-i18n PROPERTIES TIMEOUT 1500)
    set_tests_properties(browser PROPERTIES TIMEOUT 1500)
    set_tests_properties(browser-monkey PROPERTIES TIMEOUT 1200)
    set_tests_properties(web-budgets PROPERTIES TIMEOUT 300)
  endif()
  # ---- the unit, UI and CLI tests of a sanitizer build (the "sanitize"
  # preset, built by scripts/test.sh): ASan + UBSan, any report fails.
  set(SPLINELAB_SANITIZE_BUILD_DIR "" CACHE PATH "A sanitize-preset build tree whose tests this native ctest also runs")
  if(SPLINELAB_SANITIZE_BUILD_DIR)
    set(san "${SPLINELAB_SANITIZE_BUILD_DIR}")
    add_test(NAME sanitizers-unit COMMAND "${san}/tests/splinelab_unit_tests")
    add_test(NAME sanitizers-ui COMMAND "${san}/tests/splinelab_ui_tests")
    add_test(NAME sanitizers-cli
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh" "${san}/native/splinelab" "${PROJECT_SOURCE_DIR}")
    set_tests_properties(sanitizers-unit sanitizers-ui sanitizers-cli PROPERTIES
      TIMEOUT 1200
      ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  endif()
  if(SPLINELAB_APPS)
    add_test(NAME cli
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh" $<TARGET_FILE:splinelab> "${PROJECT_SOURCE_DIR}")
    add_test(NAME native-screenshot
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/native/screenshot_test.sh"
              $<TARGET_FILE:splinelab-app> "${CMAKE_BINARY_DIR}/screenshots/native")
    set_tests_properties(native-screenshot PROPERTIES TIMEOUT 300)
  endif()
endif()

# ---- headless UI tests: the real ImGui layer and App with synthetic input
if(NOT EMSCRIPTEN)
  file(GLOB ui_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp")
  add_executable(splinelab_ui_tests ${ui_test_sources})
  # native/: the reader-agreement test reads documents as the CLI does (cli/curve_document.hpp).
  target_include_directories(splinelab_ui_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/ui" "${PROJECT_SOURCE_DIR}/native")
  target_link_libraries(splinelab_ui_tests PRIVATE splinelab_ui splinelab_warnings)
  target_compile_definitions(splinelab_ui_tests PRIVATE
    SPLINELAB_STATE_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/state-format.md"
    SPLINELAB_ACCESSIBILITY_DOC="${PROJECT_SOURCE_DIR}/docs/accessibility.md"
    SPLINELAB_UI_SOURCE_DIR="${PROJECT_SOURCE_DIR}/core/ui"
    SPLINELAB_UI_EXERCISES_DIR="${PROJECT_SOURCE_DIR}/exercises"
    SPLINELAB_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regression"
    SPLINELAB_LOCALE_DIR="${SPLINELAB_LOCALE_DIR}")
  add_dependencies(splinelab_ui_tests catalogs)
  add_test(NAME ui-headless COMMAND splinelab_ui_tests)
endif()

# ---- fuzzing: the libFuzzer targets of a clang tree (`cmake --preset fuzz`,
# built first by scripts/test.sh), each for a bounded time, and the URL
# decoder's property test in node. See docs/robustness.md.
if(NOT EMSCRIPTEN)
  set(SPLINELAB_FUZZ_BUILD_DIR "" CACHE PATH "A fuzz build tree (preset fuzz) whose targets this ctest runs")
  set(SPLINELAB_FUZZ_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in the fuzz-* ctests")
  if(SPLINELAB_FUZZ_BUILD_DIR)
    foreach(target state_cli app_load exercise)
      string(REPLACE "_" "-" test_name "fuzz-${target}")
      # Scene documents for the state targets; exercise documents for the exercise one.
      set(corpus "${SPLINELAB_FUZZ_BUILD_DIR}/tests/fuzz/seeds" "${SPLINELAB_FUZZ_BUILD_DIR}/tests/fuzz/state.dict")
      if(target STREQUAL "exercise")
        set(corpus "${SPLINELAB_FUZZ_BUILD_DIR}/tests/fuzz/exercise-seeds" "${SPLINELAB_FUZZ_BUILD_DIR}/tests/fuzz/exercise.dict")
      endif()
      add_test(NAME ${test_name}
        COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh"
                "${SPLINELAB_FUZZ_BUILD_DIR}/tests/fuzz/fuzz_${target}" ${corpus}
                "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regression/${target}" "${SPLINELAB_FUZZ_SECONDS}"
                "${CMAKE_BINARY_DIR}/fuzz-artifacts/${target}")
      set_tests_properties(${test_name} PROPERTIES TIMEOUT 600)
    endforeach()
  endif()
  add_test(NAME static-server COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/static_server.mjs")
  add_test(NAME scorm-runtime COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/scorm_runtime.mjs")
  # The catalogs: current with the sources, no literal outside them, every
  # locale complete with its placeholders (scripts/i18n/check_catalogs.mjs).
  add_test(NAME i18n-catalogs COMMAND "${NODE}" "${PROJECT_SOURCE_DIR}/scripts/i18n/check_catalogs.mjs")
  add_test(NAME i18n-scripts COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/i18n/scripts_test.mjs")
  # Comments and documents say the reason, never "see issue N" (scripts/check_issue_citations.mjs).
  add_test(NAME no-issue-citations COMMAND "${NODE}" "${PROJECT_SOURCE_DIR}/scripts/check_issue_citations.mjs")
  add_test(NAME fuzz-url-state
    COMMAND "${NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/url_state_property.mjs"
            "${PROJECT_SOURCE_DIR}/docs/state-format.md" --runs 200000 --seconds ${SPLINELAB_FUZZ_SECONDS})
  set_tests_properties(fuzz-url-state PROPERTIES TIMEOUT 300)
endif()

# ---- scheduling: scripts/test.sh runs `ctest -j<cores>`. The chromium tests
# share one lock (each already keeps a browser and both cores busy while it
# renders), so they run one after another beside the CPU-only tests; the
# budget test, which reports timings, runs alone.
get_property(splinelab_tests DIRECTORY PROPERTY TESTS)
foreach(test_name IN LISTS splinelab_tests)
  if(test_name MATCHES "^browser")
    set_tests_properties(${test_name} PROPERTIES RESOURCE_LOCK chromium)
  endif()
endforeach()
if(TEST web-budgets)
  set_tests_properties(web-budgets PROPERTIES RUN_SERIAL TRUE)
endif()
