# The browser entry point, as one module per demo file: splinelab-NAME.js +
# splinelab-NAME.wasm carry the shell and ui/demos/NAME_demo.cpp only, so a
# page downloads its own demo and not the other fifteen (the page's first
# visit at most 450 KiB gzip, the module 400). Then the static site,
# generated from the demo registry (scripts/make_site.mjs).
add_library(splinelab_web_shell OBJECT main.cpp canvas_surface.cpp html5_input.cpp webgl2_renderer.cpp)
target_link_libraries(splinelab_web_shell PUBLIC splinelab_state splinelab_i18n splinelab_imgui
  PRIVATE splinelab_warnings)
get_property(demo_modules GLOBAL PROPERTY SPLINELAB_DEMO_MODULES)
set(demo_module_targets "")
foreach(name ${demo_modules})
  list(APPEND demo_module_targets splinelab_demo_${name})
endforeach()
include(WasmSiteSize)
find_program(SPLINELAB_WASM_OPT wasm-opt DOC "binaryen's wasm-opt, for a second size pass over each page module")
splinelab_size_optimize(splinelab_web_shell splinelab_ui_shell splinelab_demo_parts ${demo_module_targets}
  splinelab_state splinelab_exercise splinelab_imgui)
set(web_modules "")
foreach(name ${demo_modules})
  set(target splinelab_web_${name})
  add_executable(${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME splinelab-${name} SUFFIX ".js")
  # Object libraries linked directly: their objects go in whole (the demo's
  # registration included); the archives give only what is used.
  target_link_libraries(${target} PRIVATE splinelab_web_shell splinelab_ui_shell splinelab_demo_${name}
    splinelab_demo_parts splinelab_warnings)
  target_link_options(${target} PRIVATE
    -Oz -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432
    -sMODULARIZE=1 -sEXPORT_NAME=createSplineLab -sINVOKE_RUN=0 -sEXIT_RUNTIME=0
    -sENVIRONMENT=web -sDYNAMIC_EXECUTION=0
    # No file system: the page reads nothing from files (the font is compiled in,
    # a locale's catalog and font are copied into the heap: _malloc, _free),
    # scenes come through the page script); emmalloc is the smaller allocator.
    -sFILESYSTEM=0 -sMALLOC=emmalloc
    "-sEXPORTED_RUNTIME_METHODS=['callMain','ccall','UTF8ToString']"
    "-sEXPORTED_FUNCTIONS=['_main','_malloc','_free']")
  # Emscripten 3.1.6 without the closure compiler keeps every local name of its
  # JS glue; scripts/mangle_js.mjs shortens them with emscripten's own Terser.
  # Before that, binaryen's size passes again over the linked module, until
  # they find nothing more (emcc runs them once): about 2.4 KiB gzip a page.
  # The assumptions are emcc's own for this module (memory below GLOBAL_BASE,
  # 1 KiB, unused; fresh memory zero-filled; MVP features and mutable globals).
  if(SPLINELAB_WASM_OPT)
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND "${SPLINELAB_WASM_OPT}" --mvp-features --enable-mutable-globals -Oz --converge
              --low-memory-unused --zero-filled-memory
              "$<TARGET_FILE_DIR:${target}>/splinelab-${name}.wasm" -o "$<TARGET_FILE_DIR:${target}>/splinelab-${name}.wasm"
      VERBATIM)
  endif()
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
            node "${PROJECT_SOURCE_DIR}/scripts/mangle_js.mjs"
            --terser "${EMSCRIPTEN_ROOT_PATH}/third_party/terser/terser.js" "$<TARGET_FILE:${target}>"
    VERBATIM)
  list(APPEND web_modules ${target})
endforeach()

# Build-time data for the site generator, as a module for node only: the
# demos' page text and the gallery thumbnails (web/site_data.cpp).
add_executable(splinelab_site_data site_data.cpp)
target_link_libraries(splinelab_site_data PRIVATE splinelab_ui splinelab_warnings)
target_link_options(splinelab_site_data PRIVATE
  -O1 -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sEXPORT_NAME=createSplineLabSiteData -sENVIRONMENT=node
  --no-entry "-sEXPORTED_RUNTIME_METHODS=['ccall']")

# ---- the static site: pages from templates + the registry, no server logic
set(site "${CMAKE_BINARY_DIR}/site")
file(GLOB site_inputs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/site/*")
file(GLOB exercise_inputs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/exercises/*.json")
# The locales' catalogs and fonts (cmake/Catalogs.cmake) go to i18n/ and
# fonts/ beside the pages, and their list into each page's language switch.
set(site_locale_args "")
set(site_locale_inputs "")
if(SPLINELAB_LOCALE_DIR)
  set(site_locale_args --locales "${SPLINELAB_LOCALE_DIR}")
  set(site_locale_inputs catalogs ${catalog_outputs})
endif()
add_custom_command(OUTPUT "${site}/index.html"
  COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
          node --no-experimental-fetch "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
          --modules "${CMAKE_CURRENT_BINARY_DIR}" --site-data "$<TARGET_FILE:splinelab_site_data>" --templates "${CMAKE_CURRENT_SOURCE_DIR}/site" --out "${site}"
          --terser "${EMSCRIPTEN_ROOT_PATH}/third_party/terser/terser.js" ${site_locale_args}
  DEPENDS ${web_modules} splinelab_site_data ${site_inputs} ${exercise_inputs} "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
          "${PROJECT_SOURCE_DIR}/scripts/minify.mjs"
          "${PROJECT_SOURCE_DIR}/scripts/exercise_list.mjs" ${site_locale_inputs}
  COMMENT "Generating the static site in ${site}")
# SCORM 1.2 packages of the exercise sets, made from the offline copies (scripts/make_scorm.mjs).
add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/scorm.stamp"
  COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
          node --no-experimental-fetch "${PROJECT_SOURCE_DIR}/scripts/make_scorm.mjs"
          --site "${site}" --exercises "${PROJECT_SOURCE_DIR}/exercises"
  COMMAND "${CMAKE_COMMAND}" -E touch "${CMAKE_CURRENT_BINARY_DIR}/scorm.stamp"
  DEPENDS "${site}/index.html" ${exercise_inputs} "${CMAKE_CURRENT_SOURCE_DIR}/site/scorm-runtime.js"
          "${PROJECT_SOURCE_DIR}/scripts/make_scorm.mjs"
  COMMENT "Packing the exercise sets as SCORM 1.2 packages in ${site}/scorm")
add_custom_target(site ALL DEPENDS "${site}/index.html" "${CMAKE_CURRENT_BINARY_DIR}/scorm.stamp")
