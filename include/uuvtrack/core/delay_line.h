#pragma once
/// A fixed delay of k ticks: push(x) at tick j returns what was pushed at tick j - k. A ring
/// buffer sized once at construction: nothing allocates afterwards.

#include <stdexcept>
#include <vector>

namespace uuvtrack {

template <class T>
class DelayLine {
 public:
  /// `delay` ticks (>= 0); the first `delay` pushes return `initial`.
  DelayLine(int delay, const T& initial)
      : buffer_(static_cast<size_t>(delay > 0 ? delay : 0), initial) {
    if (delay < 0) throw std::invalid_argument("a delay is a whole number of periods >= 0");
  }
  /// Replaces what the next `delay()` pushes return.
  void fill(const T& value) {
    for (T& b : buffer_) b = value;
  }
  /// Stores x and returns the value of `delay()` pushes ago.
  T push(const T& x) {
    if (buffer_.empty()) return x;
    T out = buffer_[head_];
    buffer_[head_] = x;
    head_ = head_ + 1 == buffer_.size() ? 0 : head_ + 1;
    return out;
  }
  int delay() const { return static_cast<int>(buffer_.size()); }

 private:
  std::vector<T> buffer_;
  size_t head_ = 0;
};

}  // namespace uuvtrack
