#pragma once
// Configuration documents from Python dicts: the same tables the TOML files give, so that
// problems, splits and scenarios built in Python pass the loaders' checks and messages.
#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <string>

namespace dwmpc::python {

/// The dict as a TOML table: bool, int, float and str values, lists (and tuples, NumPy
/// arrays) of them, and dicts as tables. Raises TypeError naming the key for anything else.
toml::table tomlTable(const pybind11::dict& d, const std::string& where = "");

/// Where a document built from a dict says it comes from: "<dict>" in base_dir (default
/// the working directory), against which the paths it gives are resolved.
std::string dictDocumentName(const std::string& base_dir, const char* kind);

}  // namespace dwmpc::python
