// The MSS/PVS GNC functions (uuvtrack::gnc) against input/output pairs produced by running
// PythonVehicleSimulator (tests/data/pvs_gnc.json, see tests/data/README.md), and against
// invariants that hold whatever the implementation: skew symmetry, orthonormality, inverses,
// finite differences, energy conservation, hand-computed cases.

#include "uuvtrack/model/gnc.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

namespace uuvtrack::gnc {
namespace {

using nlohmann::json;

// The fixture's suggested tolerance for algebraic functions: rel 1e-12. Entries of a matrix
// can cancel to near zero (Rzyx's sums of products), so each entry is compared relative to
// the largest entry of the expected matrix, not to itself.
constexpr double kGncRel = 1e-12;

const json& fixture() {
  static const json j = [] {
    const std::string path = std::string(UUVTRACK_SOURCE_DIR) + "/tests/data/pvs_gnc.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return json::parse(in);
  }();
  return j;
}

const json& cases(const std::string& section) {
  const json& c = fixture().at(section).at("cases");
  if (c.empty()) throw std::runtime_error("no cases in " + section);
  return c;
}

template <int N>
Eigen::Matrix<double, N, 1> vec(const json& j) {
  if (j.size() != static_cast<size_t>(N)) throw std::runtime_error("bad length: " + j.dump());
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = j.at(static_cast<size_t>(i)).get<double>();
  return v;
}

// Row-major nested lists, as the fixture writes matrices.
template <int N>
Eigen::Matrix<double, N, N> mat(const json& j) {
  if (j.size() != static_cast<size_t>(N)) throw std::runtime_error("bad rows: " + j.dump());
  Eigen::Matrix<double, N, N> m;
  for (int r = 0; r < N; ++r) m.row(r) = vec<N>(j.at(static_cast<size_t>(r))).transpose();
  return m;
}

template <typename A, typename B>
::testing::AssertionResult close(const A& actual, const B& expected, double rel,
                                 const std::string& what) {
  const double scale = expected.cwiseAbs().maxCoeff();
  const double tol = rel * (scale > 0.0 ? scale : 1.0);
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << ": max |error| " << err << " > " << tol << "\nactual:\n"
         << actual << "\nexpected:\n"
         << expected;
}

std::mt19937_64& rng() {
  static std::mt19937_64 r(20240601);
  return r;
}
double uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng());
}
template <int N>
Eigen::Matrix<double, N, 1> random_vec(double lo, double hi) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = uniform(lo, hi);
  return v;
}
// Attitude away from the pitch singularity.
Vec3 random_angles() { return Vec3(uniform(-kPi, kPi), uniform(-1.4, 1.4), uniform(-kPi, kPi)); }

// ---- against PythonVehicleSimulator ---------------------------------------------------

TEST(GncFixture, MetaNamesTheSource) {
  const json& meta = fixture().at("_meta");
  EXPECT_EQ(meta.at("source_repo"), "https://github.com/cybergalactic/PythonVehicleSimulator");
  EXPECT_EQ(meta.at("source_commit").get<std::string>().size(), 40u);
}

TEST(GncFixture, SmtrxAndHmtrx) {
  for (const json& c : cases("Smtrx_Hmtrx")) {
    const Vec3 a = vec<3>(c.at("a"));
    EXPECT_TRUE(close(Smtrx(a), mat<3>(c.at("S")), kGncRel, "Smtrx " + c.at("a").dump()));
    EXPECT_TRUE(close(Hmtrx(a), mat<6>(c.at("H")), kGncRel, "Hmtrx " + c.at("a").dump()));
  }
}

TEST(GncFixture, SsaIsBitForBitPythonModulo) {
  // fmod is exact and the shift by 2 pi is the same single rounding Python's % does, so the
  // results are identical, not merely close.
  for (const json& c : cases("ssa")) {
    const double angle = c.at("angle").get<double>();
    EXPECT_EQ(ssa(angle), c.at("ssa").get<double>()) << "angle " << angle;
  }
}

TEST(GncFixture, RzyxTzyxAndJ) {
  for (const json& c : cases("Rzyx_Tzyx_J")) {
    const double phi = c.at("phi"), theta = c.at("theta"), psi = c.at("psi");
    const std::string at =
        " at " + std::to_string(phi) + ", " + std::to_string(theta) + ", " + std::to_string(psi);
    EXPECT_TRUE(close(Rzyx(phi, theta, psi), mat<3>(c.at("Rzyx")), kGncRel, "Rzyx" + at));
    EXPECT_TRUE(close(Tzyx(phi, theta), mat<3>(c.at("Tzyx")), kGncRel, "Tzyx" + at));
    EXPECT_TRUE(close(eulerang(phi, theta, psi), mat<6>(c.at("J")), kGncRel, "eulerang" + at));
  }
}

