#pragma once
// REMUS 100's fins and propeller as PythonVehicleSimulator has them (remus100.py at commit
// c717e073d7a839dcb5956cf20c595132f1fa249a, __init__ and dynamics()), for the actuator tests.

#include "uuvtrack/actuation/fin.h"
#include "uuvtrack/actuation/propeller.h"

namespace uuvtrack::test {

inline constexpr double kPvsRho = 1026;             // self.rho
inline constexpr double kPvsDeg = kPi / 180;        // self.D2R
inline constexpr double kPvsFinArea = 2 * 0.00665;  // A_r = A_s = 2 * S_fin
inline constexpr double kPvsTailX = -1.6 / 2;       // x_r = x_s = -a, a = L/2, L = 1.6

// Tail rudder: CL_delta_r = 0.5, deltaMax_r = 15 deg, T_delta = 0.1 s. PVS's Y_r = -q delta_r
// is a rotation about -z (fin.h).
inline FinParams pvs_rudder() {
  return {"rudder", Vec3(kPvsTailX, 0, 0), Vec3(0, 0, -1), kPvsFinArea, 0.5, 15 * kPvsDeg, 0.1};
}
// Stern planes: CL_delta_s = 0.7, deltaMax_s = 15 deg, T_delta = 0.1 s. Z_s = -q delta_s is a
// rotation about +y.
inline FinParams pvs_stern_plane() {
  return {"stern", Vec3(kPvsTailX, 0, 0), Vec3(0, 1, 0), kPvsFinArea, 0.7, 15 * kPvsDeg, 0.1};
}
// D_prop = 0.14 m; KT_0 = 0.4566, KT_max = 0.1798, KQ_0 = 0.0700, KQ_max = 0.0312 at
// Ja_max = 0.6632 (slopes (KT_max - KT_0) / Ja_max); Va = 0.944 U (w = 0.056); t_prop = 0.1;
// K = K_prop / 10; nMax = 1525 rpm; T_n = 1.0 s.
inline PropellerParams pvs_propeller() {
  PropellerParams p;
  p.diameter = 0.14;
  p.kt0 = 0.4566;
  p.kt_slope = (0.1798 - 0.4566) / 0.6632;
  p.kq0 = 0.0700;
  p.kq_slope = (0.0312 - 0.0700) / 0.6632;
  p.wake_fraction = 1 - 0.944;
  p.thrust_deduction = 0.1;
  p.roll_moment_factor = 0.1;
  p.max_rpm = 1525;
  p.time_constant = 1.0;
  return p;
}

}  // namespace uuvtrack::test
