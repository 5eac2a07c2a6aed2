// Four runs' observer's truths computed together (observer_truth_lanes.h) must be, lane by lane,
// the bits of detail::observer_truth with the plant's own acceleration, in both builds, for the
// paper's diagonal vehicle and a 6-DOF vehicle of full M, the plants varied from the models.

#include "simulation/observer_truth_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/paper/builtin.h"
#include "simulation/observer_truth.h"

namespace uuvtrack {
namespace {

void expect_lanes_give_each_run_its_truth(const VehicleParameters& model_vehicle, bool widest,
                                          unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> f(0.8, 1.2), angle(-1.2, 1.2), rate(-0.8, 0.8),
      force(-80.0, 80.0);
  const VehicleModel model(model_vehicle);
  std::vector<VehicleModel> plants;
  for (int l = 0; l < kRunLanes; ++l) {
    VehicleParameters v = model_vehicle;
    v.m *= f(rng);
    v.I_o *= f(rng);
    for (int i = 0; i < 6; ++i) v.D_L(i, i) *= f(rng), v.M_A(i, i) *= f(rng);
    plants.emplace_back(v);
  }
  ObserverTruthLanes lanes;
  lanes.use_widest(widest);
  for (int l = 0; l < kRunLanes; ++l) lanes.set_run(l, plants[static_cast<size_t>(l)], model);
  const Vec6 mask = model_vehicle.dofs.mask();
  double largest = 0;
  for (int draw = 0; draw < 300; ++draw) {
    Attitude attitude[kRunLanes];
    Vec6 nu[kRunLanes], tau[kRunLanes], delta[kRunLanes], out[kRunLanes];
    ObserverTruthInputs in[kRunLanes];
    for (int l = 0; l < kRunLanes; ++l) {
      Vec6 eta;
      for (int i = 0; i < 6; ++i) {
        eta[i] = angle(rng);
        nu[l][i] = rate(rng);
        tau[l][i] = force(rng);
        delta[l][i] = force(rng);
      }
      eta = eta.cwiseProduct(mask), nu[l] = nu[l].cwiseProduct(mask);
      tau[l] = tau[l].cwiseProduct(mask), delta[l] = delta[l].cwiseProduct(mask);
      attitude[l] = Attitude(eta);
      in[l] = {&attitude[l], nu[l].data(), tau[l].data(), delta[l].data()};
    }
    lanes.compute(in, out);
    for (int l = 0; l < kRunLanes; ++l) {
      const VehicleModel& plant = plants[static_cast<size_t>(l)];
      const Vec6 own = detail::observer_truth(model, attitude[l], nu[l], tau[l],
                                              plant.nu_dot(attitude[l], nu[l], tau[l], delta[l]));
      ASSERT_EQ(std::memcmp(own.data(), out[l].data(), sizeof(double) * 6), 0)
          << "draw " << draw << " lane " << l << "\n" << own.transpose() << "\n"
          << out[l].transpose();
      largest = std::max(largest, (own - delta[l]).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_GT(largest, 0.1);  // the plants differ from the model: the truth is not delta
}

TEST(ObserverTruthLanes, EachLaneGetsItsRunsBitsForThePapersVehicle) {
  for (bool widest : {false, true})
    expect_lanes_give_each_run_its_truth(builtin_paper_scenario(1).vehicle, widest, widest ? 5 : 6);
}

TEST(ObserverTruthLanes, EachLaneGetsItsRunsBitsForASixDofVehicleOfFullM) {
  const VehicleParameters bluerov2 = load_vehicle_file(
      std::filesystem::path(UUVTRACK_SOURCE_DIR) / "vehicles/bluerov2-heavy.yaml");
  ASSERT_EQ(bluerov2.dofs.size(), 6);
  for (bool widest : {false, true}) expect_lanes_give_each_run_its_truth(bluerov2, widest, 9);
}

TEST(ObserverTruthLanes, OnlyPlantsOfOneShapeAndModelsOfOneShapeShareLanes) {
  const VehicleModel paper(builtin_paper_scenario(1).vehicle);
  const VehicleModel bluerov2(load_vehicle_file(std::filesystem::path(UUVTRACK_SOURCE_DIR) /
                                                "vehicles/bluerov2-heavy.yaml"));
  EXPECT_TRUE(ObserverTruthLanes::can_share({&paper, &paper}, {&paper, &paper}));
  EXPECT_TRUE(ObserverTruthLanes::can_share({&bluerov2}, {&paper}));
  EXPECT_FALSE(ObserverTruthLanes::can_share({&paper, &bluerov2}, {&paper, &paper}));
  EXPECT_FALSE(ObserverTruthLanes::can_share({&paper}, {&paper, &paper}));
  ObserverTruthLanes lanes;
  lanes.set_run(0, paper, paper);
  EXPECT_THROW(lanes.set_run(1, bluerov2, paper), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
