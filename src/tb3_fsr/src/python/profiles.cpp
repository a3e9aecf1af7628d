#include "profiles.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include <pybind11/pybind11.h>

namespace tb3_fsr::python {

const Profile& cachedProfile(const std::string& name) {
  static std::map<std::string, Profile> profiles;  // std::map: references stay valid as it grows
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = profiles.find(name);
  if (it == profiles.end()) {
    try {
      it = profiles.emplace(name, loadProfile(name)).first;
    } catch (const std::runtime_error& e) {
      throw pybind11::value_error(e.what());
    }
  }
  return it->second;
}

}  // namespace tb3_fsr::python
