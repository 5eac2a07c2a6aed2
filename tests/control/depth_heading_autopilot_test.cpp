// PVS's REMUS 100 depth and heading autopilots (depth_heading_autopilot.h) against
// PythonVehicleSimulator's depthHeadingAutopilot run unmodified, 50 calls in sequence per run
// (tests/data/pvs_remus100.json); and in a closed loop with the AUV plant.

#include "uuvtrack/control/depth_heading_autopilot.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "support/pvs_remus100_fixture.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/auv_plant.h"

namespace uuvtrack {
namespace {

using test::close_to_pvs;
using test::json_vector;

TEST(DepthHeadingAutopilot, MatchesPvsCallByCall) {
  int calls = 0;
  for (const auto& run : test::pvs_remus100_cases("depthHeadingAutopilot")) {
    DepthHeadingAutopilot autopilot;
    const double psi_ref = run.at("psi_ref_deg").get<double>() * (kPi / 180);
    for (const auto& c : run.at("calls")) {
      const Vec3 u = autopilot.update(json_vector<6>(c.at("eta")), json_vector<6>(c.at("nu")),
                                      run.at("z_ref").get<double>(), psi_ref,
                                      run.at("n_ref").get<double>(),
                                      run.at("sampleTime").get<double>());
      ASSERT_TRUE(close_to_pvs(u, json_vector<3>(c.at("u_control")), 1e-12))
          << "call " << calls << ": " << c.dump();
      ++calls;
    }
  }
  EXPECT_EQ(calls, 300);
}

// PVS's demo (main.py's remus100 'depthHeadingAutopilot' case: 30 m, 50 deg, 1525 rpm, no
// current), 0.02 s control period, the plant stepped by RK4 with the commands held: after
// 600 s the AUV holds the depth to 0.1 m and the heading to 0.1 deg.
TEST(DepthHeadingAutopilot, ClosedLoopReachesDepthAndHeading) {
  const AuvPlant plant(
      load_vehicle_file(std::string(UUVTRACK_SOURCE_DIR) + "/vehicles/remus100.yaml"));
  DepthHeadingAutopilot autopilot;
  AuvState x = plant.rest();
  const double h = 0.02, psi_ref = 50 * kPi / 180;
  for (int k = 0; k < 30000; ++k) {
    const Vec3 u = autopilot.update(x.eta, x.nu, 30, psi_ref, 1525, h);
    AuvActuators c(3);
    c << u[0], u[1], u[2];
    x = plant.rk4_step(x, c, Vec3::Zero(), h);
  }
  EXPECT_NEAR(x.eta[kZ], 30, 0.1);  // measured: 5 mm off
  EXPECT_NEAR(x.eta[kPsi], psi_ref, 0.1 * kPi / 180);  // measured: 2e-9 rad
  EXPECT_GT(x.nu[0], 1.5);  // m/s: near full speed at 1525 rpm
}


// The registered autopilot's sections are its gain table, row for row, and its factory reads
// every row into its member (tuning bounds a quarter and four times the struct's default).
TEST(DepthHeadingAutopilot, ItsRegistrySectionsAndReaderAreItsGainTable) {
  struct Pair {
    double a = 2, b = 0.5;
  };
  constexpr auto fields = std::to_array<AutopilotGainField<Pair>>({
      {"one", "a", &Pair::a, GainRule::kPositive, "s", "first"},
      {"two", "b", &Pair::b, GainRule::kNonNegative, "1/s", "second"},
  });
  const std::vector<GainSectionSpec> sections = autopilot_sections(fields);
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[1].name, "two");
  ASSERT_EQ(sections[1].gains.size(), 1u);
  EXPECT_EQ(sections[1].gains[0].key, "b");
  EXPECT_EQ(sections[1].gains[0].rule, GainRule::kNonNegative);
  EXPECT_EQ(sections[1].gains[0].default_value, 0.5);
  EXPECT_EQ(sections[1].gains[0].lower, 0.125);
  EXPECT_EQ(sections[1].gains[0].upper, 2.0);
  EXPECT_EQ(sections[1].gains[0].unit, "1/s");
  EXPECT_EQ(sections[1].gains[0].description, "second");

  const AutopilotType* t = find_autopilot_type("depth-heading");
  ASSERT_NE(t, nullptr);
  size_t rows = 0;
  for (const GainSectionSpec& s : t->spec.sections)
    for (const GainSpec& g : s.gains) {
      ASSERT_LT(rows, kDepthHeadingGainFields.size());
      const auto& f = kDepthHeadingGainFields[rows++];
      EXPECT_EQ(s.name, f.section);
      EXPECT_EQ(g.key, f.key);
      EXPECT_EQ(g.default_value, DepthHeadingAutopilotParams{}.*f.member) << g.key;
    }
  EXPECT_EQ(rows, kDepthHeadingGainFields.size());

  // Each gain reaches its own member: value i + 1 on row i.
  GainValues values = t->spec.defaults();
  for (size_t i = 0; i < kDepthHeadingGainFields.size(); ++i)
    values.set(kDepthHeadingGainFields[i].section, kDepthHeadingGainFields[i].key,
               Vec6::Constant(static_cast<double>(i + 1)));
  const DepthHeadingAutopilotParams p = autopilot_params_from(values, kDepthHeadingGainFields);
  for (size_t i = 0; i < kDepthHeadingGainFields.size(); ++i)
    EXPECT_EQ(p.*kDepthHeadingGainFields[i].member, static_cast<double>(i + 1))
        << kDepthHeadingGainFields[i].key;
}

}  // namespace
}  // namespace uuvtrack
