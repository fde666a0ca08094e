// An Error's message in the active locale: its template translated and
// filled with the same values, or its fixed text looked up as a key.
#pragma once

#include <string>

#include "math/result.hpp"

namespace splinelab::i18n {

std::string error_text(const Error& error);

}  // namespace splinelab::i18n
