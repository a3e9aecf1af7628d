// The map_server loader: pixel rules for every mode and negate on small hand-made images, and a clear
// error naming the file and the field for every malformed input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tb3_fsr/common/map_io.h"

using namespace tb3_fsr;

namespace {

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/tb3_map_io_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  std::string writeImage(const std::string& name, const cv::Mat& img) {
    const std::string path = dir_ + "/" + name;
    EXPECT_TRUE(cv::imwrite(path, img));
    return path;
  }
  std::string yaml(const std::string& image, const std::string& extra = "", const std::string& negate = "0",
                   const std::string& res = "0.05", const std::string& occ = "0.65",
                   const std::string& free = "0.196") {
    return write("map.yaml", "image: " + image + "\nresolution: " + res + "\norigin: [-1.0, 2.0, 0.0]\nnegate: " +
                                 negate + "\noccupied_thresh: " + occ + "\nfree_thresh: " + free + "\n" + extra);
  }
  // Expects loadMap to fail with an error that names the YAML file and the given field.
  void expectError(const std::string& yaml_path, const std::string& field) {
    try {
      loadMap(yaml_path);
      FAIL() << "no error for field " << field;
    } catch (const MapLoadError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_NE(std::string(e.what()).find(yaml_path), std::string::npos) << e.what();
      if (!field.empty()) {
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      }
    }
  }

  std::string dir_;
};

// One row of grey pixels, top row first: 0, 254, 205, 128, 255, 50; second row all 0.
cv::Mat greyImage() {
  cv::Mat img(2, 6, CV_8UC1, cv::Scalar(0));
  const unsigned char top[] = {0, 254, 205, 128, 255, 50};
  for (int i = 0; i < 6; ++i) img.at<unsigned char>(0, i) = top[i];
  return img;
}

std::vector<int> topRow(const OccupancyGrid& g) {
  std::vector<int> v;
  for (int x = 0; x < g.width; ++x) v.push_back(g.at({x, g.height - 1}));
  return v;
}

}  // namespace

TEST_F(MapIoTest, TrinaryPgm) {
  writeImage("m.pgm", greyImage());
  const OccupancyGrid g = loadMap(yaml("m.pgm"));
  EXPECT_EQ(g.width, 6);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.resolution, static_cast<double>(0.05f));  // what /map's float32 carries
  EXPECT_DOUBLE_EQ(g.origin.x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin.y, 2.0);
  // 205 is just above free_thresh (50/255 = 0.19608 > 0.196): unknown, as map_server says.
  EXPECT_EQ(topRow(g), (std::vector<int>{100, 0, -1, -1, 0, 100}));
  for (int x = 0; x < 6; ++x) EXPECT_EQ(g.at({x, 0}), 100);  // image bottom row is grid row 0
}

TEST_F(MapIoTest, ScaleMode) {
  writeImage("m.pgm", greyImage());
  const OccupancyGrid g = loadMap(yaml("m.pgm", "mode: scale\n"));
  // 128: occ = 127/255, ratio = (occ - 0.196) / (0.65 - 0.196), value = int(1 + 98 ratio) = 66.
  EXPECT_EQ(topRow(g), (std::vector<int>{100, 0, 1, 66, 0, 100}));
}

TEST_F(MapIoTest, RawMode) {
  writeImage("m.pgm", greyImage());
  const OccupancyGrid g = loadMap(yaml("m.pgm", "mode: raw\n"));
  // Raw copies the byte: 254 -> -2, 205 -> -51, 128 -> -128, 255 -> -1 as int8.
  EXPECT_EQ(topRow(g), (std::vector<int>{0, -2, -51, -128, -1, 50}));
}

TEST_F(MapIoTest, NegateTrinaryAndRaw) {
  writeImage("m.pgm", greyImage());
  OccupancyGrid g = loadMap(yaml("m.pgm", "", "1"));
  // Negated: 0 -> 255 (free), 254 -> 1 (occupied), 205 -> 50 (occupied), 128 -> 127 and 50 -> 205 (unknown).
  EXPECT_EQ(topRow(g), (std::vector<int>{0, 100, 100, -1, 100, -1}));
  g = loadMap(yaml("m.pgm", "mode: raw\n", "1"));
  EXPECT_EQ(topRow(g), (std::vector<int>{-1, 1, 50, 127, 0, -51}));
}

