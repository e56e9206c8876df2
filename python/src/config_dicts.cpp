#include "config_dicts.hpp"

#include <filesystem>

namespace py = pybind11;

namespace dwmpc::python {

namespace {

std::string typeName(const py::handle& value) { return py::str(value.get_type().attr("__name__")); }

toml::array tomlArray(const py::sequence& list, const std::string& where);

/// One value; `where` names it ("robot.urdf", "weights.posture[3]").
template <class Put>
void insertValue(const py::handle& value, const std::string& where, const Put& put) {
  if (py::isinstance<py::bool_>(value)) {
    put(value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    try {
      put(value.cast<int64_t>());
    } catch (const py::cast_error&) {
      throw py::value_error(where + ": " + std::string(py::str(value)) + " does not fit in a 64-bit integer");
    }
  } else if (py::isinstance<py::float_>(value)) {
    put(value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    put(value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    put(tomlTable(value.cast<py::dict>(), where));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    put(tomlArray(value.cast<py::sequence>(), where));
  } else if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {  // NumPy arrays and scalars
    insertValue(value.attr("tolist")(), where, put);
  } else {
    throw py::type_error(where + ": expected a bool, int, float, str, list or dict, got " + typeName(value));
  }
}

toml::array tomlArray(const py::sequence& list, const std::string& where) {
  toml::array out;
  for (std::size_t i = 0; i < list.size(); ++i)
    insertValue(list[i], where + "[" + std::to_string(i) + "]",
                [&](auto&& n) { out.push_back(std::forward<decltype(n)>(n)); });
  return out;
}

}  // namespace

toml::table tomlTable(const py::dict& d, const std::string& where) {
  toml::table out;
  for (const auto& [key, value] : d) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error((where.empty() ? "" : where + ": ") + "keys must be str, got " + typeName(key));
    const std::string name = key.cast<std::string>();
    const std::string path = where.empty() ? name : where + "." + name;
    insertValue(value, path, [&](auto&& n) { out.insert_or_assign(name, std::forward<decltype(n)>(n)); });
  }
  return out;
}

std::string dictDocumentName(const std::string& base_dir, const char* kind) {
  const std::filesystem::path dir =
      base_dir.empty() ? std::filesystem::current_path() : std::filesystem::path(base_dir);
  return (std::filesystem::absolute(dir) / (std::string("<") + kind + " dict>")).string();
}

}  // namespace dwmpc::python
