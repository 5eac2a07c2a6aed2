#include "uuvtrack/core/signal.h"

#include <fmt/format.h>

#include <muParser.h>
#include <algorithm>
#include <array>
#include <charconv>
#include <atomic>
#include <cstdint>
#include <memory>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace uuvtrack {

// Not in an anonymous namespace: Expression, declared in signal.h, holds it.
namespace signal_detail {

/// One muParser parser of one text (in the variable t when allowed), compiled once. A parser
/// keeps its variable t and its evaluation stack inside itself: it serves one thread at a time.
class CompiledExpression {
 public:
  CompiledExpression(const std::string& text, bool allow_t) {
    try {
      parser_.DefineConst("pi", std::numbers::pi);
      parser_.DefineConst("e", std::numbers::e);
      if (allow_t) parser_.DefineVar("t", &t_);
      parser_.SetExpr(text);
      parser_.Eval();  // forces the parse
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument(e.GetMsg());
    }
  }
  CompiledExpression(const CompiledExpression&) = delete;  // the parser points at this t_
  CompiledExpression& operator=(const CompiledExpression&) = delete;
  double eval(double time) {
    t_ = time;
    return parser_.Eval();
  }

 private:
  double t_ = 0;
  mu::Parser parser_;
};

}  // namespace signal_detail

using signal_detail::CompiledExpression;

namespace {

/// The value of a number written plainly ("40", "-2.0943951023931957", "1.2e-05"), or nullopt
/// for anything else (pi, 0.2*pi, +1, 1e999, a subnormal, text around it). The same value
/// muParser gives (it reads a number with the C library's correctly rounded conversion, as
/// from_chars does; a leading minus is exact), without building a parser: that costs about a
/// million instructions, and every number of a study run's scenario is read through here.
std::optional<double> plain_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  for (const char ch : text)
    if (!((ch >= '0' && ch <= '9') || ch == '-' || ch == '+' || ch == '.' || ch == 'e' ||
          ch == 'E'))
      return std::nullopt;
  double v = 0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  if (v != 0 && !std::isnormal(v)) return std::nullopt;  // muParser's own answer
  return v;
}

}  // namespace

/// A muParser expression in t. muParser compiles the text to bytecode once and Eval() reuses it,
/// but one parser cannot serve two threads at once (CompiledExpression). So the Expression holds
/// only its text (immutable once made, safe to share), and each thread evaluates through a
/// parser of its own, kept in a small per-thread cache: the parser that checked the text at load
/// time serves the loading thread (a study's worker loads the runs it simulates), another thread
/// compiles its own at its first use. Every parser of one text gives the same bits.
class Expression {
 public:
  explicit Expression(std::string text) : text_(std::move(text)) {
    // Parsed now, so that errors surface at load time.
    auto check = std::make_unique<CompiledExpression>(text_, true);
    (void)check->eval(0.0);
    keep_on_this_thread(std::move(check));
  }
  double operator()(double t) const { return compiled_on_this_thread().eval(t); }

 private:
  struct Slot {
    std::uint64_t id = 0;
    std::unique_ptr<CompiledExpression> compiled;
  };
  static constexpr std::size_t kSlots = 64;  // more than a scenario has (six DOFs, a few terms)
  /// The expressions a thread evaluates lately (a run has a few): found by their id, the oldest
  /// replaced when full. The id is never reused, unlike an address.
  struct Cache {
    std::array<Slot, kSlots> slots;
    std::size_t oldest = 0;         // the slot replaced next
    std::size_t last = kSlots - 1;  // the slot found last
  };
  static Cache& this_threads_cache() {
    thread_local Cache cache;
    return cache;
  }

  CompiledExpression& keep_on_this_thread(std::unique_ptr<CompiledExpression> compiled) const {
    Cache& c = this_threads_cache();
    Slot& slot = c.slots[c.oldest];
    slot.compiled = std::move(compiled);
    slot.id = id_;
    c.last = c.oldest;
    c.oldest = c.oldest + 1 == kSlots ? 0 : c.oldest + 1;
    return *slot.compiled;
  }

