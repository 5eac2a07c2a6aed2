#include "uuvtrack/tracking_error.h"

namespace uuvtrack {

TrackingError tracking_error(const VehicleModel& model, const Vec5& eta, const Vec5& nu,
                             const Vec5& eta_d, const Vec5& nu_d, const Vec5& tau_d) {
  return tracking_error(model, eta, Attitude(eta), nu, eta_d, Attitude(eta_d), nu_d, tau_d);
}

TrackingError tracking_error(const VehicleModel& model, const Vec5& eta, const Attitude& a,
                             const Vec5& nu, const Vec5& eta_d, const Attitude& a_d,
                             const Vec5& nu_d, const Vec5& tau_d) {
  TrackingError e;
  e.eta = eta;
  e.attitude = a;
  e.eta_e = eta - eta_d;
  e.omega_e = J_times(a, nu) - J_times(a_d, nu_d);
  e.M_diagonal = model.M_diagonal();
  const Vec5 input_d = J_times(a_d, tau_d.cwiseProduct(model.M_inv_diagonal()));
  e.Theta_e = -input_d + model.Theta(a, nu) - model.Theta(a_d, nu_d);
  return e;
}

}  // namespace uuvtrack
