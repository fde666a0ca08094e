# The browser entry point: splinelab.js + splinelab.wasm, and the static site
# generated from the demo registry (scripts/make_site.mjs).
add_executable(splinelab_web main.cpp)
set_target_properties(splinelab_web PROPERTIES OUTPUT_NAME splinelab SUFFIX ".js")
target_link_libraries(splinelab_web PRIVATE splinelab_ui splinelab_imgui_backends)
include(WasmSiteSize)
splinelab_size_optimize(splinelab_web splinelab_ui splinelab_state splinelab_imgui splinelab_imgui_backends)
target_link_options(splinelab_web PRIVATE
  -Oz -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432
  -sMODULARIZE=1 -sEXPORT_NAME=createSplineLab -sINVOKE_RUN=0 -sEXIT_RUNTIME=0
  -sENVIRONMENT=web,node -sDYNAMIC_EXECUTION=0
  "-sEXPORTED_RUNTIME_METHODS=['callMain','ccall','UTF8ToString']"
  "-sEXPORTED_FUNCTIONS=['_main']")

# ---- the static site: pages from templates + the registry, no server logic
set(site "${CMAKE_BINARY_DIR}/site")
file(GLOB site_inputs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/site/*")
add_custom_command(OUTPUT "${site}/index.html"
  COMMAND "${CMAKE_COMMAND}" -E env NODE_PATH=/usr/share/nodejs
          node --no-experimental-fetch "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
          --module "$<TARGET_FILE:splinelab_web>" --templates "${CMAKE_CURRENT_SOURCE_DIR}/site" --out "${site}"
  DEPENDS splinelab_web ${site_inputs} "${PROJECT_SOURCE_DIR}/scripts/make_site.mjs"
  COMMENT "Generating the static site in ${site}")
add_custom_target(site ALL DEPENDS "${site}/index.html")