TEST(GncFixture, AttitudeEuler) {
  for (const json& c : cases("attitudeEuler")) {
    const Vec6 next = attitudeEuler(vec<6>(c.at("eta")), vec<6>(c.at("nu")), c.at("sampleTime"));
    EXPECT_TRUE(close(next, vec<6>(c.at("eta_next")), kGncRel, "attitudeEuler " + c.at("eta").dump()));
  }
}

TEST(GncFixture, M2cSixAndThreeDof) {
  int six = 0, three = 0;
  for (const json& c : cases("m2c")) {
    const std::string what = "m2c " + c.at("kind").get<std::string>();
    if (c.at("nu").size() == 6) {
      EXPECT_TRUE(close(m2c(mat<6>(c.at("M")), vec<6>(c.at("nu"))), mat<6>(c.at("C")), kGncRel, what));
      ++six;
    } else {
      EXPECT_TRUE(close(m2c(mat<3>(c.at("M")), vec<3>(c.at("nu"))), mat<3>(c.at("C")), kGncRel, what));
      ++three;
    }
  }
  // The fixture must exercise both forms (and its nonsymmetric and REMUS 100 cases).
  EXPECT_GT(six, 0);
  EXPECT_GT(three, 0);
}

TEST(GncFixture, Gvect) {
  for (const json& c : cases("gvect")) {
    const Vec6 g = gvect(c.at("W"), c.at("B"), c.at("theta"), c.at("phi"), vec<3>(c.at("r_bg")),
                         vec<3>(c.at("r_bb")));
    EXPECT_TRUE(close(g, vec<6>(c.at("g")), kGncRel, "gvect " + c.dump()));
  }
}

// ---- invariants -------------------------------------------------------------------------

TEST(Smtrx, IsSkewAndGivesTheCrossProduct) {
  for (int k = 0; k < 100; ++k) {
    const Vec3 a = random_vec<3>(-10, 10), b = random_vec<3>(-10, 10);
    const Mat3 S = Smtrx(a);
    EXPECT_TRUE((S + S.transpose()).isZero(0.0));
    EXPECT_TRUE(close(S * b, a.cross(b), 1e-15, "S(a) b"));
    EXPECT_TRUE(close(Vec3(S(2, 1), S(0, 2), S(1, 0)), a, 0.0, "vex(S(a))"));
  }
}

TEST(Hmtrx, InverseIsHOfMinusRAndItMovesForces) {
  for (int k = 0; k < 100; ++k) {
    const Vec3 r = random_vec<3>(-2, 2);
    EXPECT_TRUE(close(Hmtrx(r) * Hmtrx(-r), Mat6::Identity(), 1e-15, "H(r) H(-r)"));
    // tau_CO = H^T tau_CG: a force f at CG gives the same force and the moment r x f at CO.
    const Vec3 f = random_vec<3>(-100, 100);
    Vec6 tau_cg = Vec6::Zero();
    tau_cg.head<3>() = f;
    Vec6 tau_co;
    tau_co << f, r.cross(f);
    EXPECT_TRUE(close(Hmtrx(r).transpose() * tau_cg, tau_co, 1e-14, "H^T tau"));
  }
}

TEST(Hmtrx, MovesTheRigidBodyMassToCoByTheParallelAxisTheorem) {
  // M_CO = H^T M_CG H for r = r_bg: [m I, -m S(r); m S(r), I_g + m (|r|^2 I - r r^T)].
  const double m = 40.0;
  const Mat3 I_g = Vec3(2.0, 6.0, 7.0).asDiagonal();
  Mat6 M_cg = Mat6::Zero();
  M_cg.block<3, 3>(0, 0) = m * Mat3::Identity();
  M_cg.block<3, 3>(3, 3) = I_g;
  const Vec3 r(0.1, -0.05, 0.2);
  Mat6 expected;
  expected << m * Mat3::Identity(), -m * Smtrx(r), m * Smtrx(r),
      I_g + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  EXPECT_TRUE(close(Hmtrx(r).transpose() * M_cg * Hmtrx(r), expected, 1e-15, "M_CO"));
}

