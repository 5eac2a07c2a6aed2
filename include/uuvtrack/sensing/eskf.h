#pragma once
/// An error-state Kalman filter for inertial navigation (docs/navigation.md): the IMU drives a
/// nominal state (NED position p and velocity v, attitude quaternion q from body to NED,
/// accelerometer and gyro biases b_a, b_g); a 15-state error dx = [dp, dv, dtheta, db_a, db_g]
/// with covariance P is corrected by DVL, depth, compass and USBL measurements and folded back
/// into the nominal state after each correction. The attitude error is a small rotation in the
/// body frame: R_true = R (I + S(dtheta)).
///
/// The aiding sensors' biases as states (BasicEskf<20>, AidingBiasEskf): five more error
/// states [db_dvl (3, m/s, body), db_depth (m), db_compass (rad)], random walks
/// (db' = n_b) that the measurements see as y = h(x) + b. Which of them the filter estimates
/// is EskfParams' choice; one not chosen keeps a zero variance and walk, so that it stays at
/// zero and changes nothing. BasicEskf<15> (Eskf) has no such states.
///
/// Error dynamics between IMU samples (f, w the bias-corrected readings, held over dt):
///     dp' = dv,  dv' = -R S(f) dtheta - R db_a - R n_a,  dtheta' = -S(w) dtheta - db_g - n_g,
///     db_a' = n_ba, db_g' = n_bg;
/// discretized as Phi = I + F dt + (F dt)^2 / 2, Q_d = diag(0, s_a^2 dt^2, s_g^2 dt^2,
/// w_a^2 dt, w_g^2 dt) with s the IMU's per-sample noise and w its bias walks.
///
/// Delayed measurements: buffer and replay. The filter keeps, for every IMU step of the last
/// `history_s` seconds, the state and covariance before that step's corrections, the IMU
/// sample and the corrections applied. A measurement valid at an earlier time is inserted at
/// the step it belongs to (the last one at or before its time), and the filter is replayed
/// from there to now. A measurement older than the history is dropped (counted).
///
/// Outliers: a measurement whose innovation's NIS = nu^T S^-1 nu exceeds the chi-square
/// quantile of `gate_probability` for its dimension is rejected (not applied; counted).
/// Decisions are taken once, when a measurement is first processed, and kept in replays.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "uuvtrack/core/types.h"
#include "uuvtrack/sensing/navigation_sensors.h"

namespace uuvtrack {

inline constexpr int kErrorStates = 15;
/// With the aiding sensors' biases: DVL 3, depth 1, compass 1.
inline constexpr int kAidingBiasErrorStates = 20;
using Mat15 = Eigen::Matrix<double, kErrorStates, kErrorStates>;
using Vec15 = Eigen::Matrix<double, kErrorStates, 1>;
/// A measurement of up to three components, without allocation.
using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
using MeasurementJacobian = Eigen::Matrix<double, Eigen::Dynamic, kErrorStates, 0, 3, kErrorStates>;

/// The error-state blocks' first indices (the last three only in BasicEskf<20>).
enum ErrorBlock : int {
  kDp = 0, kDv = 3, kDtheta = 6, kDba = 9, kDbg = 12, kDbDvl = 15, kDbDepth = 18,
  kDbCompass = 19
};


/// The log's names of the error states' variances (the covariance diagonal), in error-state
/// order: position NED m^2, velocity NED (m/s)^2, attitude rad^2, accelerometer bias
/// (m/s^2)^2, gyro bias (rad/s)^2.
inline constexpr std::array<std::string_view, kErrorStates> kVarianceNames{
    "var_pn",  "var_pe",  "var_pd",  "var_vn",  "var_ve",  "var_vd",  "var_ax",  "var_ay",
    "var_az",  "var_bax", "var_bay", "var_baz", "var_bgx", "var_bgy", "var_bgz"};
/// The log's innovation components, one per aiding measurement component: DVL u v w (m/s),
/// depth (m), compass (rad), USBL n e d (m).
inline constexpr int kLoggedInnovations = 8;
inline constexpr std::array<std::string_view, kLoggedInnovations> kInnovationNames{
    "inn_dvl_u", "inn_dvl_v",  "inn_dvl_w",  "inn_depth",
    "inn_compass", "inn_usbl_n", "inn_usbl_e", "inn_usbl_d"};

struct NominalState {
  Vec3 p = Vec3::Zero();  ///< NED position, m
  Vec3 v = Vec3::Zero();  ///< NED velocity, m/s
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< body to NED
  Vec3 b_a = Vec3::Zero();  ///< accelerometer bias, m/s^2
  Vec3 b_g = Vec3::Zero();  ///< gyro bias, rad/s
  AidingBiases aiding;      ///< estimated by BasicEskf<20> only (else zero)

