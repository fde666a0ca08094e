# The desktop entry point: SDL2 + OpenGL 3 window, with a headless screenshot mode.
add_executable(splinelab-app main.cpp png_writer.cpp wav_writer.cpp command_line.cpp audio_out.cpp locale_files.cpp)
target_link_libraries(splinelab-app PRIVATE splinelab_ui splinelab_imgui_backends splinelab_warnings)
# --lang reads the catalogs and locale fonts the build makes (cmake/Catalogs.cmake).
target_compile_definitions(splinelab-app PRIVATE SPLINELAB_LOCALE_DIR="${SPLINELAB_LOCALE_DIR}")
add_dependencies(splinelab-app catalogs)

# The command-line tool: state documents in, CSV/JSON/SVG out; exercises
# graded (check) and students' samples compared with the exact curve.
# State, math and exercises only (no ImGui/SDL).
add_executable(splinelab cli/main.cpp cli/arguments.cpp cli/commands.cpp cli/svg_figure.cpp
  cli/compare_samples.cpp cli/csv_reader.cpp cli/exercise_commands.cpp cli/answer_document.cpp)
target_link_libraries(splinelab PRIVATE splinelab_exercise splinelab_state splinelab_warnings)
