#include "tb3_fsr/tools/bench_maps.h"

#include <fstream>

namespace tb3_fsr {

std::string defaultBookstoreMap(const std::string& repo_dir) {
  for (const std::string& m : {repo_dir + "/maps/bookstore.yaml", repo_dir + "/../shared/maps/bookstore_gmapping.yaml"})
    if (std::ifstream(m).good()) return m;
  return {};
}

}  // namespace tb3_fsr
