#include "simulation/disturbance_oscillators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "simulation/shared_input_tables.h"
#include "model/vehicle_rhs.h"
#include "simulation/loop_times.h"

namespace uuvtrack {

namespace {

constexpr std::size_t kOscillatorsLimitBytes = std::size_t{512} << 20;

bool periodic(const SignalTerm& t) {
  return t.kind == SignalTerm::Kind::Cos || t.kind == SignalTerm::Kind::Cos2;
}

std::size_t disturbance_times(const SimulationOptions& o) {  // 2N + 1
  return 2 * static_cast<std::size_t>(o.control_steps()) * static_cast<std::size_t>(o.substeps()) +
         1;
}

}  // namespace

std::optional<std::vector<double>> oscillator_frequencies(const Disturbance& d) {
  std::vector<double> w;
  for (int i = 0; i < kMaxDofs; ++i)
    for (const SignalTerm& term : d.delta[i].terms()) {
      if (term.kind == SignalTerm::Kind::Expression) return std::nullopt;
      if (periodic(term) && std::find(w.begin(), w.end(), term.w) == w.end()) w.push_back(term.w);
    }
  return w;
}

std::size_t shared_oscillators_bytes(const SimulationOptions& o, std::size_t frequencies) {
  return disturbance_times(o) * frequencies * 2 * sizeof(double);
}

std::shared_ptr<const SharedOscillators> make_shared_oscillators(const Scenario& s) {
  const std::optional<std::vector<double>> w = oscillator_frequencies(s.disturbance);
  const SimulationOptions& o = s.simulation;
  if (!w || w->empty() || !plant_steps_tabulable(o) ||
      shared_oscillators_bytes(o, w->size()) > kOscillatorsLimitBytes)
    return nullptr;
  auto out = std::make_shared<SharedOscillators>();
  out->w = *w;
  const std::size_t m = w->size();
  out->cos_wt.resize(disturbance_times(o) * m);
  out->sin_wt.resize(disturbance_times(o) * m);
  // The loop's times, as fill_shared_disturbance takes them.
  detail::for_each_disturbance_time(
      o.control_steps(), o.substeps(), o.control_period_s, o.plant_step_s,
      [&](std::size_t n, double t) {
        for (std::size_t j = 0; j < m; ++j)
          ::sincos((*w)[j] * t, &out->sin_wt[n * m + j], &out->cos_wt[n * m + j]);
      });
  return out;
}

OscillatorDisturbance::OscillatorDisturbance(const Disturbance& d, const Vec6& mask,
                                             std::shared_ptr<const SharedOscillators> oscillators)
    : disturbance_(&d), mask_(mask), oscillators_(std::move(oscillators)) {
  if (!oscillators_) throw std::invalid_argument("OscillatorDisturbance: no oscillators");
  const std::vector<double>& w = oscillators_->w;
  for (int i = 0; i < kMaxDofs; ++i)
    for (const SignalTerm& term : d.delta[i].terms()) {
      if (term.kind == SignalTerm::Kind::Expression)
        throw std::invalid_argument("OscillatorDisturbance: an expression has no oscillator");
      std::size_t j = kConstant;
      if (periodic(term)) {
        const auto found = std::find(w.begin(), w.end(), term.w);
        if (found == w.end())
          throw std::invalid_argument("OscillatorDisturbance: a frequency without its oscillator");
        j = static_cast<std::size_t>(found - w.begin());
      }
      SignalTerm copy = term;
      copy.expression.reset();
      copy.text.clear();
      terms_.push_back({i, term.kind == SignalTerm::Kind::Cos2, j, std::move(copy)});
    }
}

std::size_t OscillatorDisturbance::times() const {
  return oscillators_->w.empty() ? 0 : oscillators_->cos_wt.size() / oscillators_->w.size();
}

Vec6 OscillatorDisturbance::at(std::size_t n, double t) const {
  // Disturbance::operator()'s arithmetic in its order: VectorSignal's sum, then the windows.
  const std::size_t m = oscillators_->w.size();
  const double* cos_wt = oscillators_->cos_wt.data() + n * m;
  const double* sin_wt = oscillators_->sin_wt.data() + n * m;
  Vec6 d = Vec6::Zero();
  for (const Term& k : terms_) {
    const SignalTerm& term = k.term;
    if (k.j == kConstant) {
      d[k.dof] += term.a;
    } else {
      const double c = shifted_cos(term, cos_wt[k.j], sin_wt[k.j]);
      d[k.dof] += k.squared ? term.a * c * c : term.a * c;
    }
  }
  for (const StepWindow& step : disturbance_->steps)
    if (t >= step.start_s && t < step.end_s) d += step.value;
  return d.cwiseProduct(mask_);
}

}  // namespace uuvtrack
