#pragma once
// The parts of the Python module orbifold._orbifold, one per topic (module.cpp calls them in
// order). Shared helpers: numpy arguments and results (arrays.h), JSON <-> Python (json_convert.h).
#include <pybind11/pybind11.h>

namespace orbpy {

void bind_errors(pybind11::module_& m);       ///< errors.cpp: exception classes and the translator
void bind_mesh(pybind11::module_& m);         ///< mesh_bindings.cpp: read_mesh, write_mesh, generate
void bind_groups(pybind11::module_& m);       ///< group_bindings.cpp: groups, group
void bind_embed(pybind11::module_& m);        ///< embed_bindings.cpp: embed, Solver, Result, options
void bind_analysis(pybind11::module_& m);     ///< analysis_bindings.cpp: measure
void bind_experiments(pybind11::module_& m);  ///< experiment_bindings.cpp: run_experiment

}  // namespace orbpy

#include "orbifold/groups/group.h"

namespace orbpy {

/// A group argument: a name (Conway, IUC or paper type, as find_group) or a dict in the group JSON
/// format (groups/data/README.md; parsed and verified like a --group-file). Throws
/// orb::InputError (unknown name) / orb::ConfigError (bad or invalid group JSON).
orb::WallpaperGroup group_arg(pybind11::handle g);

}  // namespace orbpy

#include "orbifold/embeddings/embed.h"

namespace orbpy {

/// Keyword options -> EmbedOptions through the run-option table (embed_bindings.cpp): JSON keys,
/// None = default, "a.b" = {"a": {"b": ...}}. Throws orb::ConfigError naming the key (unknown key,
/// bad value) or "options: <why>" when the options are not valid together.
orb::EmbedOptions embed_options_from(const pybind11::dict& kw);

}  // namespace orbpy
