#pragma once
// Part of the plugin SDK: one backend option's value read as the type its setting has.
// Every backend reads its options through this, so that a mistyped or out-of-range value
// gets the same message whichever backend it was meant for.

#include <dwmpc/solver/subsystem_solver.hpp>
#include <initializer_list>
#include <string>

namespace dwmpc {

/// The value of option `key` of backend `backend`; each accessor throws SolverError
/// "<backend> option '<key>': expected ..." when the value is not what it reads.
class OptionReader {
 public:
  OptionReader(std::string backend, std::string key, const SolverOption& value)
      : backend_(std::move(backend)), key_(std::move(key)), value_(value) {}

  /// A double, or an integer taken as one.
  double number() const {
    if (auto d = std::get_if<double>(&value_)) return *d;
    if (auto l = std::get_if<long>(&value_)) return static_cast<double>(*l);
    refuse("a number");
  }
  double positiveNumber() const {
    const double* d = std::get_if<double>(&value_);
    const long* l = std::get_if<long>(&value_);
    const double x = d ? *d : l ? static_cast<double>(*l) : 0.0;
    if (!(x > 0.0)) refuse("a positive number");
    return x;
  }
  long integer() const {
    if (auto l = std::get_if<long>(&value_)) return *l;
    refuse("an integer");
  }
  long integerAtLeast(long minimum) const {
    const long* l = std::get_if<long>(&value_);
    if (!l || *l < minimum) refuse("an integer >= " + std::to_string(minimum));
    return *l;
  }
  bool flag() const {
    if (auto b = std::get_if<bool>(&value_)) return *b;
    refuse("true or false");
  }
  std::string text() const {
    if (auto t = std::get_if<std::string>(&value_)) return *t;
    refuse("a string");
  }
  /// One of `allowed`; the message lists them and quotes what was given.
  std::string choice(std::initializer_list<const char*> allowed) const {
    const std::string given = text();
    std::string list;
    for (const char* a : allowed) {
      if (given == a) return given;
      list += (list.empty() ? "\"" : " or \"") + std::string(a) + "\"";
    }
    refuse(list + ", got \"" + given + "\"");
  }

 private:
  [[noreturn]] void refuse(const std::string& expected) const {
    throw SolverError(backend_ + " option '" + key_ + "': expected " + expected);
  }
  std::string backend_, key_;
  const SolverOption& value_;
};

}  // namespace dwmpc