  CompiledExpression& compiled_on_this_thread() const {
    // A run evaluates its expressions in the same order at every step, the order in which they
    // came into the cache: the slot after the one found last is looked at first.
    Cache& c = this_threads_cache();
    const std::size_t after = c.last + 1 == kSlots ? 0 : c.last + 1;
    if (c.slots[after].id == id_) {
      c.last = after;
      return *c.slots[after].compiled;
    }
    for (std::size_t i = 0; i < kSlots; ++i)
      if (c.slots[i].id == id_) {
        c.last = i;
        return *c.slots[i].compiled;
      }
    return keep_on_this_thread(std::make_unique<CompiledExpression>(text_, true));
  }

  static std::uint64_t next_id() {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
  }

  const std::string text_;
  const std::uint64_t id_ = next_id();
};

double SignalTerm::operator()(double t) const {
  switch (kind) {
    case Kind::Constant:
      return a;
    case Kind::Cos:
    case Kind::Cos2: {
      double sin_wt = 0, cos_wt = 1;
      ::sincos(w * t, &sin_wt, &cos_wt);
      const double c = shifted_cos(*this, cos_wt, sin_wt);
      return kind == Kind::Cos ? a * c : a * c * c;
    }
    case Kind::Expression:
      return (*expression)(t);
  }
  return 0.0;
}

namespace {

/// "a*cos(w*t + phi)" from the user's own text, leaving out a zero phase.
std::string periodic_text(const std::string& fn, const std::string& a, const std::string& w,
                          const std::string& phi, double phi_value) {
  std::string arg = w + "*t";
  if (phi_value != 0.0) {
    if (!phi.empty() && phi.front() == '-')
      arg += " - " + phi.substr(1);
    else
      arg += " + " + phi;
  }
  return fmt::format("{}*{}({})", a, fn, arg);
}

}  // namespace

SignalTerm constant_term(double a, const std::string& a_text) {
  SignalTerm term;
  term.kind = SignalTerm::Kind::Constant;
  term.a = a;
  term.text = a_text;
  return term;
}

SignalTerm cos_term(double a, double w, double phi, const std::string& a_text,
                    const std::string& w_text, const std::string& phi_text) {
  SignalTerm term{SignalTerm::Kind::Cos, a, w, phi, std::cos(phi), std::sin(phi), nullptr, ""};
  term.text = periodic_text("cos", a_text, w_text, phi_text, phi);
  return term;
}

SignalTerm cos2_term(double a, double w, double phi, const std::string& a_text,
                     const std::string& w_text, const std::string& phi_text) {
  SignalTerm term{SignalTerm::Kind::Cos2, a, w, phi, std::cos(phi), std::sin(phi), nullptr, ""};
  term.text = periodic_text("cos^2", a_text, w_text, phi_text, phi);
  return term;
}

SignalTerm expression_term(const std::string& text) {
  SignalTerm term;
  term.kind = SignalTerm::Kind::Expression;
  term.expression = std::make_shared<const Expression>(text);
  term.text = text;
  return term;
}

double evaluate_constant(const std::string& text) {
  if (const std::optional<double> v = plain_number(text)) return *v;
  // A constant expression's value is a function of its text: a study's runs read the same few
  // ("0.2*pi", "-pi/3") run after run, each of which took a parser. Kept per thread (no lock),
  // forgotten all at once when many; a text muParser refuses is not kept (it throws each time).
  constexpr std::size_t kKept = 1024;
  thread_local std::unordered_map<std::string, double> known;
  if (const auto it = known.find(text); it != known.end()) return it->second;
  const double v = CompiledExpression(text, false).eval(0.0);  // one parser, not kept
  if (known.size() >= kKept) known.clear();
  known.emplace(text, v);
  return v;
}