TEST_F(MapIoTest, PngWithAlpha) {
  cv::Mat img(1, 3, CV_8UC4);
  img.at<cv::Vec4b>(0, 0) = {128, 128, 128, 0};    // transparent mid grey
  img.at<cv::Vec4b>(0, 1) = {128, 128, 128, 255};  // opaque mid grey
  img.at<cv::Vec4b>(0, 2) = {0, 0, 0, 255};
  writeImage("m.png", img);
  // Scale mode ignores alpha in the average; a transparent pixel in between is unknown.
  OccupancyGrid g = loadMap(yaml("m.png", "mode: scale\n"));
  EXPECT_EQ(topRow(g), (std::vector<int>{-1, 66, 100}));
  // Trinary mode averages alpha in: (128*3 + 0) / 4 = 96 -> occ 0.62 -> unknown; (0*3+255)/4 = 63.75 -> occupied.
  g = loadMap(yaml("m.png"));
  EXPECT_EQ(topRow(g), (std::vector<int>{-1, -1, 100}));
}

TEST_F(MapIoTest, CellCoordinates) {
  writeImage("m.pgm", greyImage());
  const OccupancyGrid g = loadMap(yaml("m.pgm"));
  const Cell c = g.worldToCell(-1.0 + 0.12, 2.0 + 0.07);
  EXPECT_EQ(c.x, 2);
  EXPECT_EQ(c.y, 1);
  const Point2D p = g.cellToWorld(c);
  const double res = 0.05f;  // the YAML's 0.05 as /map carries it
  EXPECT_NEAR(p.x, -1.0 + 2.5 * res, 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 1.5 * res, 1e-12);
  EXPECT_FALSE(g.containsWorld(-1.01, 2.0));
}

TEST_F(MapIoTest, MalformedInputsNameFileAndField) {
  writeImage("m.pgm", greyImage());
  expectError(dir_ + "/absent.yaml", "");
  expectError(write("bad.yaml", "image: [unclosed\nresolution: 0.05\n"), "");
  expectError(write("list.yaml", "- 1\n- 2\n"), "");
  expectError(write("noimg.yaml", "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                                  "free_thresh: 0.196\n"),
              "image");
  expectError(write("nores.yaml", "image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                                  "free_thresh: 0.196\n"),
              "resolution");
  expectError(yaml("m.pgm", "", "0", "-0.05"), "resolution");
  expectError(yaml("m.pgm", "", "0", "0"), "resolution");
  expectError(yaml("m.pgm", "", "0", "abc"), "resolution");
  // Positive doubles that /map's float32 cannot carry: 0 and infinity once rounded.
  expectError(yaml("m.pgm", "", "0", "1e-300"), "resolution");
  expectError(yaml("m.pgm", "", "0", "1e300"), "resolution");
  expectError(yaml("missing.pgm"), "image");
  write("garbage.pgm", "this is not an image");
  expectError(yaml("garbage.pgm"), "image");
  expectError(yaml("m.pgm", "", "0", "0.05", "1.5"), "occupied_thresh");
  expectError(yaml("m.pgm", "", "0", "0.05", "0.65", "-0.1"), "free_thresh");
  expectError(yaml("m.pgm", "", "0", "0.05", "0.3", "0.5"), "free_thresh");
  expectError(yaml("m.pgm", "mode: fancy\n"), "mode");
  expectError(yaml("m.pgm", "", "maybe"), "negate");
  expectError(write("origin.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
              "origin");
}

TEST(SharedMap, BookstoreGmappingCounts) {
  const std::string path = std::string(TB3_SHARED_MAPS_DIR) + "/bookstore_gmapping.yaml";
  if (!std::ifstream(path).good()) GTEST_SKIP() << "absent: " << path;
  const OccupancyGrid g = loadMap(path);
  EXPECT_EQ(g.width, 384);
  EXPECT_EQ(g.height, 384);
  EXPECT_DOUBLE_EQ(g.origin.x, -10.0);
  EXPECT_DOUBLE_EQ(g.origin.y, -10.0);
  int occupied = 0, free = 0, unknown = 0;
  for (int8_t v : g.data) {
    if (v == 100) ++occupied;
    else if (v == 0) ++free;
    else if (v == -1) ++unknown;
  }
  EXPECT_EQ(occupied, 4909);
  EXPECT_EQ(free, 62036);
  EXPECT_EQ(unknown, 80511);
}

TEST_F(MapIoTest, ImagesBeyondTheCellCapAreRefused) {
  writeImage("m.pgm", greyImage());  // 12 cells
  EXPECT_EQ(loadMap(yaml("m.pgm"), 12).data.size(), 12u);
  try {
    loadMap(yaml("m.pgm"), 11);
    FAIL() << "a 12-cell image loaded under a cap of 11";
  } catch (const MapLoadError& e) {
    EXPECT_EQ(e.field(), "image");
    EXPECT_NE(std::string(e.what()).find("exceed max_map_cells (11)"), std::string::npos) << e.what();
  }
}
