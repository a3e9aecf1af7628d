// Movers: their walk (loop, back and forth, delay), stopping short of the robot, the laser and the robot's
// contacts with them, seeded start phases, and the world file keys movers, bitmap and base.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tb3_fsr/common/burger.h"
#include "tb3_sim2d/mover.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/scene.h"
#include "tb3_sim2d/simulator.h"
#include "tb3_sim2d/world_file.h"
#include "test_helpers.h"

using namespace tb3_sim2d;
using tb3_sim2d_test::idealDrive;
using tb3_sim2d_test::TempDir;

namespace {

constexpr double kFar = 100.0;  // a keep-out disc nowhere near
const Point2D kNowhere{kFar, kFar};

MoverConfig square(bool loop) {
  MoverConfig m;
  m.radius = 0.2;
  m.speed = 0.5;
  m.route = {{0, 0}, {2, 0}, {2, 1}};
  m.loop = loop;
  return m;
}

std::shared_ptr<PrimitiveWorld> room() {
  auto w = std::make_shared<PrimitiveWorld>();
  const double h = 3.05;
  w->addPolygon(wallPolygon({-h, -h}, {h, -h}, 0.1));
  w->addPolygon(wallPolygon({h, -h}, {h, h}, 0.1));
  w->addPolygon(wallPolygon({h, h}, {-h, h}, 0.1));
  w->addPolygon(wallPolygon({-h, h}, {-h, -h}, 0.1));
  return w;
}

void walk(Mover& m, double seconds, double start = 0.0) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.01)); ++i) m.advance(start + i * 0.01, 0.01, kNowhere, 0.1);
}

}  // namespace

TEST(Mover, LoopGoesRoundBackToTheFirstPoint) {
  Mover m(square(true));
  EXPECT_NEAR(m.cycleLength(), 2.0 + 1.0 + std::sqrt(5.0), 1e-12);
  walk(m, 4.0);  // 2 m: at the corner (2, 0)
  EXPECT_NEAR(m.position().x, 2.0, 1e-9);
  EXPECT_NEAR(m.position().y, 0.0, 1e-9);
  walk(m, 3.0, 4.0);  // 1 m up, 0.5 m back along the closing segment towards (0, 0)
  const double u = 0.5 / std::sqrt(5.0);
  EXPECT_NEAR(m.position().x, 2.0 - 2.0 * u, 1e-9);
  EXPECT_NEAR(m.position().y, 1.0 - u, 1e-9);
  EXPECT_NEAR(m.positionAt(m.cycleLength()).x, 0.0, 1e-12);  // a cycle ends where it began
}

TEST(Mover, WithoutLoopGoesBackAndForth) {
  Mover m(square(false));
  EXPECT_NEAR(m.cycleLength(), 6.0, 1e-12);
  walk(m, 8.0);  // 3 m out to (2, 1), then 1 m back: (2, 0)
  EXPECT_NEAR(m.position().x, 2.0, 1e-9);
  EXPECT_NEAR(m.position().y, 0.0, 1e-9);
  walk(m, 4.0, 8.0);  // 2 m more: home
  EXPECT_NEAR(m.position().x, 0.0, 1e-9);
  EXPECT_NEAR(m.position().y, 0.0, 1e-9);
}

TEST(Mover, WaitsForItsStartDelayAndStartsAtItsPhase) {
  MoverConfig c = square(true);
  c.start_delay = 1.0;
  Mover m(c, 1.0);
  EXPECT_NEAR(m.position().x, 1.0, 1e-12);
  walk(m, 1.0);
  EXPECT_NEAR(m.position().x, 1.0, 1e-12);  // still waiting
  walk(m, 1.0, 1.0);
  EXPECT_NEAR(m.position().x, 1.5, 1e-9);
}

TEST(Mover, StopsAtContactWithTheRobotAndGoesOnWhenItLeaves) {
  Mover m(square(true));
  const Point2D robot{1.0, 0.0};
  const double r = tb3_fsr::burger::kRadius;
  bool stopped = false;
  for (int i = 0; i < 400; ++i) stopped = m.advance(i * 0.01, 0.01, robot, r);
  EXPECT_TRUE(stopped);
  // Touching, never overlapping: the mover stands at the contact distance, within the tolerance.
  EXPECT_NEAR(tb3_fsr::distance(m.position(), robot), 0.2 + r, 1e-6);
  EXPECT_GE(tb3_fsr::distance(m.position(), robot), 0.2 + r);
  EXPECT_FALSE(m.advance(4.0, 0.01, kNowhere, r));
  EXPECT_GT(m.position().x, 1.0 - 0.2 - r + 0.004);
}

