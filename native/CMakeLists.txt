# The desktop entry point: SDL2 + OpenGL 3 window, with a headless screenshot mode.
add_executable(splinelab-app main.cpp png_writer.cpp wav_writer.cpp command_line.cpp audio_out.cpp)
target_link_libraries(splinelab-app PRIVATE splinelab_ui splinelab_imgui_backends splinelab_warnings)

# The command-line tool: state documents in, CSV/JSON/SVG out. State and math only (no ImGui/SDL).
add_executable(splinelab cli/main.cpp cli/commands.cpp cli/svg_figure.cpp)
target_link_libraries(splinelab PRIVATE splinelab_state splinelab_warnings)
