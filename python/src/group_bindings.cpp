// The wallpaper groups as dicts in the group JSON format (groups/group_json.h).
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/verify.h"

namespace py = pybind11;

namespace orbpy {

orb::WallpaperGroup group_arg(py::handle g) {
  if (py::isinstance<py::str>(g)) return orb::find_group(g.cast<std::string>());
  if (py::isinstance<py::dict>(g)) {
    orb::WallpaperGroup group = orb::group_from_json(from_python(g, "group"), "group");
    orb::require_valid(group);
    return group;
  }
  throw orb::InputError("group: expected a group name (e.g. \"442\", \"p4\") or a group dict, found " +
                        std::string(py::str(py::type::handle_of(g).attr("__name__"))));
}

void bind_groups(py::module_& m) {
  m.def(
      "groups",
      [] {
        py::list l;
        for (const auto& g : orb::builtin_groups()) l.append(to_python(orb::group_to_json(g)));
        return l;
      },
      R"(groups() -> list of dict

The 17 built-in wallpaper groups in table order, each as a dict in the group JSON format
(the same as `orbifold groups --json`: names, topology, roles, tiles, cut, shape fix).)");
  m.def(
      "group", [](py::handle name) { return to_python(orb::group_to_json(group_arg(name))); }, py::arg("name"),
      R"(group(name) -> dict

One group by Conway symbol ("442", "*442"), IUC name ("p4") or paper type ("type1"), as a dict
in the group JSON format. A dict is parsed and verified and returned as read back.
Raises InputError listing the valid names.)");
}

}  // namespace orbpy
