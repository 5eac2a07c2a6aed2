#pragma once
/// The depth and heading autopilots of PythonVehicleSimulator's REMUS 100
/// (vehicles/remus100.py `depthHeadingAutopilot`, lib/control.py `integralSMC`, lib/guidance.py
/// `refModel3`, commit c717e07; Fossen 2021, Sec. 16.3 and eq. 16.479): they give the fin and
/// propeller commands [delta_r (rad), delta_s (rad), n (rpm)] of auv_plant.h from the measured
/// pose and velocity, a depth, a heading and an rpm. Discrete time, one update per control
/// period h, forward-Euler states, as PVS's.
///
/// Heading, integral sliding mode on the Nomoto model T r_dot + r = K delta: a third-order
/// reference model (natural frequency wn_d, damping zeta_d, |r_d| <= r_max) turns psi_ref into
/// psi_d, r_d, a_d; with e = ssa(psi - psi_d), e_r = r - r_d and the integral z of e,
///   sigma = e_r + 2 lambda e + lambda^2 z
///   delta_r = (T (a_d - 2 lambda e_r - lambda^2 e) + r_d - 2 lambda e - lambda^2 z
///              - K_d sigma - K_sigma sat(sigma / phi_b)) / K.
/// Depth, successive loops: z_d low-pass filters z_ref (exp(-h wn_d_z)); the outer PI loop
///   theta_d = Kp_z ((z - z_d) + z_int / T_z)
/// and the inner PID-type pitch loop, with heave-velocity feedback,
///   delta_s = Kp_theta ssa(theta - theta_d) + Kd_theta q + Ki_theta theta_int + K_w w
/// (PVS computes the negative of this and returns its negative). The propeller holds n_ref.
/// Kept as PVS has them: psi_ref is not wrapped (the reference model runs on the raw angle), the
/// commands are not saturated (the actuators saturate), the integrals have no anti-windup.

#include <array>

#include "uuvtrack/control/autopilot_registry.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// PVS's gains for REMUS 100 (remus100.py __init__).
struct DepthHeadingAutopilotParams {
  // heading
  double T_nomoto = 1.0;          ///< s (= T_yaw)
  double K_nomoto = 5.0 / 20.0;   ///< 1/s, r_max / delta_max
  double wn_d = 0.1;              ///< rad/s, reference model
  double zeta_d = 1.0;            ///< reference model damping
  double r_max = 5.0 * kPi / 180;  ///< rad/s, reference model's rate limit
  double lambda = 0.1;            ///< 1/s, sliding surface
  double phi_b = 0.1;             ///< boundary layer, rad/s
  double K_d = 0.5;               ///< 1/s
  double K_sigma = 0.05;          ///< switching gain, rad/s^2
  // depth
  double wn_d_z = 0.02;  ///< rad/s, depth command filter
  double Kp_z = 0.1;     ///< rad/m, outer loop
  double T_z = 100.0;    ///< s, outer loop's integral time
  double Kp_theta = 5.0, Kd_theta = 2.0, Ki_theta = 0.3;  ///< pitch PID: 1, s, 1/s
  double K_w = 5.0;      ///< s/m, heave velocity feedback
  // speed (ours: PVS holds an rpm): n = rpm_per_speed u_d + Kp_u (u_d - u) + Ki_u int (u_d - u),
  // the integral frozen while n is outside [0, max_rpm] (anti-windup)
  /// rpm s/m, the feedforward: REMUS 100 cruises at 2.554 m/s at 1525 rpm (measured with
  /// scenarios/remus100/depth-heading.yaml at 600 s), 1525 / 2.554 = 597
  double rpm_per_speed = 597.0;
  double Kp_u = 200.0;         ///< rpm s/m
  double Ki_u = 20.0;          ///< rpm/m
  double max_rpm = 1525.0;     ///< rpm, the anti-windup limit
};

