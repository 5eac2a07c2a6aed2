#include "uuvtrack/reference/heading_reference_filter.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "uuvtrack/model/gnc.h"

namespace uuvtrack {

HeadingReferenceFilter::HeadingReferenceFilter(double natural_frequency)
    : omega_(natural_frequency) {
  if (!(std::isfinite(omega_) && omega_ > 0.0))
    throw std::invalid_argument(fmt::format(
        "heading reference filter: natural_frequency = {}: expected > 0 (rad/s)", omega_));
}

void HeadingReferenceFilter::reset(double psi, double r) {
  psi_d_ = gnc::ssa(psi);
  r_d_ = r;
}

void HeadingReferenceFilter::step(double psi_ref, double h) {
  const double e = gnc::ssa(psi_d_ - psi_ref);  // rad, the short way round
  const double B = r_d_ + omega_ * e;           // rad/s
  const double decay = std::exp(-omega_ * h);
  const double e_next = (e + B * h) * decay;
  r_d_ = (r_d_ - omega_ * B * h) * decay;
  psi_d_ = gnc::ssa(psi_ref + e_next);
}

}  // namespace uuvtrack