TEST(Ssa, StaysInTheHalfOpenIntervalAndDiffersByTurns) {
  EXPECT_EQ(ssa(kPi), -kPi);
  EXPECT_EQ(ssa(-kPi), -kPi);
  EXPECT_EQ(ssa(0.0), 0.0);
  EXPECT_DOUBLE_EQ(ssa(3.0 * kPi / 2.0), -kPi / 2.0);
  EXPECT_DOUBLE_EQ(ssa(-3.0 * kPi / 2.0), kPi / 2.0);
  // Just below -pi: the remainder rounds to 2 pi, where Python's % gives +pi.
  EXPECT_EQ(ssa(std::nextafter(-kPi, -4.0)), -kPi);
  for (int k = 0; k < 10000; ++k) {
    const double angle = uniform(-100.0, 100.0);
    const double a = ssa(angle);
    ASSERT_GE(a, -kPi) << angle;
    ASSERT_LT(a, kPi) << angle;
    const double turns = (angle - a) / (2.0 * kPi);
    ASSERT_NEAR(turns, std::round(turns), 1e-12) << angle;
  }
}

TEST(Rzyx, IsARotationComposedZYX) {
  for (int k = 0; k < 100; ++k) {
    const Vec3 t = random_angles();
    const Mat3 R = Rzyx(t[0], t[1], t[2]);
    EXPECT_TRUE(close(R.transpose() * R, Mat3::Identity(), 1e-15, "R^T R"));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    // Independently: Rz(psi) Ry(theta) Rx(phi) from Eigen's axis-angle rotations.
    const Mat3 expected =
        (Eigen::AngleAxisd(t[2], Vec3::UnitZ()) * Eigen::AngleAxisd(t[1], Vec3::UnitY()) *
         Eigen::AngleAxisd(t[0], Vec3::UnitX()))
            .toRotationMatrix();
    EXPECT_TRUE(close(R, expected, 1e-15, "Rz Ry Rx"));
  }
}

TEST(Tzyx, MapsBodyRatesToEulerRatesLikeTheRotationDoes) {
  // With omega the body angular velocity, R_dot = R S(omega) and Theta_dot = T omega. So a
  // central difference of R along Theta_dot = T omega must give R S(omega).
  for (int k = 0; k < 50; ++k) {
    const Vec3 t = random_angles(), omega = random_vec<3>(-1, 1);
    const Vec3 Theta_dot = Tzyx(t[0], t[1]) * omega;
    const double h = 1e-6;
    const Vec3 tp = t + h * Theta_dot, tm = t - h * Theta_dot;
    const Mat3 R_dot_fd = (Rzyx(tp[0], tp[1], tp[2]) - Rzyx(tm[0], tm[1], tm[2])) / (2 * h);
    EXPECT_TRUE(close(R_dot_fd, Rzyx(t[0], t[1], t[2]) * Smtrx(omega), 1e-8, "R S(omega)"));
    EXPECT_TRUE(close(Tzyx_inv(t[0], t[1]) * Tzyx(t[0], t[1]), Mat3::Identity(), 1e-14, "T^-1 T"));
  }
}

TEST(Eulerang, InverseTimesJIsIdentity) {
  for (int k = 0; k < 100; ++k) {
    const Vec3 t = random_angles();
    const Mat6 J = eulerang(t[0], t[1], t[2]);
    const Mat6 J_inv = eulerang_inv(t[0], t[1], t[2]);
    // T grows as 1/cos(theta): scale the tolerance with the condition of J.
    const double c = 1.0 / std::cos(t[1]);
    EXPECT_TRUE(close(J_inv * J, Mat6::Identity(), 1e-15 * c * c, "J^-1 J"));
    EXPECT_TRUE(close(J * J_inv, Mat6::Identity(), 1e-15 * c * c, "J J^-1"));
    EXPECT_TRUE(close(J_inv, J.inverse(), 1e-13 * c * c, "J^-1 vs LU inverse"));
  }
}

