// Profiles (issue 15): the YAML the nodes load, read by the tools without ROS. Profile default must give the
// core's defaults (what drive_plan and bench_controllers ran with before); profile report the seed's
// configuration as the issue states it; errors name the file and the key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tb3_fsr/common/params.h"
#include "tb3_fsr/tools/profile.h"

using namespace tb3_fsr;

namespace {

void expectSame(const PostureGains& a, const PostureGains& b) {
  EXPECT_EQ(a.k1, b.k1);
  EXPECT_EQ(a.k2, b.k2);
  EXPECT_EQ(a.k3, b.k3);
}

void expectSame(const PathControllerParams& a, const PathControllerParams& b) {
  expectSame(a.final_gains, b.final_gains);
  EXPECT_EQ(a.goal.position, b.goal.position);
  EXPECT_NEAR(a.goal.heading, b.goal.heading, 1e-15);
  EXPECT_EQ(a.turn_gain, b.turn_gain);
  EXPECT_NEAR(a.turn_tolerance, b.turn_tolerance, 1e-15);
  EXPECT_EQ(a.final_approach_timeout, b.final_approach_timeout);
  EXPECT_EQ(a.max_time_gap, b.max_time_gap);
  EXPECT_EQ(a.turn_acceleration, b.turn_acceleration);
  EXPECT_EQ(a.progress.timeout, b.progress.timeout);
  EXPECT_EQ(a.progress.distance, b.progress.distance);
  EXPECT_NEAR(a.progress.heading, b.progress.heading, 1e-15);
  EXPECT_EQ(a.rest.linear, b.rest.linear);
  EXPECT_EQ(a.rest.angular, b.rest.angular);
  EXPECT_EQ(a.rest.duration, b.rest.duration);
  EXPECT_EQ(a.limits.max_linear, b.limits.max_linear);
  EXPECT_EQ(a.limits.max_angular, b.limits.max_angular);
  EXPECT_NEAR(a.limits.max_wheel_rim, b.limits.max_wheel_rim, 1e-12);
  EXPECT_EQ(a.limits.half_wheel_separation, b.limits.half_wheel_separation);
  EXPECT_EQ(a.accel.max_linear, b.accel.max_linear);
  EXPECT_EQ(a.accel.max_angular, b.accel.max_angular);
}

std::filesystem::path scratchConfig(const std::string& profile_file, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tb3_profile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "profiles" / "bad");
  for (const char* f : {"planner.yaml", "burger.yaml", "controller_common.yaml", "posture_regulation.yaml",
                        "io_linearization.yaml", "profiles/bad/planner.yaml"})
    std::ofstream(dir / f) << "{}\n";
  std::ofstream(dir / "profiles" / "bad" / profile_file) << text;
  return dir;
}

}  // namespace

