// The profiles (tools/profile.h) the bindings run with, read once per process and name.
#pragma once

#include <string>

#include "tb3_fsr/tools/profile.h"

namespace tb3_fsr::python {

// Raises ValueError (naming the file and key) for a profile that cannot be loaded.
const Profile& cachedProfile(const std::string& name);

}  // namespace tb3_fsr::python
