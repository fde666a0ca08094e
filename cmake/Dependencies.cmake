# Header-only libraries, Dear ImGui, and (natively) SDL2.
#
# Natively the headers come from Debian's packages in /usr/include. em++ must
# never see -I/usr/include (it would pull in host headers), so for wasm the
# few header-only libraries we use are staged into the build tree.
set(SPLINELAB_IMGUI_DIR "${SPLINELAB_CACHE}/src/imgui-1.86" CACHE PATH "Dear ImGui 1.86 sources (Debian source package)")

add_library(splinelab_headers INTERFACE)  # glm, nlohmann-json, doctest, stb
if(EMSCRIPTEN)
  set(staged "${CMAKE_BINARY_DIR}/staged-include")
  foreach(dir glm nlohmann doctest stb)
    if(NOT EXISTS "/usr/include/${dir}")
      message(FATAL_ERROR "/usr/include/${dir} is missing: run scripts/setup.sh")
    endif()
    file(COPY "/usr/include/${dir}" DESTINATION "${staged}")
  endforeach()
  target_include_directories(splinelab_headers SYSTEM INTERFACE "${staged}")
endif()
# Exact double-precision GLM: no SIMD paths that differ between the two builds.
target_compile_definitions(splinelab_headers INTERFACE GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

if(NOT EXISTS "${SPLINELAB_IMGUI_DIR}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui sources not found in ${SPLINELAB_IMGUI_DIR}: run scripts/setup.sh")
endif()
add_library(splinelab_imgui STATIC
  "${SPLINELAB_IMGUI_DIR}/imgui.cpp"
  "${SPLINELAB_IMGUI_DIR}/imgui_draw.cpp"
  "${SPLINELAB_IMGUI_DIR}/imgui_tables.cpp"
  "${SPLINELAB_IMGUI_DIR}/imgui_widgets.cpp"
  "${SPLINELAB_IMGUI_DIR}/misc/cpp/imgui_stdlib.cpp")
target_include_directories(splinelab_imgui SYSTEM PUBLIC
  "${SPLINELAB_IMGUI_DIR}" "${SPLINELAB_IMGUI_DIR}/misc/cpp" "${CMAKE_SOURCE_DIR}/core/ui/config")
# 32-bit indices: a 10,000-point scene easily passes 65,536 vertices in one
# draw list, and neither WebGL nor GLES has glDrawElementsBaseVertex.
target_compile_definitions(splinelab_imgui PUBLIC IMGUI_USER_CONFIG="splinelab_imconfig.h")
# The page has no files (-sFILESYSTEM=0) and the app no imgui.ini (App sets
# no IniFilename), so the browser's ImGui goes without its file functions and
# the C library's stdio: 1.7 KiB gzip a page module.
if(EMSCRIPTEN)
  target_compile_definitions(splinelab_imgui PRIVATE IMGUI_DISABLE_FILE_FUNCTIONS)
endif()
# In the fuzzing trees coverage should guide through our code, not ImGui's:
# its drawing loops made half of the app target's time in the comparison
# hooks (AddConvexPolyFilled, AddPolyline, RenderText) and most of its
# features, and decide nothing about a document. ASan and UBSan still check it.
if(CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  target_compile_options(splinelab_imgui PRIVATE
    "-fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt")
endif()

if(SPLINELAB_APPS AND NOT EMSCRIPTEN)
  # ImGui's SDL2 and OpenGL 3 backends, for the desktop app. The web shell has
  # its own of both: web/html5_input.cpp, so the page carries no SDL (issue
  # 11), and web/webgl2_renderer.cpp, which reads no GL state back.
  find_package(SDL2 REQUIRED)
  find_package(OpenGL REQUIRED)
  add_library(splinelab_imgui_backends STATIC "${SPLINELAB_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp"
    "${SPLINELAB_IMGUI_DIR}/backends/imgui_impl_sdl.cpp")
  target_include_directories(splinelab_imgui_backends SYSTEM PUBLIC "${SPLINELAB_IMGUI_DIR}/backends")
  target_link_libraries(splinelab_imgui_backends PUBLIC splinelab_imgui SDL2::SDL2 OpenGL::GL ${CMAKE_DL_LIBS})
endif()
