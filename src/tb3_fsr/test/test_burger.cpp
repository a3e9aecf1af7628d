#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tb3_fsr/common/burger.h"

using namespace tb3_fsr;

TEST(Burger, HeaderMatchesYaml) {
  const YAML::Node robot = YAML::LoadFile(std::string(TB3_FSR_CONFIG_DIR) + "/burger.yaml")["robot"];
  ASSERT_TRUE(robot);
  EXPECT_DOUBLE_EQ(robot["radius"].as<double>(), burger::kRadius);
  EXPECT_DOUBLE_EQ(robot["wheel_separation"].as<double>(), burger::kWheelSeparation);
  EXPECT_DOUBLE_EQ(robot["wheel_radius"].as<double>(), burger::kWheelRadius);
  EXPECT_DOUBLE_EQ(robot["max_linear"].as<double>(), burger::kMaxLinear);
  EXPECT_DOUBLE_EQ(robot["max_angular"].as<double>(), burger::kMaxAngular);
  EXPECT_NEAR(robot["max_wheel_rim"].as<double>(), burger::kMaxWheelRim, 1e-12);
  EXPECT_DOUBLE_EQ(robot["max_linear_accel"].as<double>(), burger::kMaxLinearAccel);
  EXPECT_DOUBLE_EQ(robot["max_angular_accel"].as<double>(), burger::kMaxAngularAccel);
}

TEST(Burger, WheelRimLimitIsReachableAlone) {
  EXPECT_NEAR(burger::kMaxWheelRim, 0.2272, 1e-12);
  EXPECT_LT(burger::kMaxLinear, burger::kMaxWheelRim);  // full speed straight is allowed
}
