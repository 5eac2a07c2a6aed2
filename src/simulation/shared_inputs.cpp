#include "uuvtrack/simulation/shared_inputs.h"

#include "simulation/shared_input_tables.h"

#include "uuvtrack/control/tracking_error.h"
#include "model/vehicle_rhs.h"
#include "simulation/loop_times.h"

namespace uuvtrack {

namespace {

constexpr std::size_t kSharedInputsLimitBytes = std::size_t{512} << 20;

std::size_t plant_instants(const SimulationOptions& o) {  // N + 1
  return static_cast<std::size_t>(o.control_steps()) * static_cast<std::size_t>(o.substeps()) + 1;
}

}  // namespace

std::size_t shared_inputs_bytes(const SimulationOptions& o, bool reference, bool disturbance) {
  const std::size_t n = plant_instants(o), k = static_cast<std::size_t>(o.control_steps()) + 1;
  std::size_t bytes = 0;
  if (reference) bytes += k * (sizeof(ReferenceSample) + sizeof(Vec6)) + n * (sizeof(Vec6) + 1);
  if (disturbance) bytes += 2 * n * sizeof(Vec6);
  return bytes;
}

bool plant_steps_tabulable(const SimulationOptions& o) {
  return static_cast<double>(o.control_steps()) * o.substeps() < 1e9;
}

bool shared_inputs_fit(const SimulationOptions& o, bool reference, bool disturbance) {
  return plant_steps_tabulable(o) &&
         shared_inputs_bytes(o, reference, disturbance) <= kSharedInputsLimitBytes;
}

namespace {

struct LoopShape {
  Vec6 mask;
  long K;     // control periods
  int S;      // plant steps per control period
  double T;   // control period, s
  double h;   // plant step, s
  std::size_t N;  // plant steps
};

LoopShape loop_shape(const Scenario& s) {
  const long K = s.simulation.control_steps();
  const int S = s.simulation.substeps();
  return {s.dofs().mask(), K, S, s.simulation.control_period_s, s.simulation.plant_step_s,
          static_cast<std::size_t>(K) * static_cast<std::size_t>(S)};
}

}  // namespace

void fill_shared_disturbance(const Scenario& s, SharedDisturbance& out) {
  const LoopShape L = loop_shape(s);
  out.delta.resize(2 * L.N + 1);
  detail::for_each_disturbance_time(L.K, L.S, L.T, L.h, [&](std::size_t n, double t) {
    out.delta[n] = s.disturbance(t).cwiseProduct(L.mask);
  });
}

std::shared_ptr<const SharedDisturbance> make_shared_disturbance(const Scenario& s) {
  auto out = std::make_shared<SharedDisturbance>();
  fill_shared_disturbance(s, *out);
  return out;
}

std::shared_ptr<const SharedReference> make_shared_reference(const Scenario& s) {
  const LoopShape L = loop_shape(s);
  const Vec6& mask = L.mask;
  auto out = std::make_shared<SharedReference>();
  SharedReference& in = *out;
  in.sample.resize(static_cast<std::size_t>(L.K) + 1);
  in.eta_d.resize(L.N + 1);
  in.finite.resize(L.N + 1);
  const auto plant_instant = [&](long k, int j) {
    return static_cast<std::size_t>(k) * static_cast<std::size_t>(L.S) + static_cast<std::size_t>(j);
  };
  if (const Trajectory* trajectory = s.reference.trajectory.get()) {
    const auto at_plant_instant = [&](std::size_t n, double t) {
      in.eta_d[n] = trajectory->at(t).eta_d.cwiseProduct(mask);
      in.finite[n] = in.eta_d[n].allFinite();
    };
    at_plant_instant(0, 0.0);
    for (long k = 0; k < L.K; ++k) {
      in.sample[static_cast<std::size_t>(k)] =
          detail::masked_sample(*trajectory, static_cast<double>(k) * L.T, mask);
      for (int j = 0; j < L.S; ++j)
        at_plant_instant(plant_instant(k, j + 1), detail::plant_step_times(k, j, L.S, L.T, L.h).end);
    }
    in.sample[static_cast<std::size_t>(L.K)] =
        detail::masked_sample(*trajectory, static_cast<double>(L.K) * L.T, mask);
    return out;
  }

  // Eq. 11: the reference model driven by tau_d, as Simulation integrates it.
  const VehicleModel model(s.reference.model);
  in.nu_d.resize(static_cast<std::size_t>(L.K) + 1);
  Vec12 x_d = detail::stack(s.initial.eta_d.cwiseProduct(mask), s.initial.nu_d.cwiseProduct(mask));
  Vec6 tau_d_now = s.reference.tau_d(0.0).cwiseProduct(mask);
  const auto at_control_instant = [&](long k) {
    const Vec6 eta_d = x_d.head<6>(), nu_d = x_d.tail<6>();
    in.sample[static_cast<std::size_t>(k)] =
        model_reference_sample(model, eta_d, Attitude(eta_d), nu_d, tau_d_now);
    in.nu_d[static_cast<std::size_t>(k)] = nu_d;
  };
  const auto at_plant_instant = [&](std::size_t n) {
    in.eta_d[n] = x_d.head<6>();
    in.finite[n] = x_d.allFinite();
  };
  at_plant_instant(0);
  for (long k = 0; k < L.K; ++k) {
    at_control_instant(k);
    for (int j = 0; j < L.S; ++j) {
      const detail::PlantStepTimes t = detail::plant_step_times(k, j, L.S, L.T, L.h);
      detail::eq11_reference_step(model, s.reference.tau_d, mask, L.h, t.mid, t.end, x_d,
                                  tau_d_now);
      at_plant_instant(plant_instant(k, j + 1));
    }
  }
  at_control_instant(L.K);
  return out;
}

SharedInputs make_shared_inputs(const Scenario& s) {
  if (s.vehicle.hull) return {};  // a torpedo AUV's reference is computed online (auv_loop.h)
  if (!shared_inputs_fit(s.simulation, true, true)) return {};
  return {make_shared_reference(s), make_shared_disturbance(s), nullptr};
}

SharedInputs shared_inputs_for_controllers(const Scenario& s, std::size_t controllers) {
  return controllers > 1 ? make_shared_inputs(s) : SharedInputs{};
}

}  // namespace uuvtrack
