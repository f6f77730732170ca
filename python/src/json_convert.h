#pragma once
// JSON (nlohmann) <-> Python objects: dict, list, str, int, float, bool, None. Non-finite numbers
// become None, as in the JSON files orbifold writes (summary.json), so a dict from here equals the
// file read back with json.load.
#include <string>
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace orbpy {

pybind11::object to_python(const nlohmann::json& j);
/// dict/list/tuple/str/int/float/bool/None, numpy scalars and arrays (via tolist()). Throws
/// orb::InputError "<path>: cannot be given as JSON: <type>" for anything else.
nlohmann::json from_python(pybind11::handle obj, const std::string& path);

}  // namespace orbpy
