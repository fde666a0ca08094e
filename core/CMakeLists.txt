# core/ is portable: no platform calls. Dependencies point inward:
#   splinelab_ui -> splinelab_exercise -> splinelab_state -> splinelab_math -> GLM

# ---- the spline math library: GLM only
file(GLOB math_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp")
add_library(splinelab_math STATIC ${math_sources})
add_library(splinelab::math ALIAS splinelab_math)
target_include_directories(splinelab_math PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(splinelab_math PUBLIC splinelab_headers PRIVATE splinelab_warnings)

# ---- the versioned JSON state format (nlohmann-json, header-only)
file(GLOB state_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/state/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/state/scenes/*.cpp")
add_library(splinelab_state STATIC ${state_sources})
add_library(splinelab::state ALIAS splinelab_state)
target_link_libraries(splinelab_state PUBLIC splinelab_math PRIVATE splinelab_warnings)

# ---- translation: the catalogs' lookup (tr, trn, format) and the active
# locale; English is the source text, so a missing catalog shows English
file(GLOB i18n_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/i18n/*.cpp")
add_library(splinelab_i18n STATIC ${i18n_sources})
add_library(splinelab::i18n ALIAS splinelab_i18n)
target_link_libraries(splinelab_i18n PUBLIC splinelab_math PRIVATE splinelab_warnings)

# ---- exercises: the document format, seeded variants, the vocabulary of
# checks and grading (docs/exercise-format.md); no UI, so the CLI grades with it
file(GLOB exercise_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/exercise/*.cpp")
add_library(splinelab_exercise STATIC ${exercise_sources})
add_library(splinelab::exercise ALIAS splinelab_exercise)
target_link_libraries(splinelab_exercise PUBLIC splinelab_state splinelab_i18n PRIVATE splinelab_warnings)

# ---- the embedded UI font: DejaVu Sans from fonts-dejavu-core, subset to the
# glyphs the UI can draw: the blocks in ui/font_glyphs.txt (for text that
# comes from a scene file) and every character written in the core's sources
# and the two shells (labels, formulas, messages) and the shipped exercises'
# texts, so a new label never shows a missing glyph.
set(font_source "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
set(font_subset "${CMAKE_CURRENT_BINARY_DIR}/DejaVuSans-subset.ttf")
set(font_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_font.cpp")
find_program(PYFTSUBSET pyftsubset REQUIRED)
file(GLOB_RECURSE font_text_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp"
  "${PROJECT_SOURCE_DIR}/native/*.cpp" "${PROJECT_SOURCE_DIR}/web/*.cpp" "${PROJECT_SOURCE_DIR}/exercises/*.json")
list(TRANSFORM font_text_sources PREPEND "--text-file=" OUTPUT_VARIABLE font_text_args)
add_custom_command(OUTPUT "${font_subset}"
  COMMAND "${PYFTSUBSET}" "${font_source}" --output-file=${font_subset}
          "--unicodes-file=${CMAKE_CURRENT_SOURCE_DIR}/ui/font_glyphs.txt" ${font_text_args}
          --layout-features= --no-hinting --desubroutinize --drop-tables+=FFTM,GDEF,GPOS,GSUB,kern,name,post
  DEPENDS "${font_source}" "${CMAKE_CURRENT_SOURCE_DIR}/ui/font_glyphs.txt" ${font_text_sources}
  COMMENT "Subsetting DejaVu Sans")
add_custom_command(OUTPUT "${font_cpp}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${font_subset} -DOUTPUT=${font_cpp} -DSYMBOL=embedded_font
          -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
  DEPENDS "${font_subset}" "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
  COMMENT "Embedding the UI font")

# ---- the shared ImGui layer, in three parts, so that a browser module can
# carry one demo (web/CMakeLists.txt; a first visit of at most 450 KiB
# gzip, where the 16 demos together were 530 KiB of module):
#   splinelab_ui_shell   the App, panel, canvas, mirror and font (OBJECT);
#   splinelab_demo_parts what demos share (drawing, scene helpers): an archive,
#                        so a module takes only the members its demo uses;
#   splinelab_demo_NAME  one per ui/demos/NAME_demo.cpp (OBJECT: a demo
#                        registers itself from a static object nothing names).
# splinelab_ui is all of it, for the desktop app, the tests and the site
# generator. A new NAME_demo.cpp gets its own target and page module here,
# without touching the platform code.
file(GLOB shell_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp")
file(GLOB demo_part_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ui/demos/*.cpp")
file(GLOB demo_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ui/demos/*_demo.cpp")
list(REMOVE_ITEM demo_part_sources ${demo_sources})
add_library(splinelab_ui_shell OBJECT ${shell_sources} "${font_cpp}")
target_link_libraries(splinelab_ui_shell PUBLIC splinelab_exercise splinelab_state splinelab_i18n splinelab_imgui PRIVATE splinelab_warnings)
add_library(splinelab_demo_parts STATIC ${demo_part_sources})
target_link_libraries(splinelab_demo_parts PUBLIC splinelab_state splinelab_i18n splinelab_imgui PRIVATE splinelab_warnings)
add_library(splinelab_ui INTERFACE)
add_library(splinelab::ui ALIAS splinelab_ui)
target_sources(splinelab_ui INTERFACE $<TARGET_OBJECTS:splinelab_ui_shell>)
set(demo_modules "")
foreach(source ${demo_sources})
  get_filename_component(name "${source}" NAME_WE)
  string(REGEX REPLACE "_demo$" "" name "${name}")
  add_library(splinelab_demo_${name} OBJECT "${source}")
  # A demo registers its scene's exercise support beside itself (exercise/scene_support.hpp).
  target_link_libraries(splinelab_demo_${name} PUBLIC splinelab_exercise splinelab_state splinelab_i18n splinelab_imgui PRIVATE splinelab_warnings)
  # The registry records which page module holds the demo (DemoInfo::module).
  target_compile_definitions(splinelab_demo_${name} PRIVATE SPLINELAB_DEMO_MODULE="${name}")
  target_sources(splinelab_ui INTERFACE $<TARGET_OBJECTS:splinelab_demo_${name}>)
  list(APPEND demo_modules ${name})
endforeach()
target_link_libraries(splinelab_ui INTERFACE splinelab_demo_parts splinelab_exercise splinelab_state splinelab_imgui)
set_property(GLOBAL PROPERTY SPLINELAB_DEMO_MODULES ${demo_modules})
