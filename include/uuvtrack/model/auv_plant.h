#pragma once
/// The plant of a torpedo-shaped AUV with fins and a propeller (issue 21): the vehicle's pose
/// and velocity and the actuators' states, integrated together,
///   eta_dot = J(eta) nu
///   nu_dot  = TorpedoHull::nu_dot(eta, nu, tau(nu, a), v_c)       (torpedo_hull.h)
///   a_dot   = (sat(c) - sat(a)) / T                                 (first_order_actuator.h)
/// with tau = sum over the fins of Fin::force(nu_r, delta) + Propeller::force(n, |[u v w]|)
/// (fin.h, propeller.h; PVS takes the propeller's advance speed from the speed over ground,
/// the fins' flow from nu_r). The actuator state a = [delta_1, ..., delta_k, n]: the fins'
/// deflections (rad) in the vehicle file's order, then the propeller's speed (rpm); c is their
/// command. This is PythonVehicleSimulator's remus100.dynamics() (commit c717e07) with PVS's
/// forward-Euler step replaced by a classical RK4 step of the whole state (rk4_step).

#include <string>
#include <vector>

#include "uuvtrack/core/types.h"
#include "uuvtrack/model/torpedo_hull.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// At most this many fins and propellers on one vehicle (fixed-size states: no heap).
inline constexpr int kMaxAuvActuators = 8;
/// The actuators' states or commands: deflections (rad), then rpm.
using AuvActuators = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAuvActuators, 1>;

/// The whole plant state.
struct AuvState {
  Vec6 eta = Vec6::Zero();  ///< NED pose, m and rad
  Vec6 nu = Vec6::Zero();   ///< body velocity, m/s and rad/s
  AuvActuators a;           ///< actuator states: deflections (rad), then rpm
};

/// Its time derivative.
struct AuvStateRate {
  Vec6 eta_dot, nu_dot;
  AuvActuators a_dot;
};

class AuvPlant {
 public:
  /// From a vehicle with a `hull` (VehicleParameters::hull), its fins and its propeller (if
  /// any). Throws std::invalid_argument for a vehicle without a hull, or with more than
  /// kMaxAuvActuators actuators.
  AuvPlant(const VehicleParameters& vehicle);

  const TorpedoHull& hull() const { return hull_; }
  const std::vector<Fin>& fins() const { return fins_; }
  bool has_propeller() const { return propeller_.has_value(); }
  const Propeller& propeller() const { return *propeller_; }
  /// The number of actuator states (fins + propeller).
  int actuator_count() const { return static_cast<int>(fins_.size()) + (propeller_ ? 1 : 0); }
  /// Their log names: "delta_<fin name>" ... and "n".
  std::vector<std::string> actuator_names() const;
  /// A state at rest at pose eta, the actuators at zero.
  AuvState rest(const Vec6& eta = Vec6::Zero()) const;

  /// The actuators' generalized force at velocity nu, relative velocity nu_r and actuator
  /// states a (each saturated), N and N m.
  Vec6 actuator_force(const Vec6& nu, const Vec6& nu_r, const AuvActuators& a) const;
  /// The state derivative with the command c held and the current v_c (NED, m/s; its vertical
  /// component ignored, as PVS's).
  AuvStateRate derivative(const AuvState& x, const AuvActuators& c, const Vec3& v_c_ned) const;
  /// One classical RK4 step h (s) of the whole state, c and v_c held.
  AuvState rk4_step(const AuvState& x, const AuvActuators& c, const Vec3& v_c_ned,
                    double h) const;

 private:
  TorpedoHull hull_;
  std::vector<Fin> fins_;
  std::optional<Propeller> propeller_;
};

}  // namespace uuvtrack