TEST(Mover, BadConfigurationsAreNamed) {
  MoverConfig c = square(true);
  c.radius = 0.0;
  EXPECT_NE(validate(c).find("radius"), std::string::npos);
  c = square(true);
  c.speed = -1.0;
  EXPECT_NE(validate(c).find("speed"), std::string::npos);
  c = square(true);
  c.route = {{0, 0}};
  EXPECT_NE(validate(c).find("route"), std::string::npos);
  c = square(true);
  c.route = {{0, 0}, {0, 0}, {1, 0}};
  EXPECT_NE(validate(c).find("coincide"), std::string::npos);
  c = square(true);
  c.start_delay = NAN;
  EXPECT_NE(validate(c).find("start_delay"), std::string::npos);
  EXPECT_THROW(Mover{c}, std::invalid_argument);
}

TEST(Scene, TheLaserSeesMoversAndTheWorld) {
  std::vector<Mover> movers{Mover(square(true), 1.0)};  // a disc of radius 0.2 at (1, 0)
  const Scene scene(room(), movers);
  EXPECT_NEAR(scene.castRay({-1.0, 0.0}, 0.0, 3.5), 1.8, 1e-9);
  EXPECT_NEAR(scene.castRay({-1.0, 0.0}, M_PI, 3.5), 2.0, 1e-9);  // the wall's face at -3
  const auto fan = scene.castRays({-1.0, 0.0}, 0.0, M_PI / 2, 4, 3.5);
  EXPECT_NEAR(fan[0], 1.8, 1e-9);
  EXPECT_NEAR(fan[2], 2.0, 1e-9);
  EXPECT_TRUE(std::isinf(scene.castRay({-1.0, 0.0}, 0.0, 1.5)));  // beyond max_range: no return
  EXPECT_TRUE(scene.discCollides({1.25, 0.0}, 0.1));
  EXPECT_FALSE(scene.discCollides({1.35, 0.0}, 0.1));
  EXPECT_EQ(scene.moversTouching({1.25, 0.0}, 0.1), std::vector<int>{0});
}

TEST(SimulatorMovers, TheRobotStopsAtAMoverAndTheContactSaysSo) {
  // A mover standing in its (long) delay at (0, 0); the robot drives at it.
  MoverConfig c = square(true);
  c.start_delay = 1e6;
  Simulator sim(room(), idealDrive(), {-0.5, 0.0, 0.0}, {c});
  for (int i = 0; i < 600; ++i) {
    sim.setCommand({0.2, 0.0});
    sim.step();
  }
  ASSERT_TRUE(sim.inCollision());
  EXPECT_NEAR(sim.pose().x, -0.2 - tb3_fsr::burger::kRadius, 1e-5);
  EXPECT_FALSE(sim.contact().static_world);
  EXPECT_EQ(sim.contact().movers, std::vector<int>{0});
  EXPECT_FALSE(sim.contact().robot_at_rest);  // the robot drove into it
  const auto scan = sim.scan();
  EXPECT_LT(scan[0], 0.2);  // the laser sees it right in front (beam 0 points forward)
}

TEST(SimulatorMovers, AMoverRunsIntoTheStoppedRobot) {
  Simulator sim(room(), idealDrive(), {1.0, 0.0, 0.0}, {square(true)});
  for (int i = 0; i < 400; ++i) sim.step();
  ASSERT_TRUE(sim.inCollision());
  EXPECT_TRUE(sim.contact().robot_at_rest);
  EXPECT_EQ(sim.contact().movers, std::vector<int>{0});
  EXPECT_NEAR(tb3_fsr::distance(sim.movers()[0].position(), {1.0, 0.0}), 0.2 + tb3_fsr::burger::kRadius, 1e-6);
  // The robot is taken away: the contact ends and the mover walks on.
  ASSERT_EQ(sim.teleport({-2.0, -2.0, 0.0}), TeleportStatus::kDone);
  EXPECT_FALSE(sim.inCollision());
  EXPECT_FALSE(sim.contact().robot_at_rest);
  const double x = sim.movers()[0].position().x;
  sim.step();
  EXPECT_GT(sim.movers()[0].position().x, x);
}

