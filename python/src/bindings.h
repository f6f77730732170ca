#pragma once
// The parts of the Python module orbifold._orbifold, one per topic (module.cpp calls them in
// order). Shared helpers: numpy arguments and results (arrays.h), JSON <-> Python (json_convert.h).
#include <pybind11/pybind11.h>

namespace orbpy {

void bind_errors(pybind11::module_& m);       ///< errors.cpp: exception classes and the translator
void bind_mesh(pybind11::module_& m);         ///< mesh_bindings.cpp: read_mesh, write_mesh, generate
void bind_groups(pybind11::module_& m);       ///< group_bindings.cpp: groups, group
void bind_embed(pybind11::module_& m);        ///< embed_bindings.cpp: embed, Solver, Result, options
void bind_analysis(pybind11::module_& m);     ///< analysis_bindings.cpp: measure, surface_map
void bind_applications(pybind11::module_& m); ///< application_bindings.cpp: compare, quads, pattern
void bind_render(pybind11::module_& m);       ///< render_bindings.cpp: render, project_to_pixels, draw_tile
void bind_experiments(pybind11::module_& m);  ///< experiment_bindings.cpp: run_experiment

}  // namespace orbpy

#include "orbifold/groups/group.h"

namespace orbpy {

/// A group argument: a name (Conway, IUC or paper type, as find_group) or a dict in the group JSON
/// format (groups/data/README.md; parsed and verified like a --group-file). Throws
/// orb::InputError (unknown name) / orb::ConfigError (bad or invalid group JSON).
orb::WallpaperGroup group_arg(pybind11::handle g);

}  // namespace orbpy

#include <memory>
#include <vector>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/outputs.h"

namespace orbpy {

/// Keyword options -> EmbedOptions through the run-option table (embed_bindings.cpp): JSON keys,
/// None = default, "a.b" = {"a": {"b": ...}}. Throws orb::ConfigError naming the key (unknown key,
/// bad value) or "options: <why>" when the options are not valid together.
orb::EmbedOptions embed_options_from(const pybind11::dict& kw);

/// The arguments every embedding call takes: the mesh (V, F arrays), the group, the marks (cones=
/// or marks=: a list, or None / "auto" = empty: automatic) and the run options of the remaining
/// keyword arguments. Throws as float_rows3 / index_rows3, group_arg, int_list, embed_options_from.
struct EmbedArgs {
  std::shared_ptr<orb::TriMesh> mesh;
  orb::WallpaperGroup group;
  std::vector<int> marks;  ///< empty: automatic
  orb::EmbedOptions options;
};
EmbedArgs embed_args(pybind11::handle V, pybind11::handle F, pybind11::handle group, pybind11::handle cones,
                     pybind11::dict kw);
/// Automatic marks, as the CLI chooses them (check_topology + suggest_marks; call without the GIL).
void fill_marks(EmbedArgs& a);

/// Keyword options -> OutputOptions through the output option table (the "outputs" keys of the
/// experiment JSON: image_width, render_up, ...; render_bindings.cpp). Throws orb::ConfigError as
/// embed_options_from does.
orb::OutputOptions output_options_from(const pybind11::dict& kw);

/// Per-face (#F,) float64 arrays of every measure (conformal, area_log, ...) plus area3d, moved out of fm.
pybind11::dict measures_dict(orb::FaceMeasures& fm);

/// An orbifold.Result owning r (input: the mesh r was computed on as given; options and marks as used).
pybind11::object make_result(orb::EmbedResult r, std::shared_ptr<const orb::TriMesh> input, const orb::WallpaperGroup& group,
                             const orb::EmbedOptions& options, std::vector<int> marks, double call_seconds = 0);

/// What an orbifold.Result holds: the C++ result, the mesh it embedded, the options it ran with
/// (valid while obj lives). Throws orb::InputError "<name>: expected an orbifold.Result, found <type>".
struct ResultRef {
  const orb::EmbedResult* r = nullptr;
  const orb::TriMesh* mesh = nullptr;
  const orb::EmbedOptions* options = nullptr;
  const orb::WallpaperGroup* group = nullptr;
};
ResultRef result_ref(pybind11::handle obj, const char* name);

}  // namespace orbpy