TEST(JDot, MatchesCentralDifferencesAlongATrajectory) {
  // eta(t) a smooth motion through large roll, pitch and yaw; J_dot(eta, eta_dot) against
  // (J(eta(t + h)) - J(eta(t - h))) / 2h.
  const auto eta_at = [](double t) {
    Vec6 eta;
    eta << 3 * t, -2 * t, 0.5 * t, 1.2 * std::sin(0.7 * t), 1.1 * std::sin(0.4 * t + 0.3),
        -2.5 + 0.9 * t;
    return eta;
  };
  const auto eta_dot_at = [](double t) {
    Vec6 d;
    d << 3, -2, 0.5, 1.2 * 0.7 * std::cos(0.7 * t), 1.1 * 0.4 * std::cos(0.4 * t + 0.3), 0.9;
    return d;
  };
  const auto J_of = [](const Vec6& eta) { return eulerang(eta[kPhi], eta[kTheta], eta[kPsi]); };
  const double h = 1e-5;
  for (double t = 0.0; t <= 20.0; t += 0.25) {
    const Mat6 fd = (J_of(eta_at(t + h)) - J_of(eta_at(t - h))) / (2 * h);
    const Mat6 analytic = J_dot(eta_at(t), eta_dot_at(t));
    EXPECT_TRUE(close(analytic, fd, 1e-8, "J_dot at t = " + std::to_string(t)));
    // The eta_dot of a finite difference of eta itself, as a check on the check.
    const Vec6 eta_dot_fd = (eta_at(t + h) - eta_at(t - h)) / (2 * h);
    ASSERT_TRUE(close(eta_dot_fd, eta_dot_at(t), 1e-8, "eta_dot"));
  }
  // Position rates do not enter J_dot.
  Vec6 with_position = eta_dot_at(1.0);
  with_position.head<3>() << 100, -50, 7;
  EXPECT_TRUE(J_dot(eta_at(1.0), with_position) == J_dot(eta_at(1.0), eta_dot_at(1.0)));
}

TEST(AttitudeEuler, IsOneEulerStepOfEtaDotEqualsJNu) {
  for (int k = 0; k < 50; ++k) {
    Vec6 eta;
    eta << random_vec<3>(-100, 100), random_angles();
    const Vec6 nu = random_vec<6>(-2, 2);
    const double h = uniform(0.001, 0.1);
    const Vec6 expected = eta + h * eulerang(eta[kPhi], eta[kTheta], eta[kPsi]) * nu;
    EXPECT_TRUE(close(attitudeEuler(eta, nu, h), expected, 1e-14, "eta + h J nu"));
  }
}

Mat6 random_spd6() {
  Mat6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = uniform(-3, 3);
  return A * A.transpose() + Mat6::Identity();
}

TEST(M2c, IsSkewSoItDoesNoWork) {
  for (int k = 0; k < 100; ++k) {
    const Mat6 M = random_spd6();
    const Vec6 nu = random_vec<6>(-3, 3);
    const Mat6 C = m2c(M, nu);
    const double scale = (M * nu).cwiseAbs().maxCoeff();
    EXPECT_TRUE(close(C + C.transpose(), Mat6::Zero(), 1e-15 * scale, "C + C^T"));
    EXPECT_NEAR(nu.dot(C * nu), 0.0, 1e-13 * scale * nu.squaredNorm());
    // Its top-left block is zero (Theorem 3.2's parametrization).
    EXPECT_TRUE((C.block<3, 3>(0, 0).isZero(0.0)));
  }
}

TEST(M2c, UsesOnlyTheSymmetricPartOfM) {
  for (int k = 0; k < 20; ++k) {
    const Mat6 M = random_spd6();
    Mat6 A;
    for (int i = 0; i < 36; ++i) A.data()[i] = uniform(-3, 3);
    const Mat6 skew = A - A.transpose();
    const Vec6 nu = random_vec<6>(-3, 3);
    EXPECT_TRUE(close(m2c(Mat6(M + skew), nu), m2c(M, nu), 1e-14, "m2c(M + skew)"));
  }
}

TEST(M2c, TransformsLikeMBetweenReferencePoints) {
  // Moving the reference point by r: M' = H^T M H, nu = H^-1 nu_old, so
  // C'(nu) = H^T C(H nu) H (Fossen 2021, Ch. 3, for C_RB; here for any M).
  for (int k = 0; k < 20; ++k) {
    const Mat6 M = random_spd6();
    const Vec3 r = random_vec<3>(-1, 1);
    const Vec6 nu = random_vec<6>(-2, 2);
    const Mat6 H = Hmtrx(r);
    EXPECT_TRUE(close(m2c(Mat6(H.transpose() * M * H), nu), H.transpose() * m2c(M, H * nu) * H,
                      1e-14, "C at the moved point"));
  }
}

