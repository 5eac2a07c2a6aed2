#include "simulation/oscillator_lanes.h"

#include <stdexcept>

#include "model/lane_moves.h"

namespace uuvtrack {

bool OscillatorLanes::can_share(const std::vector<const OscillatorDisturbance*>& disturbances) {
  if (disturbances.empty() || disturbances.size() > static_cast<size_t>(kRunLanes)) return false;
  const OscillatorDisturbance& first = *disturbances[0];
  for (const OscillatorDisturbance* d : disturbances) {
    if (d->oscillators_ != first.oscillators_ || d->terms_.size() != first.terms_.size())
      return false;
    for (size_t i = 0; i < d->terms_.size(); ++i) {
      const OscillatorDisturbance::Term &t = d->terms_[i], &u = first.terms_[i];
      if (t.dof != u.dof || t.squared != u.squared || t.j != u.j) return false;
    }
  }
  return true;
}

void OscillatorLanes::set_disturbance(int lane, const OscillatorDisturbance& d) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("OscillatorLanes: no such lane");
  if (lane == 0) {
    terms_.clear();
    for (const OscillatorDisturbance::Term& t : d.terms_)
      terms_.push_back({t.dof, t.squared, t.j, {}, {}, {}});
  } else if (!can_share({d_[0], &d})) {
    throw std::invalid_argument("OscillatorLanes: the disturbance's terms differ from lane 0's");
  }
  d_[lane] = &d;
  for (size_t i = 0; i < terms_.size(); ++i) {
    const SignalTerm& term = d.terms_[i].term;
    terms_[i].a[lane] = term.a;
    terms_[i].cos_phi[lane] = term.cos_phi;
    terms_[i].sin_phi[lane] = term.sin_phi;
  }
  for (int i = 0; i < 6; ++i) mask_[i][lane] = d.mask_[i];
}

void OscillatorLanes::at(std::size_t n, double t, const bool (&active)[kRunLanes],
                         Vec6 (&delta)[kRunLanes]) const {
  // OscillatorDisturbance::at's arithmetic in its order, each operation for the four lanes.
  const SharedOscillators& o = *d_[0]->oscillators_;
  const std::size_t m = o.w.size();
  const double* cos_wt = o.cos_wt.data() + n * m;
  const double* sin_wt = o.sin_wt.data() + n * m;
  RunLanes d[6] = {};
  for (const LaneTerm& k : terms_) {
    const RunLanes a = lane_moves::load_lanes(k.a);
    if (k.j == OscillatorDisturbance::kConstant) {
      d[k.dof] += a;
      continue;
    }
    const RunLanes cos_phi = lane_moves::load_lanes(k.cos_phi);
    const RunLanes sin_phi = lane_moves::load_lanes(k.sin_phi);
    const RunLanes c = cos_wt[k.j] * cos_phi - sin_wt[k.j] * sin_phi;  // shifted_cos
    d[k.dof] += k.squared ? a * c * c : a * c;
  }
  for (int l = 0; l < kRunLanes; ++l) {
    if (!active[l]) continue;
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = d[i][l];
    for (const StepWindow& step : d_[l]->disturbance_->steps)
      if (t >= step.start_s && t < step.end_s) v += step.value;
    for (int i = 0; i < 6; ++i) delta[l][i] = v[i] * mask_[i][l];
  }
}

}  // namespace uuvtrack