double Signal::operator()(double t) const {
  double sum = 0.0;
  for (const SignalTerm& term : terms_) sum += term(t);
  return sum;
}

std::string Signal::describe() const {
  if (terms_.empty()) return "0";
  std::string out;
  for (const SignalTerm& term : terms_) {
    if (!out.empty()) out += " + ";
    out += term.text;
  }
  return out;
}

bool Signal::uses_expressions() const {
  for (const SignalTerm& term : terms_)
    if (term.kind == SignalTerm::Kind::Expression) return true;
  return false;
}

VectorSignal::VectorSignal(std::array<Signal, kMaxDofs> components) : c_(std::move(components)) {
  for (int i = 0; i < kMaxDofs; ++i)
    for (const SignalTerm& term : c_[static_cast<size_t>(i)].terms()) {
      std::size_t j = 0;
      if (term.kind == SignalTerm::Kind::Cos || term.kind == SignalTerm::Kind::Cos2) {
        j = static_cast<std::size_t>(std::find(w_.begin(), w_.end(), term.w) - w_.begin());
        if (j == w_.size()) w_.push_back(term.w);
      }
      SignalTerm flat = term;
      flat.text.clear();
      terms_.push_back({i, j, std::move(flat)});
    }
}

Vec6 VectorSignal::operator()(double t) const {
  // cos(w t) and sin(w t) of each distinct w once; past kHeld frequencies, once per term (the
  // same bits: sincos is a function).
  constexpr std::size_t kHeld = 16;
  double cos_wt[kHeld], sin_wt[kHeld];
  const std::size_t held = std::min(w_.size(), kHeld);
  for (std::size_t j = 0; j < held; ++j) ::sincos(w_[j] * t, &sin_wt[j], &cos_wt[j]);
  const auto phase_shifted = [&](const FlatTerm& k) {
    if (k.j < held) return shifted_cos(k.term, cos_wt[k.j], sin_wt[k.j]);
    double s = 0, c = 1;
    ::sincos(w_[k.j] * t, &s, &c);
    return shifted_cos(k.term, c, s);
  };
  Vec6 out = Vec6::Zero();
  for (const FlatTerm& k : terms_) {
    const SignalTerm& term = k.term;
    switch (term.kind) {
      case SignalTerm::Kind::Cos:
        out[k.dof] += term.a * phase_shifted(k);
        break;
      case SignalTerm::Kind::Cos2: {
        const double c = phase_shifted(k);
        out[k.dof] += term.a * c * c;
        break;
      }
      default:
        out[k.dof] += term(t);
    }
  }
  return out;
}

std::array<std::string, kMaxDofs> VectorSignal::describe() const {
  std::array<std::string, kMaxDofs> out;
  for (size_t i = 0; i < out.size(); ++i) out[i] = c_[i].describe();
  return out;
}

std::optional<NonFiniteSample> first_non_finite(const VectorSignal& s, double t0, double t1) {
  for (const double t : {t0, 0.5 * (t0 + t1), t1}) {
    const auto v = s(t);
    for (int i = 0; i < static_cast<int>(v.size()); ++i)
      if (!std::isfinite(v[i])) return NonFiniteSample{i, t, v[i]};
  }
  return std::nullopt;
}

std::string non_finite_text(const std::string& what, const VectorSignal& s,
                            const NonFiniteSample& f, std::string_view dof) {
  const std::string value = std::isnan(f.value) ? "nan" : fmt::format("{}", f.value);
  return fmt::format("the {}[{}] = {} is {} at t = {} s", what, dof, s[f.index].describe(), value,
                     f.t);
}

Vec6 Disturbance::operator()(double t) const {
  Vec6 d = delta(t);
  for (const StepWindow& step : steps)
    if (t >= step.start_s && t < step.end_s) d += step.value;
  return d;
}

}  // namespace uuvtrack