  /// The state with the error dx folded in (p + dp, ..., q (x) exp(dtheta)); N = 20 also
  /// folds in the aiding biases.
  template <class Derived>
  NominalState plus(const Eigen::MatrixBase<Derived>& dx) const {
    constexpr int n = Derived::RowsAtCompileTime;
    static_assert(n == kErrorStates || n == kAidingBiasErrorStates);
    return folded<n>(dx.eval());
  }
  template <int N>
  NominalState folded(const Eigen::Matrix<double, N, 1>& dx) const;
};

struct EskfParams {
  // The IMU model (normally the IMU's own parameters).
  double accel_noise = 0.01;      ///< per sample, m/s^2
  double gyro_noise = 0.001;      ///< per sample, rad/s
  double accel_bias_walk = 1e-4;  ///< m/s^2/sqrt(s)
  double gyro_bias_walk = 1e-5;   ///< rad/s/sqrt(s)
  double gravity = 9.81;          ///< m/s^2
  // The aiding sensors' noise as the filter assumes it.
  double dvl_noise = 0.01;            ///< m/s
  double depth_noise = 0.01;          ///< m
  double compass_noise = 0.01;        ///< rad
  double usbl_noise = 0.1;            ///< m at zero range
  double usbl_noise_per_metre = 0;    ///< m/m of slant range
  Vec3 usbl_transceiver = Vec3::Zero();  ///< NED, m
  // The initial uncertainty (one standard deviation).
  double initial_position_sigma = 1;      ///< m
  double initial_velocity_sigma = 0.1;    ///< m/s
  double initial_attitude_sigma = 0.05;   ///< rad
  double initial_accel_bias_sigma = 0.05; ///< m/s^2
  double initial_gyro_bias_sigma = 0.005; ///< rad/s
  double gate_probability = 0.999;  ///< chi-square gate; 1 gates nothing
  double history_s = 2;             ///< how far back a delayed measurement may be replayed, s
  double imu_rate_hz = 100;         ///< sizes the history
  // The aiding sensors' biases as states (BasicEskf<20> only): which, their walks and their
  // initial uncertainty (one standard deviation).
  bool estimate_dvl_bias = false, estimate_depth_bias = false, estimate_compass_bias = false;
  double dvl_bias_walk = 0;      ///< m/s/sqrt(s)
  double depth_bias_walk = 0;    ///< m/sqrt(s)
  double compass_bias_walk = 0;  ///< rad/sqrt(s)
  double initial_dvl_bias_sigma = 0.05;      ///< m/s
  double initial_depth_bias_sigma = 0.1;     ///< m
  double initial_compass_bias_sigma = 0.05;  ///< rad

  bool estimates_aiding_biases() const {
    return estimate_dvl_bias || estimate_depth_bias || estimate_compass_bias;
  }
};

/// Which aiding sensors' biases a filter estimates.
struct AidingBiasChoice {
  bool dvl = false, depth = false, compass = false;
};

/// The filter's parameters matching these sensors (noise, walks, rates, transceiver). An
/// aiding bias in `estimated` becomes a state with the sensor's own walk; any other one's
/// constant part widens that sensor's assumed noise (docs/navigation.md).
EskfParams eskf_params_matching(const NavigationSensorParams& sensors,
                                const AidingBiasChoice& estimated = {});

/// The chi-square quantile of probability `probability` for `dof` = 1, 2 or 3 degrees of
/// freedom (bisection on the closed-form distribution functions).
double chi_square_quantile(double probability, int dof);

/// What one kind of measurement did over a run.
struct AidingStatistics {
  long received = 0, rejected = 0, too_late = 0;
  double nis_sum = 0;  ///< over the accepted ones
  int dimension = 0;
  MeasurementVector last_innovation;  ///< the latest innovation, accepted or not
};

/// What the filter did with one aiding measurement when it first processed it.
struct MeasurementOutcome {
  enum class Decision { Accepted, Rejected, TooLate };
  Decision decision = Decision::TooLate;
  MeasurementVector innovation;  ///< y - h(x) at its step (empty when too late)
  double nis = 0;                ///< nu^T S^-1 nu (NaN when too late)
};

/// N = 15 (Eskf) or 20 (AidingBiasEskf, with the aiding sensors' biases).
template <int N>
class BasicEskf {
 public:
  static_assert(N == kErrorStates || N == kAidingBiasErrorStates);
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, N, 0, 3, N>;

