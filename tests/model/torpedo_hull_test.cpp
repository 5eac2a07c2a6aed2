// The torpedo hull's terms (hull_forces.h, torpedo_hull.h) against PythonVehicleSimulator run
// unmodified (tests/data/pvs_remus100.json): Hoerner, crossFlowDrag, forceLiftDrag, and REMUS
// 100's dynamics() with its actuators at rest (hull, C_A zeroed, fading damping, current).

#include "uuvtrack/model/torpedo_hull.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/pvs_remus100_fixture.h"
#include "uuvtrack/model/hull_forces.h"

namespace uuvtrack {
namespace {

using test::close_to_pvs;
using test::json_vector;
using test::pvs_remus100_cases;

constexpr double kHullRel = 1e-12;

TEST(HullForces, HoernerMatchesPvs) {
  for (const auto& c : pvs_remus100_cases("Hoerner")) {
    const double expected = c.at("CY_2D").get<double>();
    EXPECT_NEAR(gnc::Hoerner(c.at("B").get<double>(), c.at("T").get<double>()), expected,
                kHullRel * expected)
        << c.dump();
  }
}

TEST(HullForces, CrossFlowDragMatchesPvs) {
  for (const auto& c : pvs_remus100_cases("crossFlowDrag")) {
    const Vec6 tau = gnc::crossFlowDrag(c.at("L").get<double>(), c.at("B").get<double>(),
                                        c.at("T").get<double>(), json_vector<6>(c.at("nu_r")));
    EXPECT_TRUE(close_to_pvs(tau, json_vector<6>(c.at("tau")), kHullRel)) << c.dump();
  }
}

TEST(HullForces, ForceLiftDragMatchesPvs) {
  for (const auto& c : pvs_remus100_cases("forceLiftDrag")) {
    const Vec6 tau = gnc::forceLiftDrag(c.at("b").get<double>(), c.at("S").get<double>(),
                                        c.at("CD_0").get<double>(), c.at("alpha").get<double>(),
                                        c.at("U_r").get<double>());
    EXPECT_TRUE(close_to_pvs(tau, json_vector<6>(c.at("tau")), kHullRel)) << c.dump();
  }
}

TEST(HullForces, CrossFlowDragScalesWithDensity) {
  const Vec6 nu_r = (Vec6() << 0.3, 0.4, 0.1, 0, 0, 0.2).finished();
  EXPECT_NEAR(gnc::crossFlowDrag(1.6, 0.19, 0.19, nu_r, 2052)[1],
              2 * gnc::crossFlowDrag(1.6, 0.19, 0.19, nu_r)[1], 1e-12);
}

// The values remus100.yaml's comments give (PVS's derived numbers).
TEST(TorpedoHull, DerivedNumbersAreRemus100s) {
  const TorpedoHull hull(test::pvs_remus100_hull());
  EXPECT_NEAR(hull.mass(), 31.0293849758, 1e-9);
  EXPECT_NEAR(hull.weight(), 304.398266613, 1e-8);
  EXPECT_NEAR(hull.lift_drag_area(), 0.2128, 1e-12);
  EXPECT_NEAR(hull.parasitic_drag(), 0.0559596191, 1e-10);
  const Vec6 expected_added =
      (Vec6() << 0.8389085933, 29.4376366157, 29.4376366157, 0.0336048239, 3.4262101147,
       3.4262101147)
          .finished();
  EXPECT_LT((hull.M_A().diagonal() - expected_added).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TorpedoHull, HullOnlyDynamicsMatchPvs) {
  const TorpedoHull hull(test::pvs_remus100_hull());
  for (const auto& c : pvs_remus100_cases("hull_only")) {
    const Vec6 nu_dot = hull.nu_dot(json_vector<6>(c.at("eta")), json_vector<6>(c.at("nu")),
                                    Vec6::Zero(), test::pvs_current(c));
    EXPECT_TRUE(close_to_pvs(nu_dot, json_vector<6>(c.at("nu_dot")), kHullRel)) << c.dump();
  }
}

// The fixture tells the terms apart: with C_A's Munk terms kept, or the damping not fading, or
// no current, most states disagree with PVS far beyond the tolerance.
TEST(TorpedoHull, TheFixtureSeesEachTerm) {
  TorpedoHullParams munk = test::pvs_remus100_hull();
  munk.zero_munk_terms = false;
  TorpedoHullParams no_fade = test::pvs_remus100_hull();
  no_fade.linear_damping_fade = 0;
  for (const auto& [params, ignore_current] :
       {std::pair{munk, false}, std::pair{no_fade, false},
        std::pair{test::pvs_remus100_hull(), true}}) {
    const TorpedoHull hull(params);
    int disagree = 0, with_current = 0;
    for (const auto& c : pvs_remus100_cases("hull_only")) {
      const Vec3 v_c = ignore_current ? Vec3::Zero() : test::pvs_current(c);
      const Vec6 nu_dot = hull.nu_dot(json_vector<6>(c.at("eta")), json_vector<6>(c.at("nu")),
                                      Vec6::Zero(), v_c);
      if (!close_to_pvs(nu_dot, json_vector<6>(c.at("nu_dot")), 1e-6)) ++disagree;
      if (c.at("V_c").get<double>() > 0) ++with_current;
    }
    EXPECT_GE(disagree, ignore_current ? with_current : 30);
  }
}

TEST(TorpedoHull, RefusesAHullWithoutRollStability) {
  TorpedoHullParams h = test::pvs_remus100_hull();
  h.r_G = Vec3(0, 0, -0.01);
  EXPECT_THROW(TorpedoHull{h}, std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
