// The map the benchmarks plan on by default, so that bench_planner and bench_controllers agree.
#pragma once

#include <string>

namespace tb3_fsr {

// The project's maps/bookstore.yaml under repo_dir once it is built, else the seed author's gmapping map in
// repo_dir/../shared/maps; empty when neither exists.
std::string defaultBookstoreMap(const std::string& repo_dir);

}  // namespace tb3_fsr
