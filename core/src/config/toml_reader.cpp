#include <dwmpc/config/toml_file.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/util/input_file.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>

namespace dwmpc {

namespace {
const toml::table* tbl(const void* p) { return static_cast<const toml::table*>(p); }
}  // namespace

toml::table parseTomlFile(const std::string& path) {
  // Configuration files are small; a larger one is no configuration.
  if (const std::string problem = inputFileProblem(path, "TOML", 16u << 20); !problem.empty())
    throw ConfigError(problem);
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw ConfigError(path + ":" + std::to_string(src.begin.line) + ":" + std::to_string(src.begin.column) +
                      ": " + std::string(e.description()));
  } catch (const std::exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

std::string pathBeside(const std::string& file, const std::string& relative) {
  return (std::filesystem::path(file).parent_path() / relative).lexically_normal().string();
}

TomlTable::TomlTable(const void* table, std::string file, std::string path)
    : table_(table), file_(std::move(file)), path_(std::move(path)) {}

std::string TomlTable::where(const std::string& key) const {
  return file_ + ": " + (path_.empty() ? key : path_ + "." + key);
}

bool TomlTable::has(const std::string& key) const { return table_ && tbl(table_)->contains(key); }

void TomlTable::allowOnly(const std::vector<std::string>& allowed) const {
  if (!table_) return;
  for (const auto& [k, v] : *tbl(table_)) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& a : allowed) ok |= a == key;
    if (!ok)
      throw ConfigError(
          where(key) + ": unknown key (expected one of: " + closestNames(key, allowed, allowed.size()) + ")");
  }
}

TomlTable TomlTable::table(const std::string& key) const {
  if (!has(key)) return TomlTable(nullptr, file_, path_.empty() ? key : path_ + "." + key);
  const toml::table* t = (*tbl(table_))[key].as_table();
  if (!t) throw ConfigError(where(key) + ": expected a table");
  return TomlTable(t, file_, path_.empty() ? key : path_ + "." + key);
}

bool TomlTable::isTable(const std::string& key) const { return has(key) && (*tbl(table_))[key].is_table(); }

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> out;
  if (table_)
    for (const auto& [k, v] : *tbl(table_)) out.emplace_back(k.str());
  return out;
}

double TomlTable::number(const std::string& key, double fallback, double min, double max) const {
  if (!has(key)) return fallback;
  const auto node = (*tbl(table_))[key];
  double v;
  if (auto d = node.value_exact<double>())
    v = *d;
  else if (auto i = node.value_exact<int64_t>())
    v = static_cast<double>(*i);
  else
    throw ConfigError(where(key) + ": expected a number");
  if (!(v >= min && v <= max))
    throw ConfigError(where(key) + ": " + std::to_string(v) + " is out of range [" + std::to_string(min) +
                      ", " + std::to_string(max) + "]");
  return v;
}

long TomlTable::integer(const std::string& key, long fallback, long min, long max) const {
  if (!has(key)) return fallback;
  const auto v = (*tbl(table_))[key].value_exact<int64_t>();
  if (!v) throw ConfigError(where(key) + ": expected an integer");
  if (*v < min || *v > max)
    throw ConfigError(where(key) + ": " + std::to_string(*v) + " is out of range [" + std::to_string(min) +
                      ", " + std::to_string(max) + "]");
  return static_cast<long>(*v);
}

bool TomlTable::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto v = (*tbl(table_))[key].value_exact<bool>();
  if (!v) throw ConfigError(where(key) + ": expected true or false");
  return *v;
}

std::string TomlTable::string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const auto v = (*tbl(table_))[key].value_exact<std::string>();
  if (!v) throw ConfigError(where(key) + ": expected a string");
  return *v;
}

std::string TomlTable::requiredString(const std::string& key) const {
  if (!has(key)) throw ConfigError(where(key) + ": missing (expected a string)");
  return string(key, "");
}

std::vector<double> TomlTable::numbers(const std::string& key, std::size_t expected_size, double min,
                                       double max) const {
  if (!has(key)) throw ConfigError(where(key) + ": missing (expected an array of numbers)");
  const toml::array* a = (*tbl(table_))[key].as_array();
  if (!a) throw ConfigError(where(key) + ": expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    if (auto d = e.value_exact<double>())
      out.push_back(*d);
    else if (auto i = e.value_exact<int64_t>())
      out.push_back(static_cast<double>(*i));
    else
      throw ConfigError(where(key) + ": expected an array of numbers");
  }
  if (expected_size && out.size() != expected_size)
    throw ConfigError(where(key) + ": expected " + std::to_string(expected_size) + " numbers, got " +
                      std::to_string(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!(out[i] >= min && out[i] <= max))
      throw ConfigError(where(key) + "[" + std::to_string(i) + "]: " + std::to_string(out[i]) +
                        " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return out;
}

std::vector<std::string> TomlTable::strings(const std::string& key) const {
  if (!has(key)) throw ConfigError(where(key) + ": missing (expected an array of strings)");
  const toml::array* a = (*tbl(table_))[key].as_array();
  if (!a) throw ConfigError(where(key) + ": expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *a) {
    auto s = e.value_exact<std::string>();
    if (!s) throw ConfigError(where(key) + ": expected an array of strings");
    out.push_back(*s);
  }
  return out;
}

Vec3 TomlTable::vec3(const std::string& key, const Vec3& fallback, double min, double max) const {
  if (!has(key)) return fallback;
  const auto v = numbers(key, 3, min, max);
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace dwmpc
