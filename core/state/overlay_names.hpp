// The overlay switches of each demo's "overlays" object (docs/state-format.md,
// "Common fields"), so that every reader (the app, the CLI, exercises)
// refuses the same misspelt switch. The demos declare the same names with
// their labels and shortcuts (ui::OverlaySpecs); a UI test checks that the two
// lists agree.
#pragma once

#include <string>
#include <vector>

#include "json_fields.hpp"

namespace splinelab::state {

// The demo's overlay names in declaration order; empty for an unknown demo.
const std::vector<std::string>& overlay_names(const std::string& demo);

// An absent "overlays" passes; else it must be an object whose every key is
// one of the demo's overlay names and whose every value is true or false.
Result<void> check_overlays(const std::string& demo, const Json& fields);

}  // namespace splinelab::state
