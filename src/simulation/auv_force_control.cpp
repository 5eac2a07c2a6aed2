#include "simulation/auv_force_control.h"

#include <cmath>
#include <stdexcept>

#include "uuvtrack/model/gnc.h"

namespace uuvtrack {

namespace {

const TorpedoHullParams& hull_params(const ControllerConfig& c) {
  if (!c.model.hull)
    throw std::invalid_argument("AUV force control: the controller's model '" + c.model.name +
                                "' has no hull");
  return *c.model.hull;
}

const Propeller* propeller_of(const AuvPlant& plant) {
  return plant.has_propeller() ? &plant.propeller() : nullptr;
}

}  // namespace

AuvForceControl::AuvForceControl(const AuvControlSpec& spec, const ControllerConfig& controller,
                                 const AuvPlant& plant)
    : spec_(spec),
      law_(make_controller(controller)),
      hull_(hull_params(controller)),
      model_(hull_.vehicle_parameters(controller.model.name, controller.model.source)),
      plant_(plant),
      allocation_(plant.fins(), propeller_of(plant), spec.min_fin_speed),
      heading_(spec.heading_filter),
      mask_(spec.dofs.mask()) {
  for (int dof : spec_.dofs) {
    bool reached = dof == kX && plant.has_propeller();
    for (size_t i = 0; i < plant.fins().size(); ++i) reached = reached || allocation_.fin_dof(i) == dof;
    if (!reached || (dof != kX && dof != kTheta && dof != kPsi))
      throw std::invalid_argument(std::string("AUV force control: no actuator of vehicle '") +
                                  controller.model.name + "' reaches " +
                                  std::string(kPoseNames[static_cast<size_t>(dof)]));
  }
}

AuvForceCommand AuvForceControl::update(double t, const Vec6& eta, const Vec6& nu,
                                        const AutopilotReference& ref,
                                        const AuvActuators& actuators, double h) {
  if (!started_) {  // from where the vehicle is, as the autopilot starts
    z_d_ = eta[kZ];
    heading_.reset(eta[kPsi], nu[5]);
    started_ = true;
  }
  AuvForceCommand out;
  // Pitch from depth: the autopilot's outer loop, and its rate.
  const double decay = std::exp(-h * spec_.depth_filter);
  const double z_d_dot = spec_.depth_filter * (ref.depth - z_d_);
  z_d_ = decay * z_d_ + (1 - decay) * ref.depth;
  const Vec6 eta_dot = gnc::eulerang(eta[kPhi], eta[kTheta], eta[kPsi]) * nu;
  const double kp = spec_.depth_gain, tz = spec_.depth_integral_time;
  out.theta_d = kp * ((eta[kZ] - z_d_) + z_int_ / tz);
  double theta_d_dot = kp * ((eta_dot[kZ] - z_d_dot) + (eta[kZ] - z_d_) / tz);
  if (std::isfinite(ref.pitch)) {
    // 3-D guidance's pitch (alos3d) instead, its rate taken as 0: it changes slowly along a
    // leg (with alpha_hat and z_e) and steps at a switch. The depth integral is held.
    out.theta_d = ref.pitch;
    theta_d_dot = 0;
  } else {
    z_int_ += h * (eta[kZ] - z_d_);
  }
  // Yaw: the filtered heading.
  out.psi_d = heading_.psi_d();
  out.r_d = heading_.r_d();
  const double omega = heading_.natural_frequency();
  const double a_d = omega * omega * gnc::ssa(ref.heading - out.psi_d) - 2 * omega * out.r_d;
  heading_.step(ref.heading, h);
  const double u_d = std::isnan(ref.speed) ? 0.0 : ref.speed;

  // The error system in xi = [s, 0, 0, 0, theta, psi] (J = I).
  TrackingError& e = e_;
  e.model = &model_;
  e.dofs = spec_.dofs;
  e.t = t;
  e.attitude = Attitude();
  e.eta = Vec6(0, 0, 0, 0, eta[kTheta], eta[kPsi]).cwiseProduct(mask_);
  e.nu = nu.cwiseProduct(mask_);
  e.reference.eta_d = Vec6(0, 0, 0, 0, out.theta_d, out.psi_d).cwiseProduct(mask_);
  e.reference.eta_d_dot = Vec6(u_d, 0, 0, 0, theta_d_dot, out.r_d).cwiseProduct(mask_);
  e.reference.eta_d_ddot = Vec6(0, 0, 0, 0, 0, a_d).cwiseProduct(mask_);
  e.eta_e = pose_error(e.eta, e.reference.eta_d);
  e.eta_e[kX] = spec_.dofs.contains(kX) ? distance_error_ : 0.0;
  e.omega_e = (Vec6(nu[0], 0, 0, 0, nu[4], nu[5]) - e.reference.eta_d_dot).cwiseProduct(mask_);
  const Vec6 drift = hull_.nu_dot(eta, nu, Vec6::Zero(), Vec3::Zero());
  e.Theta_e = (drift - e.reference.eta_d_ddot).cwiseProduct(mask_);

  out.tau_cmd = law_->compute(e).cwiseProduct(mask_);
  AuvCommands held = AuvCommands::Zero(static_cast<Eigen::Index>(allocation_.commands_size()));
  if (!spec_.dofs.contains(kX) && allocation_.has_propeller())
    held[held.size() - 1] = ref.rpm;
  out.allocation = allocation_.allocate(out.tau_cmd, nu, spec_.dofs, held);
  AuvActuators mid(actuators.size());
  for (Eigen::Index i = 0; i < actuators.size(); ++i) {
    const size_t j = static_cast<size_t>(i);
    const FirstOrderActuator& a =
        j < plant_.fins().size() ? plant_.fins()[j].actuator() : plant_.propeller().actuator();
    mid[i] = a.step_exact(actuators[i], out.allocation.commands[i], h / 2);
  }
  law_->applied(e, allocation_.force(mid, nu).cwiseProduct(mask_), h);
  if (spec_.dofs.contains(kX)) distance_error_ += h * (nu[0] - u_d);
  return out;
}

}  // namespace uuvtrack