// Contacts begun (rising edges) while the robot, stopped in the mover's way until the mover has stood against
// it for 0.5 s, drives on ahead along the mover's route at 0.2 m/s for `drive` s, then stops (with the Burger's
// acceleration limits); `at_rest` counts those begun with the robot standing.
struct Pushes {
  int contacts = 0, at_rest = 0;
  double gap_at_release = -1.0;  // the mover's distance to the footprint when the contact ended (-1: it did not)
};
Pushes pushAlong(const SimulatorConfig& config, double mover_speed, double drive) {
  MoverConfig m = square(false);
  m.speed = mover_speed;
  Simulator sim(room(), config, {1.0, 0.0, 0.0}, {m});
  Pushes p;
  bool was = false;
  double start = -1.0;
  for (int i = 0; i < 1200; ++i) {
    if (start >= 0.0 && sim.time() > start) sim.setCommand({sim.time() < start + drive ? 0.2 : 0.0, 0.0});
    sim.step();
    const bool now = !sim.contact().movers.empty();
    if (now && !was) ++p.contacts, p.at_rest += sim.contact().robot_at_rest ? 1 : 0;
    if (now && start < 0.0) start = sim.time() + 0.5;
    if (was && !now && p.gap_at_release < 0.0)
      p.gap_at_release = tb3_fsr::distance(sim.movers()[0].position(), {sim.pose().x, sim.pose().y}) - 0.2 -
                         tb3_fsr::burger::kRadius;
    was = now;
  }
  return p;
}

TEST(SimulatorMovers, AMoverThatFollowsTheRobotOutOfItsWayIsOneContact) {
  // The mover (0.5 m/s) presses on the robot as it drives on ahead of it and stops again: one push, begun
  // with the robot at rest.
  const SimulatorConfig config;
  const Pushes follow = pushAlong(config, 0.5, 1.5);
  EXPECT_EQ(follow.contacts, 1);
  EXPECT_EQ(follow.at_rest, 1);
  EXPECT_LT(follow.gap_at_release, 0.0);  // it never let go
  // Released at the margin, the robot leaves the contact at 2 mm a step, and the mover catches it again as it
  // slows: a second contact, begun with the robot moving.
  SimulatorConfig at_margin = config;
  at_margin.mover_release = at_margin.contact_margin;
  const Pushes twice = pushAlong(at_margin, 0.5, 1.5);
  EXPECT_EQ(twice.contacts, 2);
  EXPECT_EQ(twice.at_rest, 1);
  // A slower mover (0.1 m/s) is left behind: its contact ends once the gap has opened past mover_release.
  const Pushes left = pushAlong(config, 0.1, 1e9);
  EXPECT_EQ(left.contacts, 1);
  EXPECT_GT(left.gap_at_release, config.mover_release);
  EXPECT_LT(left.gap_at_release, config.mover_release + 0.002);  // within a step (1 mm at 0.1 m/s)
  // A mover release below the contact margin is refused.
  SimulatorConfig bad = config;
  bad.mover_release = 0.5 * bad.contact_margin;
  EXPECT_NE(validate(bad).find("mover_release"), std::string::npos);
}

TEST(SimulatorMovers, RandomPhasesAreSeededAndKeepTheStartFree) {
  SimulatorConfig config = idealDrive();
  config.mover_random_phase = true;
  config.mover_seed = 7;
  const std::vector<MoverConfig> movers{square(true), square(false)};
  Simulator a(room(), config, {1.0, 0.0, 0.0}, movers), b(room(), config, {1.0, 0.0, 0.0}, movers);
  config.mover_seed = 8;
  Simulator other(room(), config, {1.0, 0.0, 0.0}, movers);
  for (std::size_t i = 0; i < movers.size(); ++i) {
    EXPECT_EQ(a.movers()[i].phase(), b.movers()[i].phase());
    EXPECT_GE(tb3_fsr::distance(a.movers()[i].position(), {1.0, 0.0}), 0.2 + tb3_fsr::burger::kRadius);
  }
  EXPECT_NE(a.movers()[0].phase(), other.movers()[0].phase());
  // Without random phases a mover whose start overlaps the robot's is refused, by index.
  try {
    Simulator bad(room(), idealDrive(), {0.1, 0.0, 0.0}, movers);
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mover 0"), std::string::npos) << e.what();
  }
}

