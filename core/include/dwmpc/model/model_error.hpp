#pragma once
#include <stdexcept>
#include <string>

namespace dwmpc {

/// Raised for bad model input. The message always names the file (or model) and the
/// element that is wrong, and what was expected.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dwmpc
