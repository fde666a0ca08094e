cmake_minimum_required(VERSION 3.22)
project(SplineLab VERSION 0.1.0 LANGUAGES C CXX)

# One build, two targets: `cmake --preset native` (tests, desktop app, CLI)
# and `cmake --preset wasm` (the browser demos and the same unit tests under
# node). Third-party sources come from scripts/setup.sh, never from the tree.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPLINELAB_TESTS "Build the unit tests" ON)
option(SPLINELAB_APPS "Build the entry points (desktop app + CLI, or the web module)" ON)
option(SPLINELAB_BENCH "Build the benchmarks" ON)
set(SPLINELAB_CACHE "$ENV{HOME}/.cache/splinelab" CACHE PATH "Where scripts/setup.sh put third-party sources and builds")

# ccache, when present, makes rebuilds in fresh trees (CI, worktrees) cheap.
find_program(SPLINELAB_CCACHE ccache)
if(SPLINELAB_CCACHE AND NOT EMSCRIPTEN AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SPLINELAB_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Dependencies)

add_subdirectory(core)
if(SPLINELAB_APPS)
  if(EMSCRIPTEN)
    add_subdirectory(web)
  else()
    add_subdirectory(native)
  endif()
endif()
if(SPLINELAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPLINELAB_BENCH)
  add_subdirectory(tests/bench)
endif()