/// The registered autopilot's gains, one row per member of DepthHeadingAutopilotParams
/// (autopilot_registry.h's AutopilotGainField): sections heading, depth and speed, PVS's names.
inline constexpr auto kDepthHeadingGainFields =
    std::to_array<AutopilotGainField<DepthHeadingAutopilotParams>>({
        {"heading", "T_nomoto", &DepthHeadingAutopilotParams::T_nomoto, GainRule::kPositive, "s",
         "Nomoto time constant"},
        {"heading", "K_nomoto", &DepthHeadingAutopilotParams::K_nomoto, GainRule::kPositive,
         "1/s", "Nomoto gain"},
        {"heading", "wn_d", &DepthHeadingAutopilotParams::wn_d, GainRule::kPositive, "rad/s",
         "reference model natural frequency"},
        {"heading", "zeta_d", &DepthHeadingAutopilotParams::zeta_d, GainRule::kPositive, "",
         "reference model damping"},
        {"heading", "r_max", &DepthHeadingAutopilotParams::r_max, GainRule::kPositive, "rad/s",
         "reference model rate limit"},
        {"heading", "lambda", &DepthHeadingAutopilotParams::lambda, GainRule::kPositive, "1/s",
         "sliding surface"},
        {"heading", "phi_b", &DepthHeadingAutopilotParams::phi_b, GainRule::kPositive, "rad/s",
         "boundary layer"},
        {"heading", "K_d", &DepthHeadingAutopilotParams::K_d, GainRule::kNonNegative, "1/s",
         "sliding-variable feedback"},
        {"heading", "K_sigma", &DepthHeadingAutopilotParams::K_sigma, GainRule::kNonNegative,
         "rad/s^2", "switching gain"},
        {"depth", "wn_d_z", &DepthHeadingAutopilotParams::wn_d_z, GainRule::kPositive, "rad/s",
         "depth command filter"},
        {"depth", "Kp_z", &DepthHeadingAutopilotParams::Kp_z, GainRule::kPositive, "rad/m",
         "depth to pitch, proportional"},
        {"depth", "T_z", &DepthHeadingAutopilotParams::T_z, GainRule::kPositive, "s",
         "depth loop integral time"},
        {"depth", "Kp_theta", &DepthHeadingAutopilotParams::Kp_theta, GainRule::kPositive, "",
         "pitch, proportional"},
        {"depth", "Kd_theta", &DepthHeadingAutopilotParams::Kd_theta, GainRule::kNonNegative,
         "s", "pitch, derivative"},
        {"depth", "Ki_theta", &DepthHeadingAutopilotParams::Ki_theta, GainRule::kNonNegative,
         "1/s", "pitch, integral"},
        {"depth", "K_w", &DepthHeadingAutopilotParams::K_w, GainRule::kNonNegative, "s/m",
         "heave velocity feedback"},
        {"speed", "rpm_per_speed", &DepthHeadingAutopilotParams::rpm_per_speed,
         GainRule::kNonNegative, "rpm s/m", "feedforward"},
        {"speed", "Kp_u", &DepthHeadingAutopilotParams::Kp_u, GainRule::kNonNegative, "rpm s/m",
         "speed, proportional"},
        {"speed", "Ki_u", &DepthHeadingAutopilotParams::Ki_u, GainRule::kNonNegative, "rpm/m",
         "speed, integral"},
        {"speed", "max_rpm", &DepthHeadingAutopilotParams::max_rpm, GainRule::kPositive, "rpm",
         "anti-windup limit"},
    });

/// The autopilots' internal states (PVS's: all zero at the start).
struct DepthHeadingAutopilotState {
  double psi_d = 0, r_d = 0, a_d = 0;  ///< heading reference: rad, rad/s, rad/s^2
  double e_psi_int = 0;                ///< rad s
  double z_d = 0, z_int = 0;           ///< m, m s
  double theta_int = 0;                ///< rad s
  double theta_d = 0;                  ///< the last update's pitch reference, rad
  double u_int = 0;                    ///< speed loop's integral, m
};

class DepthHeadingAutopilot {
 public:
  explicit DepthHeadingAutopilot(const DepthHeadingAutopilotParams& params = {});

  /// One control period h (s): the commands [delta_r, delta_s, n] (rad, rad, rpm) at the
  /// measured eta, nu for depth z_ref (m), heading psi_ref (rad) and rpm n_ref; advances the
  /// states. A finite theta_ref (rad, 3-D guidance's pitch) replaces the depth loop's pitch
  /// reference; the depth filter still steps, the depth integral is held.
  Vec3 update(const Vec6& eta, const Vec6& nu, double z_ref, double psi_ref, double n_ref,
              double h, double theta_ref = std::nan(""));

  /// Starts the depth filter z_d at depth z (m) and the heading reference model at psi (rad, at
  /// rest): a vehicle that starts submerged is not first called to the surface (PVS starts both
  /// at zero: its demo starts at the surface, heading north, where this changes nothing).
  void start_at(double z, double psi);

  /// The rpm command that holds the surge speed u_d (m/s) at the measured surge u (m/s); advances
  /// the speed loop's integral by h (s).
  double speed_rpm(double u_d, double u, double h);

  const DepthHeadingAutopilotState& state() const { return s_; }
  const DepthHeadingAutopilotParams& params() const { return p_; }

 private:
  DepthHeadingAutopilotParams p_;
  DepthHeadingAutopilotState s_;
};

/// Its registry entry, "depth-heading": gain sections heading, depth and speed as
/// kDepthHeadingGainFields has them, defaults DepthHeadingAutopilotParams' (PVS's).
AutopilotType depth_heading_autopilot_type();

}  // namespace uuvtrack
