#pragma once
/// Known functions of time: the reference input tau_d(t) and the disturbance delta(t).
/// A signal is a sum of terms from a small vocabulary (evaluated natively, no allocation)
/// or of user-written expressions in t (muParser; general but slower).

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

class Expression;  // a muParser expression in the variable t; immutable, safe to share between threads

/// One term of a signal.
struct SignalTerm {
  enum class Kind { Constant, Cos, Cos2, Expression };
  Kind kind = Kind::Constant;
  double a = 0;                                  ///< amplitude (unit of the signal)
  double w = 0;                                  ///< angular frequency, rad/s
  double phi = 0;                                ///< phase, rad
  double cos_phi = 1, sin_phi = 0;               ///< cos(phi), sin(phi) (cos_term, cos2_term)
  std::shared_ptr<const Expression> expression;  ///< Kind::Expression only
  std::string text;  ///< as the user wrote it, for reports: "0.3*cos(0.2*pi*t - pi/3)"

  double operator()(double t) const;
};

/// cos(w t + phi) of a periodic term from cos(w t) and sin(w t): every periodic term is
/// evaluated through this, so that cos(w t) and sin(w t) computed once for all phases (a
/// study varying them, disturbance_oscillators.h) give the same bits. Exact for phi = 0.
inline double shifted_cos(const SignalTerm& term, double cos_wt, double sin_wt) {
  return cos_wt * term.cos_phi - sin_wt * term.sin_phi;
}

/// a, a cos(w t + phi), a cos^2(w t + phi). The strings are the user's text for a, w and phi.
SignalTerm constant_term(double a, const std::string& a_text);
SignalTerm cos_term(double a, double w, double phi, const std::string& a_text,
                    const std::string& w_text, const std::string& phi_text);
SignalTerm cos2_term(double a, double w, double phi, const std::string& a_text,
                     const std::string& w_text, const std::string& phi_text);
/// A muParser expression in t (constants pi and e known). Throws std::invalid_argument with
/// muParser's message when it does not parse.
SignalTerm expression_term(const std::string& text);

/// Evaluates a constant expression such as "0.2*pi" or "-pi/3" once (no t allowed).
/// Throws std::invalid_argument with the reason.
double evaluate_constant(const std::string& text);

/// A scalar signal: the sum of its terms (zero when empty), added in their order.
class Signal {
 public:
  Signal() = default;
  explicit Signal(std::vector<SignalTerm> terms) : terms_(std::move(terms)) {}
  double operator()(double t) const;
  /// Human-readable form, e.g. "50" or "30*cos^2(0.1*pi*t)".
  std::string describe() const;
  const std::vector<SignalTerm>& terms() const { return terms_; }
  bool uses_expressions() const;

 private:
  std::vector<SignalTerm> terms_;
};

/// One signal per DOF.
class VectorSignal {
 public:
  VectorSignal() = default;
  explicit VectorSignal(std::array<Signal, kMaxDofs> components);
  /// Each component's sum, its terms added in their order. cos(w t) and sin(w t) are computed
  /// once for each distinct frequency w (the paper's tau_d has four cos^2(0.1 pi t)).
  Vec6 operator()(double t) const;
  const Signal& operator[](int i) const { return c_[static_cast<size_t>(i)]; }
  std::array<std::string, kMaxDofs> describe() const;

 private:
  /// A term as operator() reads it: its DOF and, for a periodic term, its frequency's index
  /// in w_ (the term's text left out).
  struct FlatTerm {
    int dof;
    std::size_t j;
    SignalTerm term;
  };
  std::array<Signal, kMaxDofs> c_;
  std::vector<double> w_;        ///< the periodic terms' distinct frequencies, first seen first
  std::vector<FlatTerm> terms_;  ///< every component's terms, DOF by DOF
};

/// A component of a vector signal that is not finite at some time.
struct NonFiniteSample {
  int index = 0;  ///< the component (DOF)
  double t = 0;   ///< when, s
  double value = 0;
};

/// The first component of `s` that is non-finite at t0, (t0 + t1) / 2 or t1 (the times at
/// which an RK4 step from t0 to t1 evaluates it), or nullopt. For telling, once a run has
/// diverged, whether a signal (e.g. the expression sqrt(t - 30)) and not the state did it.
std::optional<NonFiniteSample> first_non_finite(const VectorSignal& s, double t0, double t1);

/// "the <what> <symbol>[<dof>] = <its text> is <value> at t = <t> s", e.g. "the reference
/// input tau_d[theta] = sqrt(t-30) is nan at t = 29.9995 s".
std::string non_finite_text(const std::string& what, const VectorSignal& s,
                            const NonFiniteSample& f, std::string_view dof);

/// A step added to delta on start <= t < end (the paper's condition 2).
struct StepWindow {
  double start_s = 0;
  double end_s = 0;
  Vec6 value = Vec6::Zero();  ///< m/s^2 (x, y, z), rad/s^2 (phi, theta, psi)
};

/// The disturbance delta(t) of Eq. 5: an inertial-frame acceleration.
struct Disturbance {
  VectorSignal delta;
  std::vector<StepWindow> steps;

  Vec6 operator()(double t) const;
};

}  // namespace uuvtrack
