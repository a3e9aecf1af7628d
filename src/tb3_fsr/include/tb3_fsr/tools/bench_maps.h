// The maps the benchmarks plan on by default, so that bench_planner and bench_controllers agree.
#pragma once

#include <string>
#include <vector>

namespace tb3_fsr {

// The bookstore maps that exist under repo_dir, in order: the project's maps/bookstore.yaml once it is built,
// the seed author's gmapping map in repo_dir/../shared/maps.
std::vector<std::string> bookstoreMaps(const std::string& repo_dir);

// The first of bookstoreMaps(); empty when neither exists.
std::string defaultBookstoreMap(const std::string& repo_dir);

}  // namespace tb3_fsr