  /// Throws std::invalid_argument on a non-finite or negative parameter, or (N = 15) when
  /// the parameters ask for an aiding bias to be estimated.
  BasicEskf(const EskfParams& params, const NominalState& initial);

  /// Starts a filter step at the IMU sample's time: propagates from the previous sample to it
  /// (with the previous sample held), then keeps the new sample for the next step.
  void propagate_to(const ImuSample& imu);
  /// Processes an aiding measurement (at once, or by replay when it is older than now) and
  /// says what became of it: accepted, rejected by the gate, or too late (older than the
  /// history, before the first IMU sample, or not finite).
  MeasurementOutcome correct(const AidingMeasurement& m);

  const NominalState& state() const { return x_; }
  const Mat& covariance() const { return P_; }
  const EskfParams& params() const { return p_; }
  double time() const { return t_; }
  /// eta_hat = [p; ZYX Euler angles of q] and nu_hat = [R^T v; w - b_g] (the latest IMU
  /// rate, bias corrected).
  Vec6 eta() const;
  Vec6 nu() const;
  /// The error dx of this estimate against a true position, NED velocity and attitude (the
  /// first nine components; the bias errors against the true biases given; N = 20: the
  /// aiding biases' against `aiding`).
  Vec error_to(const Vec3& p, const Vec3& v, const Mat3& R, const Vec3& b_a, const Vec3& b_g,
               const AidingBiases& aiding = {}) const;
  /// NEES of the first `dimension` error components (9: position, velocity, attitude; 15: all).
  double nees(const Vec& error, int dimension) const;
  /// NEES of the estimated error states: the first 15 and the aiding biases chosen.
  double nees_estimated(const Vec& error) const;
  /// How many error states are estimated (15 plus the aiding biases' components chosen).
  int estimated_dimension() const { return estimated_count_; }

  const AidingStatistics& statistics(AidingMeasurement::Kind kind) const {
    return stats_[static_cast<size_t>(kind)];
  }

  /// The measurement model h(x) and its Jacobian H = dh/ddx at x (for a USBL fix the
  /// noise depends on the measured value `y`); public for the tests.
  MeasurementVector predict(const NominalState& x, AidingMeasurement::Kind kind) const;
  Jacobian jacobian(const NominalState& x, AidingMeasurement::Kind kind) const;
  /// The error-state transition over dt with the bias-corrected IMU readings f, w.
  Mat transition(const NominalState& x, const Vec3& f, const Vec3& w, double dt) const;
  /// The nominal state after dt with raw IMU readings held over dt.
  NominalState propagate_nominal(const NominalState& x, const ImuSample& imu, double dt) const;

 private:
  struct Correction {
    AidingMeasurement m;
    bool accepted = false;
  };
  struct Step {
    double t = 0;
    NominalState x_before;  ///< before this step's corrections
    Mat P_before;
    ImuSample imu;  ///< the sample that propagates from this step to the next
    std::array<Correction, 8> corrections;
    int count = 0;
  };

  void predict_covariance(const NominalState& x, const ImuSample& imu, double dt);
  /// Applies one correction; with `decide`, gates it first and records the decision.
  void apply(Correction& c, bool decide);
  MeasurementOutcome decided_;  ///< the decision of the latest apply(c, true)
  Step& step_at(size_t age);  ///< age 0: the current step
  void push_step();

  EskfParams p_;
  double gate_[4] = {0, 0, 0, 0};  ///< chi-square thresholds for dimensions 1..3
  NominalState x_;
  Mat P_;
  std::array<int, N> estimated_{};  ///< the estimated error states' indices, first count_
  int estimated_count_ = 0;
  double t_ = 0;
  bool started_ = false;
  ImuSample last_imu_;
  std::vector<Step> history_;  ///< a ring, sized once
  size_t head_ = 0, filled_ = 0;
  std::array<AidingStatistics, 4> stats_;
};

/// The 15-state filter: navigation and IMU biases.
using Eskf = BasicEskf<kErrorStates>;
/// The filter with the aiding sensors' biases as states.
using AidingBiasEskf = BasicEskf<kAidingBiasErrorStates>;

extern template class BasicEskf<kErrorStates>;
extern template class BasicEskf<kAidingBiasErrorStates>;

}  // namespace uuvtrack
