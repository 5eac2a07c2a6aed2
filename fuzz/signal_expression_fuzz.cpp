// Fuzz target: the signal-expression parser (muParser behind expression_term and
// evaluate_constant) on arbitrary text; a term, a number or std::invalid_argument is the only
// acceptable outcome. An accepted expression is evaluated at a few times.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "uuvtrack/core/signal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const uuvtrack::SignalTerm term = uuvtrack::expression_term(text);
    for (const double t : {0.0, 0.5, 30.0, 1e6}) (void)term(t);
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)uuvtrack::evaluate_constant(text);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
