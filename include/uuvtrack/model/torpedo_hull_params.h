#pragma once
/// The numbers of a torpedo-shaped AUV's hull (torpedo_hull.h has the model they define), apart
/// so that VehicleParameters can hold them.

#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// A torpedo hull's numbers (the vehicle file's `hull:` map; PVS's REMUS 100 in comments).
struct TorpedoHullParams {
  double length = 0;                     ///< L, m (1.6)
  double diameter = 0;                   ///< d, m (0.19); spheroid semi-axes L/2, d/2
  Vec3 r_G = Vec3::Zero();               ///< CG from the CO, m ([0, 0, 0.02])
  Vec3 r_B = Vec3::Zero();               ///< CB from the CO, m ([0, 0, 0])
  double rho = 1026;                     ///< water density, kg/m^3
  double g = 9.81;                       ///< gravity, m/s^2
  double added_roll_inertia_ratio = 0;   ///< r44: A_44 = r44 I_x (0.3)
  bool zero_munk_terms = true;           ///< C_A's pitch and yaw terms set to zero (PVS)
  double T_surge = 0, T_sway = 0, T_heave = 0;  ///< s (20, 20, 20)
  double zeta_roll = 0, zeta_pitch = 0;  ///< relative damping (0.3, 0.8)
  double T_yaw = 0;                      ///< s (1)
  double linear_damping_fade = 0;        ///< k in exp(-k U_r), s/m (3)
  double wetted_area_ratio = 0;          ///< S = ratio L d, the lift-drag area (0.7)
  double drag_coefficient = 0;           ///< C_d on the frontal area pi d^2/4 (0.42)
  int cross_flow_strips = 20;            ///< crossFlowDrag's strips (20)
};

}  // namespace uuvtrack
