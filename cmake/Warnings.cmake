# Strict warnings for our own code (as earcut.hpp does); third-party code is
# included as SYSTEM so its warnings stay out of the way.
add_library(splinelab_warnings INTERFACE)
target_compile_options(splinelab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror)
