#include "json_convert.h"
#include <cmath>
#include "orbifold/core/errors.h"

namespace py = pybind11;
using nlohmann::json;

namespace orbpy {

py::object to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer: return py::int_(j.get<long long>());
    case json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case json::value_t::number_float: {
      const double x = j.get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    case json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return std::move(l);
    }
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: return py::none();  // binary, discarded: never produced by orbifold
  }
}

json from_python(py::handle obj, const std::string& path) {
  if (obj.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::float_>(obj)) return obj.cast<double>();
  if (py::isinstance<py::int_>(obj)) return obj.cast<long long>();
  if (py::isinstance<py::dict>(obj)) {
    json o = json::object();
    for (auto kv : py::reinterpret_borrow<py::dict>(obj)) {
      if (!py::isinstance<py::str>(kv.first))
        throw orb::InputError(path + ": keys must be strings, found " + std::string(py::repr(kv.first)));
      const std::string k = kv.first.cast<std::string>();
      o[k] = from_python(kv.second, path.empty() ? k : path + "." + k);
    }
    return o;
  }
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    json a = json::array();
    size_t i = 0;
    for (auto e : py::reinterpret_borrow<py::sequence>(obj)) a.push_back(from_python(e, path + "[" + std::to_string(i++) + "]"));
    return a;
  }
  if (py::hasattr(obj, "tolist") && py::hasattr(obj, "dtype")) return from_python(obj.attr("tolist")(), path);  // numpy
  if (PyIndex_Check(obj.ptr())) return py::int_(py::reinterpret_borrow<py::object>(obj)).cast<long long>();
  if (PyFloat_Check(obj.ptr()) || py::hasattr(obj, "__float__")) return py::float_(py::reinterpret_borrow<py::object>(obj)).cast<double>();
  throw orb::InputError(path + ": cannot be given as JSON: " +
                        std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
}

}  // namespace orbpy
