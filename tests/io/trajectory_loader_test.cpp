// The `reference:` section: each kind of geometric reference from YAML, tau_d left to the
// scenario loader, and errors naming the file, line, key, value and what was expected.

#include "uuvtrack/io/trajectory_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "support/trajectory_checks.h"
#include "uuvtrack/reference/helix_trajectory.h"
#include "uuvtrack/reference/lemniscate_trajectory.h"
#include "uuvtrack/reference/waypoint_trajectory.h"

namespace uuvtrack {
namespace {

/// Files by path, for CSV references.
FileReader files(std::map<std::string, std::string> contents) {
  return [contents](const std::filesystem::path& path) -> std::optional<std::string> {
    const auto it = contents.find(path.string());
    if (it == contents.end()) return std::nullopt;
    return it->second;
  };
}

std::shared_ptr<const Trajectory> load(const std::string& text, const FileReader& reader = {}) {
  return load_trajectory_text(text, "s.yaml", "scenarios/here", reader ? reader : files({}));
}

std::string error_of(const std::string& text, const FileReader& reader = {}) {
  try {
    load(text, reader);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TrajectoryLoader, TauDIsLeftToTheScenarioLoader) {
  EXPECT_EQ(load("tau_d: [50, 0, 0, 0, 0]"), nullptr);
}

TEST(TrajectoryLoader, Circle) {
  const auto r = load(
      "circle: {center: [1, 2, 5], radius: 3, speed: 0.5, direction: counterclockwise,\n"
      "         start_phase: pi/2, ramp: 4, heading: tangent, pitch: 0.1}");
  const auto* circle = dynamic_cast<const HelixTrajectory*>(r.get());
  ASSERT_NE(circle, nullptr);
  const HelixParameters& p = circle->parameters();
  EXPECT_EQ(p.center, Vec3(1, 2, 5));
  EXPECT_EQ(p.radius, 3.0);
  EXPECT_NEAR(p.period, 2 * kPi * 3 / 0.5, 1e-12);
  EXPECT_EQ(p.vertical_speed, 0.0);
  EXPECT_EQ(p.turn, Turn::kCounterclockwise);
  EXPECT_NEAR(p.start_phase, kPi / 2, 1e-15);
  EXPECT_EQ(p.ramp, 4.0);
  EXPECT_TRUE(p.attitude.tangent_heading);
  EXPECT_EQ(p.attitude.theta, 0.1);
  EXPECT_NEAR(r->at(30).eta_d_dot.head<3>().norm(), 0.5, 1e-12);
}

TEST(TrajectoryLoader, HelixWithDefaults) {
  const auto r = load("helix: {center: [0, 0, 5], radius: 2, period: 40, vertical_speed: 0.02}");
  const auto* helix = dynamic_cast<const HelixTrajectory*>(r.get());
  ASSERT_NE(helix, nullptr);
  const HelixParameters& p = helix->parameters();
  EXPECT_EQ(p.period, 40.0);
  EXPECT_EQ(p.vertical_speed, 0.02);
  EXPECT_EQ(p.turn, Turn::kClockwise);
  EXPECT_EQ(p.start_phase, 0.0);
  EXPECT_EQ(p.ramp, 0.0);
  EXPECT_TRUE(p.attitude.tangent_heading);
  EXPECT_EQ(p.attitude.theta, 0.0);
  EXPECT_EQ(p.attitude.phi, 0.0);
  EXPECT_NEAR(r->at(100).eta_d[kZ] - r->at(0).eta_d[kZ], 2.0, 1e-12);
}

TEST(TrajectoryLoader, LemniscateBySpeedAndFixedHeading) {
  const auto r = load(
      "lemniscate:\n"
      "  center: [0, 0, 3]\n"
      "  size: 10\n"
      "  speed: 0.4     # mean speed, m/s\n"
      "  orientation: 0.3\n"
      "  heading: 1.5\n");
  const auto* eight = dynamic_cast<const LemniscateTrajectory*>(r.get());
  ASSERT_NE(eight, nullptr);
  const LemniscateParameters& p = eight->parameters();
  EXPECT_NEAR(p.period, 60.9722347 / 0.4, 1e-5);  // length 10 * 6.0972...
  EXPECT_EQ(p.orientation, 0.3);
  EXPECT_FALSE(p.attitude.tangent_heading);
  EXPECT_EQ(r->at(12).eta_d[kPsi], 1.5);
}

TEST(TrajectoryLoader, WaypointsTakeSixOrThePapersFiveNumbers) {
  const auto r = load(
      "waypoints:\n"
      "  interpolation: natural-cubic\n"
      "  points:\n"
      "    - {t: 0,  pose: [0, 0, 5, 0.1, 0.2, 0.3]}\n"
      "    - {t: 20, pose: [10, 0, 5, 0.4, 0.5]}\n");
  const auto* w = dynamic_cast<const WaypointTrajectory*>(r.get());
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->interpolation(), Interpolation::kNaturalCubic);
  EXPECT_EQ(w->times(), (std::vector<double>{0, 20}));
  EXPECT_EQ(w->poses()[0], (Vec6() << 0, 0, 5, 0.1, 0.2, 0.3).finished());
  EXPECT_EQ(w->poses()[1], (Vec6() << 10, 0, 5, 0, 0.4, 0.5).finished());  // x y z theta psi
  const auto q =
      load("waypoints: {points: [{t: 0, pose: [0,0,0,0,0]}, {t: 1, pose: [1,0,0,0,0]}]}");
  EXPECT_EQ(dynamic_cast<const WaypointTrajectory*>(q.get())->interpolation(),
            Interpolation::kQuintic);
}

TEST(TrajectoryLoader, CsvIsRelativeToTheScenario) {
  const FileReader reader = files({{"scenarios/here/paths/a.csv", "t,x\n0,0\n10,5\n20,0\n"}});
  const auto r = load("csv: {file: paths/a.csv}", reader);
  const auto* w = dynamic_cast<const WaypointTrajectory*>(r.get());
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->interpolation(), Interpolation::kClampedCubic);
  EXPECT_EQ(w->times().size(), 3u);
  EXPECT_EQ(r->at(10).eta_d[kX], 5.0);
  EXPECT_EQ(r->describe(),
            "csv scenarios/here/paths/a.csv: 3 poses over 0 to 20 s, "
            "clamped-cubic spline");
  const auto q = load("csv: {file: paths/a.csv, interpolation: quintic}", reader);
  EXPECT_EQ(dynamic_cast<const WaypointTrajectory*>(q.get())->interpolation(),
            Interpolation::kQuintic);
}

TEST(TrajectoryLoader, CsvErrorsNameTheKeyAndTheCsvLine) {
  const FileReader reader = files({{"scenarios/here/b.csv", "t,x\n0,0\n1,zz\n"}});
  EXPECT_EQ(error_of("csv:\n  file: b.csv\n", reader),
            "s.yaml:2: key 'reference.csv.file': scenarios/here/b.csv:3: column 2 'x': value "
            "'zz': expected a finite number");
  EXPECT_EQ(error_of("csv: {file: none.csv}", reader),
            "s.yaml:1: key 'reference.csv.file': scenarios/here/none.csv: cannot read the pose "
            "CSV: no such file");
  EXPECT_EQ(error_of("csv: {}"),
            "s.yaml:1: key 'reference.csv.file' is missing: expected the CSV file of timed poses, "
            "relative to the scenario");
}

TEST(TrajectoryLoader, ExactlyOneKind) {
  EXPECT_EQ(error_of("circle: {center: [0, 0, 0], radius: 1, period: 9}\n"
                     "helix: {center: [0, 0, 0], radius: 1, period: 9, vertical_speed: 1}\n"),
            "s.yaml:1: key 'reference': value a map circle: {center: [0, 0, 0], radius: 1, "
            "period: 9} helix: ...: expected a map with exactly one of tau_d (the paper's Eq. 11 "
            "input), circle, helix, lemniscate, waypoints, csv");
  EXPECT_EQ(error_of("spiral: {}"),
            "s.yaml:1: unknown key 'reference.spiral': expected one of: tau_d, circle, helix, "
            "lemniscate, waypoints, csv, vehicle");
  EXPECT_EQ(error_of(""),
            "s.yaml: key 'reference': value (nothing): expected a map with exactly one of tau_d "
            "(the paper's Eq. 11 input), circle, helix, lemniscate, waypoints, csv");
}

TEST(TrajectoryLoader, PathErrors) {
  EXPECT_EQ(error_of("helix:\n  center: [0, 0, 5]\n  radius: -2\n  period: 4\n"
                     "  vertical_speed: 1\n"),
            "s.yaml:3: key 'reference.helix.radius': value '-2': expected a radius > 0 (m)");
  EXPECT_EQ(error_of("circle:\n  center: [0, 0, 5]\n  period: 4\n"),
            "s.yaml:2: key 'reference.circle.radius' is missing: expected a radius > 0 (m)");
  EXPECT_EQ(error_of("circle: {center: [0, 0], radius: 1, period: 4}"),
            "s.yaml:1: key 'reference.circle.center': value a list [0, 0]: expected a list of 3 "
            "numbers [x, y, z] (m, NED: z down)");
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1], radius: 1, period: 4, speed: 1}"),
            "s.yaml:1: key 'reference.circle.speed': value '1': expected either period or speed, "
            "not both");
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1], radius: 1}"),
            "s.yaml:1: key 'reference.circle.period' is missing: expected the period (s, > 0), "
            "or give the speed (m/s) instead");
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1], radius: 1, period: 4, vertical_speed: 1}"),
            "s.yaml:1: unknown key 'reference.circle.vertical_speed': expected one of: center, "
            "period, speed, direction, start_phase, ramp, heading, pitch, roll, radius");
  EXPECT_EQ(error_of("helix: {center: [0, 0, 1], radius: 1, speed: 0.2, vertical_speed: -0.3}"),
            "s.yaml:1: key 'reference.helix.speed': value '0.2': expected a speed along the path "
            "above |vertical_speed| = 0.3 m/s");
  EXPECT_EQ(error_of("helix: {center: [0, 0, 1], radius: 1, period: 3, vertical_speed: 0}"),
            "s.yaml:1: key 'reference.helix.vertical_speed': value '0': expected a non-zero "
            "vertical speed (m/s, positive down); a circle has none");
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1], radius: 1, period: 3, direction: left}"),
            "s.yaml:1: key 'reference.circle.direction': value 'left': expected clockwise or "
            "counterclockwise (seen from above)");
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1], radius: 1, period: 3, heading: along}"),
            "s.yaml:1: key 'reference.circle.heading': value 'along': expected a number (or a "
            "constant expression such as 0.2*pi)");
  EXPECT_EQ(error_of("lemniscate: {center: [0, 0, 1], size: 1, period: 3, pitch: 2}"),
            "s.yaml:1: key 'reference.lemniscate.pitch': value '2': expected a pitch strictly "
            "between -pi/2 and pi/2 rad");
  EXPECT_EQ(error_of("lemniscate: {center: [0, 0, 1], size: 1, period: 3, ramp: -1}"),
            "s.yaml:1: key 'reference.lemniscate.ramp': value '-1': expected a ramp-in time >= 0 "
            "(s)");
}

