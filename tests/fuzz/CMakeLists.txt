# ---- libFuzzer targets. Only in a clang tree (the `fuzz` preset: clang++-14
# with -fsanitize=fuzzer-no-link,address,undefined on every library, so the
# math, state and UI code is coverage-instrumented and checked). The targets
# link libFuzzer's main. The native ctest runs them (tests/CMakeLists.txt).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang with libFuzzer: configure with `cmake --preset fuzz`")
endif()

# Seeds and dictionary, made from the examples in docs/state-format.md.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(state_doc "${PROJECT_SOURCE_DIR}/docs/state-format.md")
set(fuzz_dict "${CMAKE_CURRENT_BINARY_DIR}/state.dict")
add_custom_command(OUTPUT "${fuzz_dict}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
          "${state_doc}" "${CMAKE_CURRENT_BINARY_DIR}/seeds" "${fuzz_dict}"
  DEPENDS "${state_doc}" "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
  COMMENT "Fuzz seeds and dictionary from docs/state-format.md")
# The exercise target's seeds and dictionary: the examples of
# docs/exercise-format.md and every shipped exercise.
set(exercise_doc "${PROJECT_SOURCE_DIR}/docs/exercise-format.md")
set(exercise_dict "${CMAKE_CURRENT_BINARY_DIR}/exercise.dict")
file(GLOB shipped_exercises CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/exercises/*.json")
list(FILTER shipped_exercises EXCLUDE REGEX "/sets\\.json$")
add_custom_command(OUTPUT "${exercise_dict}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
          "${exercise_doc}" "${CMAKE_CURRENT_BINARY_DIR}/exercise-seeds" "${exercise_dict}" ${shipped_exercises}
  DEPENDS "${exercise_doc}" ${shipped_exercises} "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
  COMMENT "Fuzz seeds and dictionary from docs/exercise-format.md and exercises/")
add_custom_target(fuzz_corpus ALL DEPENDS "${fuzz_dict}" "${exercise_dict}")

add_executable(fuzz_state_cli fuzz_state_cli.cpp
  "${PROJECT_SOURCE_DIR}/native/cli/commands.cpp" "${PROJECT_SOURCE_DIR}/native/cli/svg_figure.cpp")
target_include_directories(fuzz_state_cli PRIVATE "${PROJECT_SOURCE_DIR}/native")
target_link_libraries(fuzz_state_cli PRIVATE splinelab_state splinelab_warnings)

add_executable(fuzz_app_load fuzz_app_load.cpp)
target_include_directories(fuzz_app_load PRIVATE "${PROJECT_SOURCE_DIR}/core/ui")
target_link_libraries(fuzz_app_load PRIVATE splinelab_ui splinelab_warnings)

add_executable(fuzz_exercise fuzz_exercise.cpp)
target_link_libraries(fuzz_exercise PRIVATE splinelab_exercise splinelab_warnings)

foreach(target fuzz_state_cli fuzz_app_load fuzz_exercise)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${target} fuzz_corpus)
endforeach()
