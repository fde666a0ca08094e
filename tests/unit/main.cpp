#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "exercise/scene_support.hpp"

// The unit tests grade every demo's exercises without linking the demos.
int main(int argc, char** argv) {
    splinelab::exercise::use_every_scene_support();
    return doctest::Context(argc, argv).run();
}
