#pragma once
/// Progress lines for long runs: shown on a terminal (stderr), silent otherwise.

#include <chrono>
#include <string>

namespace uuvtrack::cli {

class Progress {
 public:
  Progress();
  /// "[label] starting..." (overwritten in place by done()).
  void start(const std::string& label);
  /// "[label] ok in 0.041 s (elapsed 1.2 s)".
  void done(const std::string& label, const std::string& outcome, double seconds);
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace uuvtrack::cli
