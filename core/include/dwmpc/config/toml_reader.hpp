#pragma once
// Strict TOML reading: every value is checked for type and range, unknown keys are
// errors, and every message names the file and the key (dotted path).

#include <dwmpc/model/spatial.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace dwmpc {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A view of one TOML table with the file and the path that lead to it.
class TomlTable {
 public:
  /// table: a toml::table* (kept opaque so that this header does not need toml++).
  TomlTable(const void* table, std::string file, std::string path);
  const std::string& file() const { return file_; }
  bool has(const std::string& key) const;
  /// Throws naming the first key not in `allowed`.
  void allowOnly(const std::vector<std::string>& allowed) const;
  TomlTable table(const std::string& key) const;  // empty view when absent
  bool isTable(const std::string& key) const;
  std::vector<std::string> keys() const;  // sorted
  double number(const std::string& key, double fallback, double min = -1e300, double max = 1e300) const;
  long integer(const std::string& key, long fallback, long min, long max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string requiredString(const std::string& key) const;
  /// Required; every entry finite and in [min, max].
  std::vector<double> numbers(const std::string& key, std::size_t expected_size = 0, double min = -1e300,
                              double max = 1e300) const;
  std::vector<std::string> strings(const std::string& key) const;  // required
  Vec3 vec3(const std::string& key, const Vec3& fallback, double min = -1e300, double max = 1e300) const;
  /// "file: key" for messages.
  std::string where(const std::string& key) const;
  const void* raw() const { return table_; }

 private:
  const void* table_;
  std::string file_, path_;
};

}  // namespace dwmpc