TEST(TrajectoryLoader, WaypointErrors) {
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: 0, pose: [0, 0, 5, 0, 0, 0]}\n"
                     "    - {t: 20, pose: [10, 0, 5, 0]}\n"),
            "s.yaml:4: key 'reference.waypoints.points[1].pose': value a list [10, 0, 5, 0]: "
            "expected a list of 6 numbers [x, y, z, phi, theta, psi] (m, rad), or 5 [x, y, z, "
            "theta, psi] (the paper's DOF set, roll 0)");
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: 5, pose: [0, 0, 5, 0, 0]}\n"
                     "    - {t: 5, pose: [1, 0, 5, 0, 0]}\n"),
            "s.yaml:4: key 'reference.waypoints.points[1].t': value '5': expected a time after "
            "the previous point's 5 s (times strictly increasing)");
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: 0, pose: [0, 0, 5, 0, 0]}\n"),
            "s.yaml:3: key 'reference.waypoints.points': value a list - {t: 0, pose: [0, 0, 5, 0, "
            "0]}: expected a list of at least 2 timed poses, e.g. - {t: 0, pose: [0, 0, 5, 0, "
            "0, 0]}");
  EXPECT_EQ(error_of("waypoints:\n  interpolation: linear\n  points: []\n"),
            "s.yaml:2: key 'reference.waypoints.interpolation': value 'linear': expected "
            "quintic, clamped-cubic or natural-cubic");
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: -1, pose: [0, 0, 5, 0, 0]}\n"
                     "    - {t: 1, pose: [x, 0, 5, 0, 0]}\n"),
            "s.yaml:3: key 'reference.waypoints.points[0].t': value '-1': expected a time >= 0 "
            "(s)");
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: 0, pose: [0, 0, 5, 0, 0]}\n"
                     "    - {t: 1, pose: [x, 0, 5, 0, 0]}\n"),
            "s.yaml:4: key 'reference.waypoints.points[1].pose[0]': value 'x': expected a number "
            "(or a constant expression such as 0.2*pi)");
  EXPECT_EQ(error_of("waypoints:\n  points:\n    - {t: 0, pos: [0, 0, 5, 0, 0]}\n"
                     "    - {t: 1, pose: [1, 0, 5, 0, 0]}\n"),
            "s.yaml:3: unknown key 'reference.waypoints.points[0].pos': did you mean 'pose'? "
            "expected one of: t, pose");
}

