#include "uuvtrack/model/auv_plant.h"

#include <stdexcept>

#include "uuvtrack/model/gnc.h"

namespace uuvtrack {

namespace {

TorpedoHull hull_of(const VehicleParameters& v) {
  if (!v.hull) throw std::invalid_argument("AuvPlant: the vehicle '" + v.name + "' has no hull");
  return TorpedoHull(*v.hull);
}

}  // namespace

AuvPlant::AuvPlant(const VehicleParameters& vehicle) : hull_(hull_of(vehicle)) {
  const double rho = vehicle.hull->rho;
  for (const FinParams& f : vehicle.fins) fins_.emplace_back(f, rho);
  if (vehicle.propeller) propeller_.emplace(*vehicle.propeller, rho);
  if (actuator_count() > kMaxAuvActuators)
    throw std::invalid_argument("AuvPlant: more than " + std::to_string(kMaxAuvActuators) +
                                " fins and propellers");
}

std::vector<std::string> AuvPlant::actuator_names() const {
  std::vector<std::string> names;
  for (const Fin& f : fins_) names.push_back("delta_" + f.params().name);
  if (propeller_) names.emplace_back("n");
  return names;
}

AuvState AuvPlant::rest(const Vec6& eta) const {
  AuvState x;
  x.eta = eta;
  x.a = AuvActuators::Zero(actuator_count());
  return x;
}

Vec6 AuvPlant::actuator_force(const Vec6& nu, const Vec6& nu_r, const AuvActuators& a) const {
  Vec6 tau = Vec6::Zero();
  const Vec3 v_r = nu_r.head<3>();
  for (size_t i = 0; i < fins_.size(); ++i) tau += fins_[i].force(v_r, a[static_cast<int>(i)]);
  if (propeller_) tau += propeller_->force(a[actuator_count() - 1], nu.head<3>().norm());
  return tau;
}

AuvStateRate AuvPlant::derivative(const AuvState& x, const AuvActuators& c,
                                  const Vec3& v_c_ned) const {
  const Vec6 nu_r = x.nu - TorpedoHull::current_in_body(x.eta, v_c_ned);
  AuvStateRate r;
  r.eta_dot = gnc::eulerang(x.eta[kPhi], x.eta[kTheta], x.eta[kPsi]) * x.nu;
  r.nu_dot = hull_.nu_dot(x.eta, x.nu, actuator_force(x.nu, nu_r, x.a), v_c_ned);
  r.a_dot.resize(actuator_count());
  for (size_t i = 0; i < fins_.size(); ++i) {
    const int k = static_cast<int>(i);
    r.a_dot[k] = fins_[i].actuator().rate(x.a[k], c[k]);
  }
  if (propeller_) {
    const int k = actuator_count() - 1;
    r.a_dot[k] = propeller_->actuator().rate(x.a[k], c[k]);
  }
  return r;
}

AuvState AuvPlant::rk4_step(const AuvState& x, const AuvActuators& c, const Vec3& v_c_ned,
                            double h) const {
  const auto moved = [&](const AuvStateRate& r, double s) {
    AuvState y;
    y.eta = x.eta + s * r.eta_dot;
    y.nu = x.nu + s * r.nu_dot;
    y.a = x.a + s * r.a_dot;
    return y;
  };
  const AuvStateRate k1 = derivative(x, c, v_c_ned);
  const AuvStateRate k2 = derivative(moved(k1, h / 2), c, v_c_ned);
  const AuvStateRate k3 = derivative(moved(k2, h / 2), c, v_c_ned);
  const AuvStateRate k4 = derivative(moved(k3, h), c, v_c_ned);
  AuvState y;
  y.eta = x.eta + h / 6 * (k1.eta_dot + 2 * k2.eta_dot + 2 * k3.eta_dot + k4.eta_dot);
  y.nu = x.nu + h / 6 * (k1.nu_dot + 2 * k2.nu_dot + 2 * k3.nu_dot + k4.nu_dot);
  y.a = x.a + h / 6 * (k1.a_dot + 2 * k2.a_dot + 2 * k3.a_dot + k4.a_dot);
  return y;
}

}  // namespace uuvtrack