TEST(SimulatorMovers, TeleportOntoAMoverIsRefusedAndResetBringsThemBack) {
  Simulator sim(room(), idealDrive(), {-2.0, -2.0, 0.0}, {square(true)});
  EXPECT_EQ(sim.teleport({0.1, 0.0, 0.0}), TeleportStatus::kCollides);
  for (int i = 0; i < 100; ++i) sim.step();
  EXPECT_NEAR(sim.movers()[0].position().x, 0.5, 1e-9);
  sim.reset();
  EXPECT_NEAR(sim.movers()[0].position().x, 0.0, 1e-12);
}

TEST(WorldFileMovers, MoversBaseAndBitmap) {
  TempDir dir;
  dir.write("base.yaml",
            "name: base\nstart: [0.5, 0.5, 0.0]\n"
            "walls:\n  - {from: [-3, -3], to: [3, -3]}\n  - {from: [3, -3], to: [3, 3]}\n"
            "  - {from: [3, 3], to: [-3, 3]}\n  - {from: [-3, 3], to: [-3, -3]}\n"
            "movers:\n  - {radius: 0.25, speed: 0.6, route: [[-2, -2], [2, -2]], loop: false}\n");
  // 60 x 60 cells of 0.1 m at (-3, -3) (outside a bitmap is solid): one occupied column at x 0.0..0.1, y 1.5..3.
  std::vector<unsigned char> px(60 * 60, 254);
  for (int row = 0; row < 15; ++row) px[row * 60 + 30] = 0;
  dir.writePgm("map.pgm", 60, px);
  dir.write("map.yaml",
            "image: map.pgm\nresolution: 0.1\norigin: [-3.0, -3.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
            "free_thresh: 0.196\n");
  const std::string path = dir.write(
      "extended.yaml",
      "base: base.yaml\nbitmap: map.yaml\nrectangles:\n  - {center: [2.0, 0.0], size: [0.4, 0.4]}\n"
      "movers:\n  - {radius: 0.2, speed: 0.5, route: [[-2, 0], [-1.5, 0]], start_delay: 2.0}\n");
  const WorldFile f = loadWorld(path);
  EXPECT_EQ(f.name, "extended");
  ASSERT_TRUE(f.start.has_value());  // the base's start
  EXPECT_NEAR(f.start->x, 0.5, 1e-12);
  EXPECT_TRUE(f.bitmap);
  ASSERT_TRUE(f.shapes);
  EXPECT_EQ(f.shapes->size(), 5u);  // the base's 4 walls and the box
  ASSERT_EQ(f.movers.size(), 2u);
  EXPECT_FALSE(f.movers[0].loop);
  EXPECT_TRUE(f.movers[1].loop);
  EXPECT_DOUBLE_EQ(f.movers[1].start_delay, 2.0);
  // The static part is the walls, the box and the bitmap's column.
  EXPECT_NEAR(f.world->castRay({1.0, 0.0}, 0.0, 3.5), 0.8, 1e-9);          // the box
  // The bitmap's cells sit at its float32 resolution (map_server's type): 0.05f is 0.05 + 7e-10.
  EXPECT_NEAR(f.world->castRay({-0.5, 2.0}, 0.0, 3.5), 0.5, 1e-7);         // the bitmap's column
  EXPECT_NEAR(f.world->castRay({-0.5, 0.0}, 0.0, 3.5), 2.3, 1e-9);         // below the column: the box
  EXPECT_NEAR(f.world->castRay({-0.5, 0.0}, M_PI / 2, 3.5), 2.95, 1e-9);   // the top wall's face
}

