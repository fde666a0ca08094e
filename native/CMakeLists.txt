# The desktop entry point: SDL2 + OpenGL 3 window, with a headless screenshot mode.
add_executable(splinelab-app main.cpp png_writer.cpp command_line.cpp)
target_link_libraries(splinelab-app PRIVATE splinelab_ui splinelab_imgui_backends splinelab_warnings)
