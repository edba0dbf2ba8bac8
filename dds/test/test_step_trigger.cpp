// The DDS planner's step clock (dds/src/step_trigger.hpp), without DDS.

#include <gtest/gtest.h>

#include <cmath>

#include "mrtt/error.hpp"
#include "step_trigger.hpp"

namespace mrtt::dds_io {
namespace {

TEST(StepTrigger, AStepIsDueOnceEveryRobotReportedIt) {
  StepTrigger trigger(3, 0.5, 1.0);
  EXPECT_FALSE(trigger.due(0.0));
  EXPECT_FALSE(trigger.deadline());
  trigger.report(0, 2.0, 10.0);
  trigger.report(2, 2.0, 10.1);
  EXPECT_FALSE(trigger.due(10.2));
  EXPECT_EQ(trigger.deadline(), 11.0);
  trigger.report(1, 2.25, 10.3);  // a later stamp counts too
  EXPECT_EQ(trigger.due(10.3), 2.0) << "planned at the stamp that opened it";
  trigger.planned();
  EXPECT_FALSE(trigger.due(10.3));

  trigger.report(0, 2.2, 10.4);  // less than dt / 2 after the last step: only a pose
  EXPECT_FALSE(trigger.due(20.0));
  trigger.report(0, 2.5, 10.6);
  trigger.report(2, 2.5, 10.6);
  EXPECT_FALSE(trigger.due(10.6));
  trigger.report(1, 2.5, 10.7);
  EXPECT_EQ(trigger.due(10.7), 2.5);
}

TEST(StepTrigger, ASilentRobotHoldsTheStepOnlyUntilTheWait) {
  StepTrigger trigger(2, 0.5, 0.3);
  trigger.report(0, 1.0, 5.0);
  EXPECT_FALSE(trigger.due(5.29));
  EXPECT_EQ(trigger.due(5.3), 1.0);
  trigger.planned();
  trigger.report(0, 1.5, 6.0);
  EXPECT_EQ(trigger.deadline(), 6.3) << "the wait runs from the step's first odometry";
}

TEST(StepTrigger, ASkippedStepOpensAgainAtItsNextOdometry) {
  StepTrigger trigger(1, 0.5, 0.3);
  trigger.report(0, 0.0, 1.0);
  EXPECT_EQ(trigger.due(1.0), 0.0);
  trigger.skipped();  // no priors yet: the same stamp opens the step again
  EXPECT_FALSE(trigger.due(1.0));
  trigger.report(0, 0.0, 2.0);
  EXPECT_EQ(trigger.due(2.0), 0.0);
  trigger.planned();
  trigger.report(0, 0.0, 3.0);  // planned: the same stamp no more
  EXPECT_FALSE(trigger.due(9.0));
}

TEST(StepTrigger, IgnoresUnknownRobotsAndNonFiniteStampsAndRefusesBadSettings) {
  StepTrigger trigger(2, 0.5, 0.3);
  trigger.report(2, 1.0, 0.0);
  trigger.report(-1, 1.0, 0.0);
  trigger.report(0, std::nan(""), 0.0);
  EXPECT_FALSE(trigger.deadline());
  EXPECT_THROW(StepTrigger(2, 0.0, 1.0), InvalidInput);
  EXPECT_THROW(StepTrigger(2, 0.5, std::nan("")), InvalidInput);
  EXPECT_THROW(StepTrigger(2, 0.5, -1.0), InvalidInput);
}

}  // namespace
}  // namespace mrtt::dds_io
