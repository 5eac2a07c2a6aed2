// The propeller against PythonVehicleSimulator's REMUS 100 propeller (numbers worked by hand
// from remus100.py and checked by running it), and against what holds for the model: zero
// rpm, bollard pull, K_T linear in J, the reversing branch, saturation, the claimed
// derivative by finite differences, and the inverse.

#include "uuvtrack/actuation/propeller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "support/remus100_actuators.h"

namespace uuvtrack {
namespace {

using test::kPvsRho;

// |nu[0:3]| of nu = [1.5, 0.2, -0.1, ...]: PVS's U, the speed over ground.
const double kU = std::sqrt(2.3);

TEST(Propeller, PvsForwardByHand) {
  // remus100.py, n = 1200 rpm = 20 rps: rho D^4 = 1026 * 0.14^4 = 0.39414816;
  // Va = 0.944 U = 1.4316469; J = Va / (n D) = 0.51130246;
  // KT = 0.4566 + (0.1798 - 0.4566) / 0.6632 J = 0.24320; T = rho D^4 KT n^2 = 38.342343013;
  // X = (1 - 0.1) T = 34.508108712; K = rho D^5 KQ n^2 / 10 = 0.088480438734.
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  EXPECT_NEAR(prop.thrust(1200, kU), 38.342343012917844, 1e-12);
  EXPECT_NEAR(prop.torque(1200, kU), 0.8848043873410876, 1e-14);
  const Vec6 tau = prop.force(1200, kU);
  EXPECT_NEAR(tau[kX], 34.50810871162606, 1e-12);
  EXPECT_NEAR(tau[kPhi], 0.08848043873410875, 1e-14);
  EXPECT_EQ(tau[kY], 0.0);
  EXPECT_EQ(tau[kZ], 0.0);
  EXPECT_EQ(tau[kTheta], 0.0);
  EXPECT_EQ(tau[kPsi], 0.0);
}

TEST(Propeller, PvsRunDifferences) {
  // Running PVS (c717e07) remus100 dynamics twice at eta = [0, 0, 5, 0.05, -0.1, 0.4],
  // nu = [1.5, 0.2, -0.1, 0.01, 0.02, -0.03], u_actual = u_control = [0, 0, n] and [0, 0, 0]:
  // M (nu_a - nu_b) is the propeller's tau. The 1200 rpm run had a 0.3 m/s current at 30 deg
  // and gives the same force as the hand number without one: PVS's U is over ground.
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  EXPECT_NEAR(prop.force(1200, kU)[kX], 3.4508108711626058e+01, 1e-11);
  EXPECT_NEAR(prop.force(1200, kU)[kPhi], 8.8480438734108796e-02, 1e-13);
  // Reversing, -600 rpm: X = 0.9 rho D^4 KT_0 n|n|, whatever the speed.
  EXPECT_NEAR(prop.force(-600, kU)[kX], -1.6197124487040014e+01, 1e-11);
  EXPECT_NEAR(prop.force(-600, kU)[kPhi], -3.8626519680000040e-02, 1e-13);
  // 2000 rpm, beyond nMax = 1525: PVS saturates.
  EXPECT_NEAR(prop.force(2000, kU)[kX], 6.6153220998494788e+01, 1e-11);
  EXPECT_NEAR(prop.force(2000, kU)[kPhi], 1.6562241538126327e-01, 1e-13);
}

TEST(Propeller, NoForceAtZeroRpmAndBollardPullAtRest) {
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  EXPECT_EQ(prop.force(0, kU), Vec6::Zero());
  // At rest J = 0: X = 0.9 * 0.39414816 * 0.4566 * 20^2 = 64.788497948 N at 1200 rpm.
  EXPECT_NEAR(prop.force(1200, 0)[kX], 64.78849794816003, 1e-11);
  // Thrust with n^2 at rest.
  EXPECT_NEAR(prop.thrust(800, 0) / prop.thrust(400, 0), 4.0, 1e-14);
}

TEST(Propeller, ThrustCoefficientIsLinearInTheAdvanceNumber) {
  const PropellerParams p = test::pvs_propeller();
  const Propeller prop(p, kPvsRho);
  for (const double rpm : {300.0, 900.0, 1500.0})
    for (const double U : {0.0, 0.7, 1.9, 2.5}) {
      const double n = rpm / 60;
      const double J = (1 - p.wake_fraction) * U / (n * p.diameter);
      const double kt = prop.thrust(rpm, U) / (kPvsRho * std::pow(p.diameter, 4) * n * n);
      const double kq = prop.torque(rpm, U) / (kPvsRho * std::pow(p.diameter, 5) * n * n);
      EXPECT_NEAR(kt, p.kt0 + p.kt_slope * J, 1e-13) << rpm << " rpm, U " << U;
      EXPECT_NEAR(kq, p.kq0 + p.kq_slope * J, 1e-13) << rpm << " rpm, U " << U;
    }
  // PVS's endpoint: at J_max = 0.6632 (2.5 m/s, 1525 rpm) K_T = KT_max = 0.1798.
  const double n = 1525.0 / 60;
  EXPECT_NEAR(prop.thrust(1525, 2.5) / (kPvsRho * std::pow(0.14, 4) * n * n), 0.1798, 2e-5);
}

TEST(Propeller, SaturatesTheSpeedBothWays) {
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  EXPECT_EQ(prop.force(5000, kU), prop.force(1525, kU));
  EXPECT_EQ(prop.force(-5000, kU), prop.force(-1525, kU));
  EXPECT_NE(prop.force(1500, kU), prop.force(1525, kU));
}

TEST(Propeller, SurgeForcePerRpmIsTheDerivative) {
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  for (const double rpm : {-1000.0, -200.0, 150.0, 700.0, 1400.0})
    for (const double U : {0.0, 1.2, 2.4}) {
      const double e = 1e-3;
      const double fd = (prop.force(rpm + e, U)[kX] - prop.force(rpm - e, U)[kX]) / (2 * e);
      EXPECT_NEAR(prop.surge_force_per_rpm(rpm, U), fd, 1e-9 * std::max(1.0, std::abs(fd)))
          << rpm << " rpm, U " << U;
    }
  EXPECT_EQ(prop.surge_force_per_rpm(1600, 1.0), 0.0);
}

TEST(Propeller, RpmForSurgeForceInvertsTheModel) {
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  for (const double rpm : {-1400.0, -300.0, 0.0, 250.0, 800.0, 1500.0})
    for (const double U : {0.0, 1.0, 2.5}) {
      const double X = prop.force(rpm, U)[kX];
      // Forward at speed, low rpm can give negative thrust (K_T < 0 beyond J = 1.094): that
      // force's preimage is on the reversing branch, so compare forces, not rpm.
      const double back = prop.rpm_for_surge_force(X, U);
      EXPECT_NEAR(prop.force(back, U)[kX], X, 1e-10 * std::max(1.0, std::abs(X)))
          << rpm << " rpm, U " << U;
      if (X > 0 || rpm <= 0) {
        EXPECT_NEAR(back, rpm, 1e-8) << rpm << " rpm, U " << U;
      }
    }
  // A positive slope takes the cancellation-free form of the root.
  PropellerParams p = test::pvs_propeller();
  p.kt_slope = 0.3;
  const Propeller rising(p, kPvsRho);
  EXPECT_NEAR(rising.rpm_for_surge_force(rising.force(40, 2.5)[kX], 2.5), 40, 1e-9);
  // Beyond the limit: the unsaturated rpm, for the allocation to see it saturate.
  EXPECT_GT(prop.rpm_for_surge_force(200, 1.0), 1525);
}

TEST(Propeller, ActuatorFollowsInRpm) {
  const Propeller prop(test::pvs_propeller(), kPvsRho);
  EXPECT_DOUBLE_EQ(prop.actuator().rate(500, 1000), 500.0);  // (1000 - 500) / T_n, T_n = 1 s
  EXPECT_EQ(prop.actuator().rate(1525, 3000), 0.0);
  EXPECT_NEAR(prop.actuator().step_exact(0, 1000, 1.0), 1000 * (1 - std::exp(-1.0)), 1e-9);
}

std::string error_of(const PropellerParams& p) {
  try {
    Propeller prop(p, kPvsRho);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Propeller, RejectsBadParametersByName) {
  PropellerParams p = test::pvs_propeller();
  p.diameter = -0.1;
  EXPECT_NE(error_of(p).find("propeller: diameter = -0.1"), std::string::npos) << error_of(p);
  p = test::pvs_propeller();
  p.wake_fraction = 1.0;
  EXPECT_NE(error_of(p).find("wake_fraction = 1"), std::string::npos);
  p = test::pvs_propeller();
  p.max_rpm = 0;
  EXPECT_NE(error_of(p).find("max_rpm = 0"), std::string::npos);
  p = test::pvs_propeller();
  p.kt0 = 0;
  EXPECT_NE(error_of(p).find("kt0 = 0"), std::string::npos);
  EXPECT_EQ(error_of(test::pvs_propeller()), "");
}

}  // namespace
}  // namespace uuvtrack
