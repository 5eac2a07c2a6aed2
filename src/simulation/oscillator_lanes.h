#pragma once
/// The oscillator disturbances (disturbance_oscillators.h) of four runs at once, one run per
/// lane: for a study's runs whose disturbances have the same terms (DOF, kind, frequency, in
/// the same order) over the same shared oscillators, differing in amplitudes and phases (the
/// shipped study varies the phases). Each term is then one operation for the four runs, in
/// OscillatorDisturbance::at's order, so each lane gets exactly the bits of its own at().

#include <cstddef>
#include <vector>

#include "simulation/disturbance_oscillators.h"
#include "simulation/plant_lanes.h"

namespace uuvtrack {

class OscillatorLanes {
 public:
  /// Whether these disturbances can share lanes (1 to kRunLanes of them, as above).
  static bool can_share(const std::vector<const OscillatorDisturbance*>& disturbances);

  /// Lane `lane`'s disturbance (kept by pointer), one of those can_share accepted. Lane 0 first.
  void set_disturbance(int lane, const OscillatorDisturbance& d);

  /// delta[l] = lane l's at(n, t) for each lane l with active[l].
  void at(std::size_t n, double t, const bool (&active)[kRunLanes], Vec6 (&delta)[kRunLanes]) const;

 private:
  struct LaneTerm {
    int dof;
    bool squared;   // cos^2 rather than cos
    std::size_t j;  // the oscillator, or OscillatorDisturbance::kConstant for a constant
    double a[kRunLanes], cos_phi[kRunLanes], sin_phi[kRunLanes];
  };
  const OscillatorDisturbance* d_[kRunLanes] = {};
  std::vector<LaneTerm> terms_;
  double mask_[6][kRunLanes] = {};
};

}  // namespace uuvtrack
