// The actuator delay (actuator_delay.h): a command arrives d control periods late.
#include "uuvtrack/actuation/actuator_delay.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uuvtrack {
namespace {

Vec6 constant6(double v) { return Vec6::Constant(v); }

TEST(ActuatorDelay, CommandsArriveDPeriodsLateAndZeroBefore) {
  ActuatorDelay none(0);
  EXPECT_EQ(none.push(constant6(3)), constant6(3));
  ActuatorDelay d3(3);
  for (int k = 0; k < 20; ++k)
    ASSERT_EQ(d3.push(constant6(k + 1)), k < 3 ? Vec6::Zero() : constant6(k - 2)) << k;
  EXPECT_THROW(ActuatorDelay(-1), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
