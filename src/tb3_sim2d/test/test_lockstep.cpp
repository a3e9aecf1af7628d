// The lockstep barrier: a step is complete once every node answered it and its promised commands arrived.
#include <gtest/gtest.h>

#include "tb3_sim2d/lockstep.h"

using tb3_sim2d::LockstepBarrier;

TEST(Lockstep, WaitsForEveryNodeAndItsCommands) {
  LockstepBarrier b({"/controller", "/localizer"});
  const int64_t step1 = 10'000'000, step2 = 20'000'000;
  EXPECT_FALSE(b.complete(step1));
  EXPECT_EQ(b.missing(step1), (std::vector<std::string>{"/controller", "/localizer"}));
  // The controller answers having sent its first command, which has not arrived yet.
  b.onAnswer("/controller", step1, 1);
  b.onAnswer("/localizer", step1, 0);
  EXPECT_FALSE(b.complete(step1));
  EXPECT_EQ(b.missing(step1), std::vector<std::string>{"/controller"});
  b.onCommand("/controller");
  EXPECT_TRUE(b.complete(step1));
  // The next step needs new answers; an answer to an old step does not count.
  EXPECT_FALSE(b.complete(step2));
  b.onAnswer("/controller", step1, 1);
  b.onAnswer("/localizer", step2, 0);
  EXPECT_EQ(b.missing(step2), std::vector<std::string>{"/controller"});
  b.onAnswer("/controller", step2, 1);  // idle: no new command
  EXPECT_TRUE(b.complete(step2));
}

TEST(Lockstep, CommandsLostBeforeTheConnectionHoldOneStepOnly) {
  // The controller's first command went out before the simulator's subscription was connected: never
  // delivered. That step times out; from then on the count is right again.
  LockstepBarrier b({"/controller"});
  b.onAnswer("/controller", 10, 1);
  EXPECT_FALSE(b.complete(10));
  b.forgetLostCommands();
  b.onAnswer("/controller", 20, 2);
  EXPECT_FALSE(b.complete(20));  // the second command is still in flight
  b.onCommand("/controller");
  EXPECT_TRUE(b.complete(20));
}

TEST(Lockstep, StrangersAreIgnoredAndNoNodesIsAlwaysComplete) {
  LockstepBarrier b({"/controller"});
  b.onAnswer("/other", 5, 0);
  b.onCommand("/other");
  EXPECT_FALSE(b.complete(5));
  EXPECT_TRUE(LockstepBarrier({}).complete(5));
}