TEST(WorldFileMovers, BadEntriesNameTheFileAndTheEntry) {
  TempDir dir;
  const std::string walls = "walls:\n  - {from: [-3, -3], to: [3, -3]}\n  - {from: [3, -3], to: [3, 3]}\n"
                            "  - {from: [3, 3], to: [-3, 3]}\n  - {from: [-3, 3], to: [-3, -3]}\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"movers:\n  - {radius: -1, speed: 0.6, route: [[0, 0], [1, 0]]}\n", "movers[0]"},
      {"movers:\n  - {radius: 0.2, route: [[0, 0], [1, 0]]}\n", "movers[0].speed"},
      {"movers:\n  - {radius: 0.2, speed: 0.6, route: [[0, 0]]}\n", "movers[0].route"},
      {"movers:\n  - {radius: 0.2, speed: 0.6, route: [[0, 0], [1, x]]}\n", "movers[0].route[1][1]"},
      {"movers:\n  - {radius: 0.2, speed: 0.6, route: [[0, 0], [1, 0]], loop: maybe}\n", "movers[0].loop"},
      {"movers:\n  - {radius: 0.2, speed: 0.6, route: [[0, 0], [1, 0]], colour: red}\n", "movers[0]"},
      {"movers:\n  - {radius: 0.2, speed: 0.6, route: [[0, 0], [2.9, 0]]}\n", "movers[0].route"},  // into a wall
      {"movers: {radius: 0.2}\n", "movers"},
      {"bitmap: missing.yaml\n", "bitmap"},
      {"base: missing.yaml\n", ""},
      {"base: self.yaml\n", "base"},
  };
  for (const auto& [text, entry] : cases) {
    const std::string path = dir.write("self.yaml", walls + text);
    try {
      loadWorld(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const WorldLoadError& e) {
      if (!entry.empty()) {
        EXPECT_EQ(e.field(), entry) << text << " -> " << e.what();
      }
      if (text.rfind("base: missing", 0) == 0) {
        EXPECT_NE(e.file().find("missing.yaml"), std::string::npos) << e.what();
      } else {
        EXPECT_EQ(e.file(), path) << e.what();
      }
    }
  }
}

TEST(WorldFileMovers, OurObstacleWorlds) {
  const std::string dir = TB3_SIM2D_WORLDS_DIR;
  const WorldFile bookstore = loadWorld(dir + "/bookstore.yaml");
  const WorldFile boxes = loadWorld(dir + "/bookstore_boxes.yaml");
  const WorldFile movers = loadWorld(dir + "/bookstore_movers.yaml");
  EXPECT_EQ(boxes.shapes->size(), bookstore.shapes->size() + 3);
  EXPECT_TRUE(boxes.movers.empty());
  EXPECT_EQ(movers.movers.size(), 4u);
  EXPECT_EQ(movers.shapes->size(), bookstore.shapes->size());
  const WorldFile open = loadWorld(dir + "/doorway.yaml");
  const WorldFile blocked = loadWorld(dir + "/doorway_blocked.yaml");
  EXPECT_EQ(blocked.shapes->size(), open.shapes->size() + 1);
  // The wall between the rooms is x = 0 with a 1 m door around y = 0, and the box closes it: the Burger passes
  // the open door, never the blocked one.
  const double r = tb3_fsr::burger::kRadius;
  bool open_passage = true;
  for (double x = -1.5; x <= 1.5; x += 0.02) open_passage = open_passage && !open.world->discCollides({x, 0.0}, r);
  EXPECT_TRUE(open_passage);
  EXPECT_NEAR(open.world->castRay({0.0, 0.0}, M_PI / 2, 3.5), 0.5, 1e-9);  // the door's jamb
  for (double y = -0.45; y <= 0.45; y += 0.05) EXPECT_TRUE(blocked.world->discCollides({0.0, y}, r)) << y;
  for (const WorldFile* f : {&boxes, &movers, &open, &blocked}) {
    ASSERT_TRUE(f->start.has_value()) << f->name;
    EXPECT_FALSE(f->world->discCollides({f->start->x, f->start->y}, r + 0.2)) << f->name;
  }
}

TEST(SimulatorMovers, ClearanceIsToTheStaticWorldOnly) {
  // In the room (faces at +-3 m) with a mover standing right next to the robot.
  MoverConfig c = square(true);
  c.start_delay = 1e6;
  Simulator sim(room(), idealDrive(), {2.0, 0.5, 0.0}, {c});
  EXPECT_NEAR(room()->clearance({2.0, 0.5}, 5.0), 1.0, 1e-3);
  EXPECT_LE(room()->clearance({2.0, 0.5}, 5.0), 1.0);
  EXPECT_NEAR(sim.clearance(), 1.0 - tb3_fsr::burger::kRadius, 1e-3);
  EXPECT_NEAR(sim.clearance(0.5), 0.5, 1e-12);  // capped
  ASSERT_EQ(sim.teleport({0.0, 0.36, 0.0}), TeleportStatus::kDone);  // 0.01 m from the mover: it does not count
  EXPECT_NEAR(sim.clearance(), 2.0, 1e-12);
  EXPECT_EQ(room()->clearance({3.05, 0.0}, 1.0), 0.0);  // inside the wall
}
