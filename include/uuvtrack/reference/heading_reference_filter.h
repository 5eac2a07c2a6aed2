#pragma once
/// A smooth desired heading psi_d and yaw rate r_d from a heading command psi_ref that jumps
/// (a LOS law switching waypoints): the critically damped second-order filter
///     psi_d'' + 2 omega psi_d' + omega^2 psi_d = omega^2 psi_ref,
/// its error taken the short way round, e = ssa(psi_d - psi_ref). With psi_ref held over a
/// step h it is stepped exactly: with e and r_d at the step's start and B = r_d + omega e,
///     e(h) = (e + B h) exp(-omega h),   r_d(h) = (r_d - omega B h) exp(-omega h),
/// so a step from rest reaches 1 - (1 + omega t) exp(-omega t) of the turn, without overshoot.
/// It plays the part of MSS's LOSobserver (Fossen 2021, ch. 12) in our own form; a rate
/// limit (MSS's r_max) is not applied.

namespace uuvtrack {

class HeadingReferenceFilter {
 public:
  /// @param natural_frequency omega, rad/s (> 0); throws std::invalid_argument otherwise.
  explicit HeadingReferenceFilter(double natural_frequency);

  /// Starts at heading psi (rad) and rate r (rad/s).
  void reset(double psi, double r = 0);
  /// Advances h (s, >= 0) towards psi_ref (rad).
  void step(double psi_ref, double h);

  double psi_d() const { return psi_d_; }  ///< rad, in [-pi, pi)
  double r_d() const { return r_d_; }      ///< rad/s
  double natural_frequency() const { return omega_; }

 private:
  double omega_;
  double psi_d_ = 0, r_d_ = 0;
};

}  // namespace uuvtrack
