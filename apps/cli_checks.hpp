#pragma once
// Option checks for the command line that say what was expected, with the ranges the
// configuration files use (CLI11's own number checks let nan through and print 1.797e308).

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace dwmpc::app {

/// A finite number in [min, max]; `what` names the unit or meaning in the message.
inline CLI::Validator finiteIn(double min, double max, const std::string& what = "") {
  const std::string range = "a finite number in [" + CLI::detail::to_string(min) + ", " +
                            CLI::detail::to_string(max) + "]" + (what.empty() ? "" : " " + what);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < min || v > max)
          return "'" + text + "': expected " + range;
        return "";
      },
      range);
}

/// An integer in [min, max].
inline CLI::Validator integerIn(long min, long max) {
  const std::string range = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        long v = 0;
        if (!CLI::detail::lexical_cast(text, v) || v < min || v > max)
          return "'" + text + "': expected " + range;
        return "";
      },
      range);
}

}  // namespace dwmpc::app