TEST(M2c, DiagonalRigidBodyGivesEulersEquations) {
  // A body at its CG with principal axes: M = diag(m, m, m, Ix, Iy, Iz). By hand,
  // C(nu) nu = [m (q w - r v), m (r u - p w), m (p v - q u),
  //             (Iz - Iy) q r, (Ix - Iz) r p, (Iy - Ix) p q].
  const double m = 30.0, Ix = 2.0, Iy = 5.0, Iz = 7.0;
  Vec6 diag;
  diag << m, m, m, Ix, Iy, Iz;
  const Mat6 M = diag.asDiagonal();
  const double u = 1.5, v = -0.3, w = 0.2, p = 0.1, q = -0.4, r = 0.6;
  Vec6 nu;
  nu << u, v, w, p, q, r;
  Vec6 expected;
  expected << m * (q * w - r * v), m * (r * u - p * w), m * (p * v - q * u), (Iz - Iy) * q * r,
      (Ix - Iz) * r * p, (Iy - Ix) * p * q;
  EXPECT_TRUE(close(m2c(M, nu) * nu, expected, 1e-15, "C nu"));
}

TEST(M2c, ThreeDofIsTheSixDofRestrictedToSurgeSwayYaw) {
  // A 6-DOF M that couples only sway and yaw, with w = p = q = 0: the 6-DOF C(nu) nu's
  // X, Y and N are the 3-DOF C(nu) nu.
  for (int k = 0; k < 20; ++k) {
    const double m11 = uniform(10, 50), m22 = uniform(10, 50), m23 = uniform(-5, 5);
    const double m33 = uniform(10, 50);
    Mat6 M = Mat6::Identity() * 20.0;
    M(0, 0) = m11;
    M(1, 1) = m22;
    M(1, 5) = M(5, 1) = m23;
    M(5, 5) = m33;
    Mat3 M3;
    M3 << m11, 0, 0, 0, m22, m23, 0, m23, m33;
    const Vec3 nu3 = random_vec<3>(-2, 2);
    Vec6 nu = Vec6::Zero();
    nu[0] = nu3[0];
    nu[1] = nu3[1];
    nu[5] = nu3[2];
    const Mat3 C3 = m2c(M3, nu3);
    EXPECT_TRUE(close(C3 + C3.transpose(), Mat3::Zero(), 0.0, "3-DOF C skew"));
    const Vec6 f6 = m2c(M, nu) * nu;
    const Vec3 f3 = C3 * nu3;
    EXPECT_TRUE(close(Vec3(f6[0], f6[1], f6[5]), f3, 1e-14, "3-DOF vs 6-DOF"));
  }
}

TEST(Gvect, HandCaseNeutralBodyWithCgBelowCb) {
  // W = B, CB at CO, CG a distance z_g below: only the righting moments
  // K = z_g W cos(theta) sin(phi), M = z_g W sin(theta) (Fossen's metacentric restoring).
  const double W = 1000.0, z_g = 0.05, theta = 0.3, phi = -0.2;
  const Vec6 g = gvect(W, W, theta, phi, Vec3(0, 0, z_g), Vec3::Zero());
  Vec6 expected;
  expected << 0, 0, 0, z_g * W * std::cos(theta) * std::sin(phi), z_g * W * std::sin(theta), 0;
  EXPECT_TRUE(close(g, expected, 1e-15, "neutral, z_g"));
  // Pitch before roll: swapping them changes the answer.
  EXPECT_FALSE(close(gvect(W, W, phi, theta, Vec3(0, 0, z_g), Vec3::Zero()), expected, 1e-6, ""));
}

TEST(Gvect, IsMinusTheWeightAndBuoyancyWrenchInBody) {
  // g = -[f_g + f_b; r_bg x f_g + r_bb x f_b], f_g = R^T [0, 0, W], f_b = -R^T [0, 0, B],
  // built here from Rzyx and cross products.
  for (int k = 0; k < 100; ++k) {
    const Vec3 t = random_angles();
    const double W = uniform(100, 1e5), B = W * uniform(0.9, 1.1);
    const Vec3 r_bg = random_vec<3>(-0.5, 0.5), r_bb = random_vec<3>(-0.5, 0.5);
    const Mat3 R = Rzyx(t[0], t[1], t[2]);
    const Vec3 f_g = R.transpose() * Vec3(0, 0, W), f_b = -R.transpose() * Vec3(0, 0, B);
    Vec6 expected;
    expected << -(f_g + f_b), -(r_bg.cross(f_g) + r_bb.cross(f_b));
    EXPECT_TRUE(close(gvect(W, B, t[1], t[0], r_bg, r_bb), expected, 1e-14, "g(eta)"));
  }
}

}  // namespace
}  // namespace uuvtrack::gnc
