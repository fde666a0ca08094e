# The browser entry point: splinelab.js + splinelab.wasm, and the static site
# generated from the demo registry (scripts/make_site.mjs).
add_executable(splinelab_web main.cpp canvas_surface.cpp html5_input.cpp)
set_target_properties(splinelab_web PROPERTIES OUTPUT_NAME splinelab SUFFIX ".js")
target_link_libraries(splinelab_web PRIVATE splinelab_ui splinelab_imgui_backends splinelab_warnings)
include(WasmSiteSize)
splinelab_size_optimize(splinelab_web splinelab_ui splinelab_state splinelab_imgui splinelab_imgui_backends)
target_link_options(splinelab_web PRIVATE
  -Oz -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432
  -sMODULARIZE=1 -sEXPORT_NAME=createSplineLab -sINVOKE_RUN=0 -sEXIT_RUNTIME=0
  -sENVIRONMENT=web -sDYNAMIC_EXECUTION=0
  # No file system: the page reads nothing from files (the font is compiled in,
  # scenes come through the page script); emmalloc is the smaller allocator.
  -sFILESYSTEM=0 -sMALLOC=emmalloc
  "-sEXPORTED_RUNTIME_METHODS=['callMain','ccall','UTF8ToString']"
  "-sEXPORTED_FUNCTIONS=['_main']")
# Emscripten 3.1.6 without the closure compiler keeps every local name of its
# JS glue; scripts/mangle_js.mjs shortens them with emscripten's own Terser.
add_custom_command(TARGET splinelab_web POST_BUILD
  COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
          node "${PROJECT_SOURCE_DIR}/scripts/mangle_js.mjs"
          --terser "${EMSCRIPTEN_ROOT_PATH}/third_party/terser/terser.js" "$<TARGET_FILE:splinelab_web>"
  VERBATIM)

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
add_custom_command(OUTPUT "${site}/index.html"
  COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
          node --no-experimental-fetch "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
          --module "$<TARGET_FILE:splinelab_web>" --site-data "$<TARGET_FILE:splinelab_site_data>" --templates "${CMAKE_CURRENT_SOURCE_DIR}/site" --out "${site}"
  DEPENDS splinelab_web splinelab_site_data ${site_inputs} "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
  COMMENT "Generating the static site in ${site}")
add_custom_target(site ALL DEPENDS "${site}/index.html")
