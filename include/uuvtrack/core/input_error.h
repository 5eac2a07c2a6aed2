#pragma once
/// The one exception for bad configuration: the message names the file, the key (and line
/// where the parser knows it), the value found and what was expected.

#include <stdexcept>
#include <string>

namespace uuvtrack {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace uuvtrack