TEST(Profile, DefaultIsTheCoresDefaults) {
  const Profile p = loadProfile("default");
  const PlannerConfig planner;
  EXPECT_EQ(p.planner_name, "birrt");
  EXPECT_EQ(p.planner.common.time_budget, planner.common.time_budget);
  EXPECT_EQ(p.planner.common.seed, planner.common.seed);
  EXPECT_EQ(p.planner.birrt.shortcut, planner.birrt.shortcut);
  EXPECT_EQ(p.planner.birrt.shortcut_spacing, planner.birrt.shortcut_spacing);
  EXPECT_EQ(p.planner.birrt.roadmap_link_radius, planner.birrt.roadmap_link_radius);
  EXPECT_EQ(p.planner.birrt.trees.tree_size, planner.birrt.trees.tree_size);
  EXPECT_EQ(p.planner.birrt.trees.step, planner.birrt.trees.step);
  EXPECT_EQ(p.planner.birrt.trees.max_connect_edge, planner.birrt.trees.max_connect_edge);
  EXPECT_EQ(p.planner.birrt.trees.connections, planner.birrt.trees.connections);
  EXPECT_EQ(p.planner.birrt.trees.balance, planner.birrt.trees.balance);
  EXPECT_EQ(p.planner.birrt.trees.local_share, planner.birrt.trees.local_share);
  EXPECT_EQ(p.planner.birrt.trees.local_margin, planner.birrt.trees.local_margin);
  EXPECT_EQ(p.planner.birrt.roadmap_link_neighbours, planner.birrt.roadmap_link_neighbours);
  EXPECT_EQ(p.planner.birrt.improve_rounds, planner.birrt.improve_rounds);
  EXPECT_EQ(p.planner.birrt.improve_tolerance, planner.birrt.improve_tolerance);
  EXPECT_EQ(p.planner.birrt.improve_density, planner.birrt.improve_density);
  EXPECT_EQ(p.planner.birrt.improve_dense_samples, planner.birrt.improve_dense_samples);
  EXPECT_EQ(p.planner.ompl.range, planner.ompl.range);
  EXPECT_EQ(p.planner.ompl.anytime_budget, planner.ompl.anytime_budget);
  EXPECT_EQ(p.costmap.inflation_radius, CostmapParams{}.inflation_radius);
  expectSame(p.posture_common, PathControllerParams{});
  expectSame(p.tracking_common, PathControllerParams{});
  expectSame(p.waypoint.gains, WaypointParams{}.gains);
  EXPECT_EQ(p.waypoint.switch_tolerance, WaypointParams{}.switch_tolerance);
  EXPECT_TRUE(p.waypoint.turn_first);
  const TrackingParams t;
  EXPECT_EQ(p.tracking.gains.k1, t.gains.k1);
  EXPECT_EQ(p.tracking.gains.k2, t.gains.k2);
  EXPECT_EQ(p.tracking.gains.b, t.gains.b);
  EXPECT_EQ(p.tracking.reference, ReferenceKind::kContinuous);
  EXPECT_EQ(p.tracking.trajectory.max_speed, t.trajectory.max_speed);
  EXPECT_EQ(p.tracking.trajectory.max_wheel_rim, t.trajectory.max_wheel_rim);
  EXPECT_EQ(p.tracking.trajectory.max_acceleration, t.trajectory.max_acceleration);
  EXPECT_EQ(p.tracking.trajectory.max_turn_rate, t.trajectory.max_turn_rate);
  EXPECT_EQ(p.tracking.trajectory.max_turn_acceleration, t.trajectory.max_turn_acceleration);
  EXPECT_EQ(p.tracking.blend.max_deviation, t.blend.max_deviation);
  EXPECT_EQ(p.tracking.blend.min_blend, t.blend.min_blend);
  EXPECT_NEAR(p.tracking.blend.max_turn, t.blend.max_turn, 1e-15);
  EXPECT_EQ(p.tracking.blend.check_spacing, t.blend.check_spacing);
  EXPECT_EQ(p.tracking.blend.shrink, t.blend.shrink);
  EXPECT_EQ(p.tracking.polyline_speed, t.polyline_speed);
  EXPECT_EQ(p.tracking.switch_distance, t.switch_distance);
  EXPECT_EQ(p.tracking.switch_radius, t.switch_radius);
  EXPECT_EQ(p.tracking.settle_timeout, t.settle_timeout);
}

