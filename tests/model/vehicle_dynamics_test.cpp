// The model written once over its number type (vehicle_dynamics.h): its double instance against
// VehicleModel's formed matrices (M, C, D, g, J), for the shipped vehicles and every DOF set.
// (When VehicleModel's hot path moved onto it, the same cases gave the old code's bits exactly.)

#include "model/vehicle_dynamics.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "support/test_support.h"

namespace uuvtrack {
namespace {

VehicleParameters shipped(const char* file) {
  return load_vehicle_file(std::filesystem::path(UUVTRACK_SOURCE_DIR) / file);
}

std::vector<VehicleParameters> vehicles() {
  std::vector<VehicleParameters> out = {test::paper_vehicle(), test::full_vehicle(),
                                        shipped("vehicles/bluerov2-heavy.yaml"),
                                        shipped("vehicles/rexrov2.yaml")};
  for (DofSet dofs : {DofSet::paper(), DofSet::from_bits(0b100111), DofSet::from_bits(0b100011)}) {
    VehicleParameters p = test::full_vehicle();
    p.dofs = dofs;
    out.push_back(p);
  }
  return out;
}

Vec6 as_vec(const double* v) { return Eigen::Map<const Vec6>(v); }

void expect_near(const Vec6& got, const Vec6& want, const std::string& what) {
  EXPECT_LE((got - want).norm(), 1e-10 * (1.0 + want.norm())) << what << "\n got:  "
                                                              << got.transpose()
                                                              << "\n want: " << want.transpose();
}

TEST(VehicleDynamics, TheDoubleInstanceIsFossensModelInFormedMatrices) {
  // The straight-line code against M^-1, C(nu) (m2c), D(nu), g(eta), J, J^-1 and J_dot formed as
  // matrices by VehicleModel, for the shipped vehicles and the full test vehicle in every DOF set.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const VehicleParameters& p : vehicles()) {
    const VehicleModel model(p);
    const VehicleShape s = vehicle_shape(model);
    const VehicleConstants<double> k = vehicle_constants(model);
    const Vec6 mask = p.dofs.mask();
    for (int trial = 0; trial < 200; ++trial) {
      Vec6 eta, nu, tau, delta;
      for (int i = 0; i < 6; ++i) {
        eta[i] = (i < 3 ? 20.0 : 1.2) * u(rng), nu[i] = (i < 3 ? 2.0 : 0.5) * u(rng);
        tau[i] = 50 * u(rng), delta[i] = 0.5 * u(rng);
      }
      eta = eta.cwiseProduct(mask), nu = nu.cwiseProduct(mask);
      tau = tau.cwiseProduct(mask), delta = delta.cwiseProduct(mask);
      const AttitudeOf<double> a = attitude_of(Attitude(eta));
      const Mat6 J = model.J(eta), J_inv = model.J_inv(eta);
      const Vec6 forces = model.C(nu) * nu + model.D(nu) * nu + model.g(eta);
      double out[6], x_dot[12];
      dynamics::J_times(s, k, a, nu.data(), out);
      expect_near(as_vec(out), J * nu, p.name + " J nu");
      dynamics::J_inv_times(s, k, a, nu.data(), out);
      expect_near(as_vec(out), J_inv * nu, p.name + " J^-1 nu");
      dynamics::M_times(s, k, nu.data(), out);
      expect_near(as_vec(out), model.M() * nu, p.name + " M nu");
      dynamics::nu_dot(s, k, a, nu.data(), tau.data(), delta.data(), out);
      const Vec6 nu_dot = model.M_inv() * (tau - forces) + J_inv * delta;
      expect_near(as_vec(out), nu_dot, p.name + " nu_dot");
      dynamics::theta(s, k, a, nu.data(), out);
      const Vec6 Theta = -J * model.M_inv() * forces + model.J_dot(eta, J * nu) * nu;
      expect_near(as_vec(out), Theta, p.name + " Theta");
      dynamics::state_derivative(s, k, a, nu.data(), tau.data(), delta.data(), x_dot);
      expect_near(as_vec(x_dot), J * nu, p.name + " eta_dot");
      expect_near(as_vec(x_dot + 6), nu_dot, p.name + " state nu_dot");
    }
  }
}

}  // namespace
}  // namespace uuvtrack
