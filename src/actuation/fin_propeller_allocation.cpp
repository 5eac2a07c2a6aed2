#include "uuvtrack/actuation/fin_propeller_allocation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uuvtrack {

int fin_moment_dof(const FinParams& fin) {
  const Vec3 arm = fin.position.cross(fin.axis.cross(Vec3::UnitX()));
  return std::abs(arm[2]) >= std::abs(arm[1]) ? kPsi : kTheta;
}

FinPropellerAllocation::FinPropellerAllocation(std::span<const Fin> fins, const Propeller* propeller,
                                               double min_fin_speed)
    : fins_(fins), propeller_(propeller), min_fin_speed_(min_fin_speed) {
  if (!(std::isfinite(min_fin_speed) && min_fin_speed >= 0))
    throw std::invalid_argument("FinPropellerAllocation: min_fin_speed " +
                                std::to_string(min_fin_speed) + ": expected >= 0 (m/s)");
  for (const Fin& f : fins_) fin_dof_.push_back(fin_moment_dof(f.params()));
}

Vec6 FinPropellerAllocation::force(const AuvCommands& c, const Vec6& nu) const {
  Vec6 tau = Vec6::Zero();
  const Vec3 v = nu.head<3>();
  for (size_t i = 0; i < fins_.size(); ++i) tau += fins_[i].force(v, c[static_cast<Eigen::Index>(i)]);
  if (propeller_) tau += propeller_->force(c[static_cast<Eigen::Index>(fins_.size())], v.norm());
  return tau;
}

AuvAllocation FinPropellerAllocation::allocate(const Vec6& tau, const Vec6& nu, DofSet dofs,
                                               const AuvCommands& held) const {
  AuvAllocation out;
  out.commands = held;
  const Vec3 v = nu.head<3>();
  const double speed = v.norm();
  out.fins_effective = speed >= min_fin_speed_;
  for (int dof : {kTheta, kPsi}) {
    if (!dofs.contains(dof)) continue;
    double sum_b2 = 0;
    for (size_t i = 0; i < fins_.size(); ++i)
      if (fin_dof_[i] == dof) sum_b2 += std::pow(fins_[i].force_per_deflection(v, 0.0)[dof], 2);
    for (size_t i = 0; i < fins_.size(); ++i) {
      if (fin_dof_[i] != dof) continue;
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      if (!out.fins_effective || sum_b2 <= 0) {
        out.commands[k] = 0;  // no flow: the fins cannot act
        continue;
      }
      const double delta = fins_[i].force_per_deflection(v, 0.0)[dof] * tau[dof] / sum_b2;
      const double limit = fins_[i].params().max_deflection;
      out.commands[k] = std::clamp(delta, -limit, limit);
      if (std::abs(delta) > limit) out.fin_saturated = true;
    }
  }
  if (propeller_ && dofs.contains(kX)) {
    Vec6 fins_force = Vec6::Zero();
    for (size_t i = 0; i < fins_.size(); ++i)
      fins_force += fins_[i].force(v, out.commands[static_cast<Eigen::Index>(i)]);
    const double n = propeller_->rpm_for_surge_force(tau[kX] - fins_force[kX], speed);
    const double limit = propeller_->params().max_rpm;
    out.commands[static_cast<Eigen::Index>(fins_.size())] = std::clamp(n, -limit, limit);
    out.propeller_saturated = std::abs(n) > limit;
  }
  out.achieved = force(out.commands, nu);
  return out;
}

}  // namespace uuvtrack