TEST(TrajectoryLoader, EveryKindReadHasFiniteDifferenceRates) {
  const FileReader reader = files({{"scenarios/here/p.csv",
                                    "t,x,y,z,phi,theta,psi\n0,0,0,5,0,0,0\n4,2,1,5,0,0.1,0.5\n"
                                    "9,5,1,6,0.1,0,1.0\n15,5,6,6,0,0,2.0\n20,0,6,5,0,0,3.5\n"}});
  for (const char* section : {
           "circle: {center: [1, 2, 5], radius: 3, speed: 0.5, ramp: 4, pitch: 0.1}",
           "helix: {center: [0, 0, 5], radius: 2, period: 30, vertical_speed: -0.1, "
           "direction: counterclockwise, start_phase: 2}",
           "lemniscate: {center: [0, 0, 3], size: 10, speed: 0.4, orientation: 2, ramp: 6, "
           "direction: counterclockwise}",
           "csv: {file: p.csv}",
           "csv: {file: p.csv, interpolation: natural-cubic}",
           "csv: {file: p.csv, interpolation: quintic}",
       }) {
    const auto r = load(section, reader);
    for (double t = 0.011; t < 25; t += 0.173) test::expect_rates_are_finite_differences(*r, t);
    for (double join : {4.0, 9.0, 15.0})
      for (double d : {-1e-4, 1e-4}) test::expect_rates_are_finite_differences(*r, join + d);
  }
}

TEST(TrajectoryLoader, YamlSyntaxErrorsNameTheLine) {
  EXPECT_EQ(error_of("circle: {center: [0, 0, 1]\n").substr(0, 9), "s.yaml:2:");
}

}  // namespace
}  // namespace uuvtrack