TEST(Profile, ReportIsTheSeedsCode) {
  const Profile p = loadProfile("report");
  EXPECT_EQ(p.planner.birrt.trees.connections, 1);
  EXPECT_EQ(p.planner.birrt.roadmap_link_radius, 0.0);
  EXPECT_FALSE(p.planner.birrt.shortcut);
  EXPECT_EQ(p.planner.birrt.trees.tree_size, 50);
  EXPECT_EQ(p.planner.birrt.trees.step, 0.8);
  EXPECT_EQ(p.planner.birrt.trees.max_connect_edge, 0.8);
  // The seed's growth and pipeline: what BiRRTPipelineParams::seedReport() gives the benchmarks.
  const BiRRTPipelineParams seed = BiRRTPipelineParams::seedReport();
  EXPECT_EQ(p.planner.birrt.trees.balance, seed.trees.balance);
  EXPECT_EQ(p.planner.birrt.trees.local_share, seed.trees.local_share);
  EXPECT_EQ(p.planner.birrt.improve_rounds, seed.improve_rounds);
  EXPECT_EQ(p.planner.birrt.roadmap_link_neighbours, seed.roadmap_link_neighbours);
  expectSame(p.waypoint.gains, {0.2, 1.2, 0.8});
  expectSame(p.posture_common.final_gains, {0.2, 1.2, 0.8});
  EXPECT_FALSE(p.waypoint.turn_first);
  EXPECT_EQ(p.posture_common.final_approach_timeout, 400.0);
  EXPECT_EQ(p.posture_common.progress.timeout, 400.0);
  EXPECT_EQ(p.tracking.gains.b, 0.2);
  EXPECT_EQ(p.tracking.gains.k1, 2.0);
  EXPECT_EQ(p.tracking.gains.k2, 1.5);
  EXPECT_EQ(p.tracking.reference, ReferenceKind::kPolyline);
  EXPECT_EQ(p.tracking.polyline_speed, 0.15);
  EXPECT_EQ(p.tracking.switch_radius, 0.2);
  expectSame(p.tracking_common.final_gains, {0.8, 1.2, 1.5});
  EXPECT_EQ(makeController(p, "iofl")->name(), "iofl");
  EXPECT_EQ(makeController(p, "posture")->name(), "posture");
  EXPECT_THROW(makeController(p, "pid"), std::invalid_argument);
}

TEST(Profile, ErrorsNameTheProfileAndTheKey) {
  try {
    loadProfile("nonesuch");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no profile 'nonesuch'"), std::string::npos) << e.what();
  }
  // The controller nodes' loaders and messages (control/controller_params.h), the files named.
  const auto bad_b = scratchConfig("io_linearization.yaml", "gains: {b: -1.0}\n");
  try {
    loadProfile("bad", bad_b.string());
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("io_linearization (bad): gains/b must be a number > 0 (got -1)"),
              std::string::npos)
        << e.what();
  }
  const auto bad_type = scratchConfig("io_linearization.yaml", "switch_radius: far\n");
  try {
    loadProfile("bad", bad_type.string());
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("io_linearization (bad): switch_radius must be a number"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(bad_type);
}

// The Python binding's keyword parameters: the planner.yaml keys over a profile, checked like the file's.
TEST(Profile, PlannerOverridesByKey) {
  Profile p = loadProfile("report");
  const CostmapParams costmap = p.costmap;
  overridePlannerParams(p, {{"connections", "3"}, {"shortcut", "true"}, {"seed", "7"}, {"planner", "ompl_rrtconnect"}});
  EXPECT_EQ(p.planner.birrt.trees.connections, 3);
  EXPECT_TRUE(p.planner.birrt.shortcut);
  EXPECT_EQ(p.planner.common.seed, 7u);
  EXPECT_EQ(p.planner_name, "ompl_rrtconnect");
  EXPECT_FALSE(p.planner.birrt.trees.balance);  // the profile's own value stays
  EXPECT_EQ(p.costmap.inflation_radius, costmap.inflation_radius);

  // The costmap's keys are no planner parameters: the costmap is made apart from the planner.
  EXPECT_THROW(overridePlannerParams(p, {{"inflation_radius", "0.3"}}), std::invalid_argument);
  EXPECT_THROW(overridePlannerParams(p, {{"conections", "3"}}), std::invalid_argument);
  try {
    overridePlannerParams(p, {{"connections", "many"}});
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("connections must be an integer"), std::string::npos) << e.what();
  }
  try {
    overridePlannerParams(p, {{"time_budget", "-1"}});
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("with overrides): time_budget must be a number > 0 (got -1)"),
              std::string::npos)
        << e.what();
  }
  // What only the struct's validate() knows, named by the files' label.
  try {
    overridePlannerParams(p, {{"local_share", "1.5"}});
    FAIL();
  } catch (const ParamError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("planner (report with overrides): ", 0), 0u) << what;
    EXPECT_NE(what.find("local_share must be in [0, 1]"), std::string::npos) << what;
  }
}
