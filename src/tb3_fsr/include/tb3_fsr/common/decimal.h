// Numbers given as text on a command line or in a queries file: the one parser of the CLIs (plan,
// localize_bag, rasterize_world).
#pragma once

#include <string>

namespace tb3_fsr {

// A plain decimal ([+-]digits[.digits][e[+-]digits]) that a double holds: no hex, inf or nan, which strtod
// would take. Empty when `text` is one (then `value` is set), else why not.
std::string parseDecimal(const std::string& text, double& value);

}  // namespace tb3_fsr
