#include "uuvtrack/tracking_error.h"

namespace uuvtrack {

TrackingError tracking_error(const VehicleModel& model, const Vec5& eta, const Vec5& nu,
                             const Vec5& eta_d, const Vec5& nu_d, const Vec5& tau_d) {
  TrackingError e;
  e.eta = eta;
  e.eta_e = eta - eta_d;
  e.omega_e = J_times(eta, nu) - J_times(eta_d, nu_d);
  e.M_diagonal = model.M_diagonal();
  const Vec5 input_d = J_times(eta_d, tau_d.cwiseProduct(model.M_inv_diagonal()));
  e.Theta_e = -input_d + model.Theta(eta, nu) - model.Theta(eta_d, nu_d);
  return e;
}

}  // namespace uuvtrack
