#include "tb3_fsr/tools/bench_maps.h"

#include <fstream>

namespace tb3_fsr {

std::vector<std::string> bookstoreMaps(const std::string& repo_dir) {
  std::vector<std::string> out;
  for (const std::string& m : {repo_dir + "/maps/bookstore.yaml", repo_dir + "/../shared/maps/bookstore_gmapping.yaml"})
    if (std::ifstream(m).good()) out.push_back(m);
  return out;
}

std::string defaultBookstoreMap(const std::string& repo_dir) {
  const std::vector<std::string> maps = bookstoreMaps(repo_dir);
  return maps.empty() ? std::string() : maps.front();
}

}  // namespace tb3_fsr
