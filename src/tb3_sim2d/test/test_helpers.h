// Small worlds, files and configurations for the core tests.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "tb3_fsr/common/occupancy_grid.h"
#include "tb3_sim2d/simulator.h"

namespace tb3_sim2d_test {

// A drive that reaches any command within one step (acceleration limits far beyond the Burger's), for the
// tests of kinematics, limits and bookkeeping that compare against closed forms of constant velocity.
inline tb3_sim2d::SimulatorConfig idealDrive() {
  tb3_sim2d::SimulatorConfig c;
  c.robot.accel = {1e6, 1e6};
  return c;
}

// A temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/tb3_sim2d_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf " + path_).c_str()); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  // A binary PGM (P5) of `rows` given top row first, one byte per pixel.
  std::string writePgm(const std::string& name, int width, const std::vector<unsigned char>& pixels) const {
    const std::string p = path_ + "/" + name;
    std::ofstream f(p, std::ios::binary);
    f << "P5\n" << width << " " << pixels.size() / width << "\n255\n";
    f.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
    return p;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace tb3_sim2d_test
