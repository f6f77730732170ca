// Embedding: orbifold.embed, orbifold.Solver (factor once, re-solve with other tile shapes),
// orbifold.Result (numpy views of the C++ EmbedResult) and orbifold.options() (the run-option
// table). Options are keyword arguments with the JSON keys of the option table
// (embeddings/option_table.h, run_option_table.cpp): the same names, values, checks and defaults as
// an experiment JSON run; unknown keys are errors.
#include <chrono>
#include <memory>
#include <mutex>
#include <pybind11/stl.h>
#include "arrays.h"
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/outputs.h"

namespace py = pybind11;
using nlohmann::json;

namespace orbpy {

namespace {

/// One embedding with what it was asked with; Result's arrays view it.
struct PyResult {
  orb::EmbedResult r;
  std::shared_ptr<const orb::TriMesh> input;  ///< the mesh as given (r.mesh(*input) is the one embedded)
  std::shared_ptr<const orb::WallpaperGroup> group;  ///< the group embedded onto
  orb::EmbedOptions options;                  ///< as requested; tile_shape = the shape asked for
  std::vector<int> marks;                     ///< as used (automatic ones filled in)
  double call_seconds = 0;                    ///< wall time of the C++ call (GIL released)

  const orb::TriMesh& mesh() const { return r.mesh(*input); }
  /// summary.json's record: the library's (experiments/outputs.h) plus the marks, as the CLI adds.
  json summary() const {
    json j = orb::embedding_summary_json(r, options);
    j["marks"] = marks;
    return j;
  }
};

}  // namespace

orb::EmbedOptions embed_options_from(const py::dict& kw) {
  json obj = json::object();
  for (auto kv : kw) {
    if (kv.second.is_none()) continue;
    const std::string k = kv.first.cast<std::string>();
    orb::json_set_key(obj, k, from_python(kv.second, k));
  }
  const auto& table = orb::run_option_table();
  orb::check_known_keys(table, obj, "", {});
  orb::EmbedOptions o;
  orb::read_options(table, obj, "", o);
  std::string why;
  if (!o.valid(&why)) throw orb::ConfigError("options: " + why);
  return o;
}

EmbedArgs embed_args(py::handle V, py::handle F, py::handle group, py::handle cones, py::dict kw) {
  EmbedArgs a;
  if (kw.contains("marks")) {
    if (!cones.is_none()) throw orb::InputError("give either cones= or marks=, not both");
    cones = kw["marks"];
    PyDict_DelItemString(kw.ptr(), "marks");
  }
  a.mesh = std::make_shared<orb::TriMesh>();
  a.mesh->V = float_rows3(V, "V");
  a.mesh->F = index_rows3(F, "F");
  a.group = group_arg(group);
  if (!(py::isinstance<py::str>(cones) && cones.cast<std::string>() == "auto")) a.marks = int_list(cones, "cones");
  a.options = embed_options_from(kw);
  return a;
}

void fill_marks(EmbedArgs& a) {
  if (!a.marks.empty() || a.group.marks().empty()) return;
  orb::check_topology(*a.mesh, a.group);
  a.marks = orb::suggest_marks(*a.mesh, a.group);
}

py::object make_result(orb::EmbedResult r, std::shared_ptr<const orb::TriMesh> input, const orb::WallpaperGroup& group,
                       const orb::EmbedOptions& options, std::vector<int> marks, double call_seconds) {
  auto out = std::make_shared<PyResult>();
  out->r = std::move(r);
  out->input = std::move(input);
  out->group = std::make_shared<const orb::WallpaperGroup>(group);
  out->options = options;
  out->marks = std::move(marks);
  out->call_seconds = call_seconds;
  return py::cast(out);
}

ResultRef result_ref(py::handle obj, const char* name) {
  if (!py::isinstance<PyResult>(obj))
    throw orb::InputError(std::string(name) + ": expected an orbifold.Result, found " +
                          py::str(obj.get_type().attr("__name__")).cast<std::string>());
  const PyResult& p = obj.cast<const PyResult&>();
  return {&p.r, &p.mesh(), &p.options, p.group.get()};
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

py::array vec_view(const Eigen::VectorXd& v, py::handle owner) { return view(v.data(), {v.size()}, owner); }

/// Solves under a mutex: a Solver may be shared between Python threads (the GIL is released).
struct PySolver {
  EmbedArgs args;
  std::shared_ptr<const orb::WallpaperGroup> group;  ///< args.group, shared by the results
  std::unique_ptr<orb::OrbifoldSolver> solver;
  std::mutex mu;

  std::shared_ptr<PyResult> solve(const Eigen::Matrix2d* D) {
    auto out = std::make_shared<PyResult>();
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mu);
      const auto t0 = std::chrono::steady_clock::now();
      out->r = D ? solver->solve_with_shape(*D) : solver->solve();
      out->call_seconds = seconds_since(t0);
    }
    out->input = args.mesh;
    out->group = group;
    out->options = args.options;
    if (D) out->options.tile_shape = *D;
    out->marks = args.marks;
    return out;
  }
};

const char* kResultDoc = R"(The result of an embedding (orbifold.embed, Solver.solve).

Arrays are read-only views of the C++ result (no copies); they stay valid as long as any of them
or the Result is alive. #Vc = cut vertices (seam vertices appear once per copy), #F = faces.
  uv               (#Vc, 2) float64: the UV of every cut vertex
  cut_faces        (#F, 3) int32: rows of uv per face (corner (f, k) has uv[cut_faces[f, k]])
  cut_to_original  (#Vc,) int32: the mesh vertex each cut vertex copies
  distortion       (#F,) float64: conformal distortion sigma_max / sigma_min per face (inf if degenerate)
  mesh             (V, F): the mesh embedded ((#V', 3) float64, (#F, 3) int32; the input, or
                   the refined mesh if split_boundary_chords added vertices: ids >= #V are new)
  tile             (k, 2) float64: the tile's vertices (CCW)
status ("ok", "flipped-faces", "inaccurate-solve"), usable, message, residuals, timings,
summary() (the dict of summary.json), face_measures() (every analysis measure per face).)";

}  // namespace

void bind_embed(py::module_& m) {
  py::class_<PyResult, std::shared_ptr<PyResult>> res(m, "Result", kResultDoc);
  res.def_property_readonly(
         "uv", [](py::object self) { const auto& p = self.cast<const PyResult&>(); return view(p.r.uv.data(), {p.r.uv.rows(), 2}, self); },
         "(#Vc, 2) float64: UV per cut vertex (read-only view)")
      .def_property_readonly(
          "cut_faces",
          [](py::object self) {
            const auto& p = self.cast<const PyResult&>();
            return view(p.r.cut.cut.F.data(), {p.r.cut.cut.F.rows(), 3}, self);
          },
          "(#F, 3) int32: rows of uv per face, in the cut's orientation (read-only view)")
      .def_property_readonly(
          "cut_to_original",
          [](py::object self) {
            const auto& o = self.cast<const PyResult&>().r.cut.cut.orig;
            return view(o.data(), {static_cast<py::ssize_t>(o.size())}, self);
          },
          "(#Vc,) int32: the mesh vertex each cut vertex is a copy of (read-only view)")
      .def_property_readonly(
          "distortion", [](py::object self) { return vec_view(self.cast<const PyResult&>().r.distortion, self); },
          "(#F,) float64: conformal distortion sigma_max / sigma_min per face (read-only view)")
      .def_property_readonly(
          "mesh",
          [](py::object self) {
            const orb::TriMesh& t = self.cast<const PyResult&>().mesh();
            return py::make_tuple(view(t.V.data(), {t.V.rows(), 3}, self), view(t.F.data(), {t.F.rows(), 3}, self));
          },
          "(V, F) of the mesh embedded: (#V', 3) float64, (#F, 3) int32 (read-only views)")
      .def_property_readonly(
          "tile",
          [](const PyResult& p) {
            orb::RowMat2d t(static_cast<Eigen::Index>(p.r.tile.vertices.size()), 2);
            for (size_t i = 0; i < p.r.tile.vertices.size(); ++i) t.row(static_cast<Eigen::Index>(i)) = p.r.tile.vertices[i].pos;
            const py::ssize_t n = t.rows();
            return owning(std::move(t), {n, 2});
          },
          "(k, 2) float64: the result's tile polygon (CCW)")
      .def_property_readonly(
          "shape_map",
          [](const PyResult& p) {
            orb::RowMat2d s = p.r.shape_map;
            return owning(std::move(s), {2, 2});
          },
          "(2, 2) float64: the linear map the shape fix applied")
      .def_property_readonly("status", [](const PyResult& p) { return std::string(orb::to_string(p.r.status)); },
                             "\"ok\", \"collapsed-faces\" or \"extreme-distortion\" (warnings: usable), \"flipped-faces\" or \"inaccurate-solve\"")
      .def_property_readonly("usable", [](const PyResult& p) { return p.r.usable(); }, "status is \"ok\" or a warning (the map is bijective)")
      .def_property_readonly("message", [](const PyResult& p) { return p.r.message; }, "why the status is not ok")
      .def_property_readonly("residuals", [](const PyResult& p) { return to_python(p.summary()["residuals"]); },
                             "dict: max residual of every equation family (twin, fixed, mirror, harmonic, area)")
      .def_property_readonly("timings", [](const PyResult& p) { return to_python(p.r.times.to_json()); },
                             "dict: seconds per stage (validate, cut, weights, ..., total)")
      .def_property_readonly("call_seconds", [](const PyResult& p) { return p.call_seconds; },
                             "wall-clock seconds of the C++ call (orb::embed / solve, GIL released): the stages "
                             "of timings plus the copies and clean-up they do not time")
      .def_property_readonly("solver", [](const PyResult& p) { return p.r.solver; }, "the linear-solver path that ran")
      .def_property_readonly("unknowns", [](const PyResult& p) { return p.r.unknowns; })
      .def_property_readonly("flipped_faces", [](const PyResult& p) { return p.r.flipped_faces; })
      .def_property_readonly("degenerate_faces", [](const PyResult& p) { return p.r.degenerate_faces; })
      .def_property_readonly("collapsed_faces", [](const PyResult& p) { return p.r.collapsed_faces; },
                             "faces exactly positive but below double-precision resolution (a warning)")
      .def_property_readonly("distortion_mean", [](const PyResult& p) { return p.r.distortion_mean; },
                             "area-weighted mean conformal distortion")
      .def_property_readonly("distortion_max", [](const PyResult& p) { return p.r.distortion_max; })
      .def_property_readonly("added_vertices", [](const PyResult& p) { return p.r.added_vertices; },
                             "vertices added by split_boundary_chords (their ids follow the input's)")
      .def_property_readonly("group", [](const PyResult& p) { return p.r.group_conway; }, "Conway symbol")
      .def_property_readonly("marks", [](const PyResult& p) { return p.marks; }, "the marks used (vertex ids, Conway order)")
      .def("summary", [](const PyResult& p) { return to_python(p.summary()); },
           "summary() -> dict: the record of summary.json (the library's, as `orbifold embed` writes it, "
           "without the keys of the files written: outputs, mesh)")
      .def(
          "face_measures",
          [](const PyResult& p) {
            const orb::TriMesh& t = p.mesh();
            orb::FaceMeasures fm;
            {
              py::gil_scoped_release nogil;
              fm = orb::face_measures(t.V, orb::faces_in_mesh_ids(p.r.cut.cut), p.r.uv, p.r.cut.cut.F);
            }
            py::dict d;
            for (size_t k = 0; k < fm.values.size(); ++k) {
              Eigen::VectorXd v = fm.values[k];
              const py::ssize_t n = v.size();
              d[orb::measure_table()[k].name] = owning(std::move(v), {n});
            }
            const py::ssize_t n = fm.area3d.size();
            d["area3d"] = owning(std::move(fm.area3d), {n});
            return d;
          },
          "face_measures() -> dict of (#F,) float64 arrays: conformal, area_log, dirichlet, lscm, "
          "symmetric_dirichlet (analysis/distortion_measures.h) and area3d")
      .def("brief_report", [](const PyResult& p) { return p.r.brief_report(); })
      .def("__repr__", [](const PyResult& p) {
        return "<orbifold.Result " + p.r.group_conway + " " + orb::to_string(p.r.status) + ": " +
               std::to_string(p.r.uv.rows()) + " cut vertices, " + std::to_string(p.r.uv_faces.rows()) + " faces>";
      });

  m.def(
      "embed",
      [](py::handle V, py::handle F, py::handle group, py::handle cones, py::kwargs kw) {
        EmbedArgs a = embed_args(V, F, group, cones, kw);
        auto out = std::make_shared<PyResult>();
        {
          py::gil_scoped_release nogil;
          fill_marks(a);
          const auto t0 = std::chrono::steady_clock::now();
          out->r = orb::embed(*a.mesh, a.group, a.marks, a.options);
          out->call_seconds = seconds_since(t0);
        }
        out->input = a.mesh;
        out->group = std::make_shared<const orb::WallpaperGroup>(a.group);
        out->options = a.options;
        out->marks = a.marks;
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("group") = "442", py::arg("cones") = py::none(),
      R"(embed(V, F, group="442", cones=None, **options) -> Result

Orbifold Tutte embedding of the triangle mesh V (#V, 3) floats, F (#F, 3) integer vertex ids
onto the group's orbifold.
group: Conway symbol, IUC name or paper type (see groups()), or a group dict (JSON format).
cones: vertex ids in Conway order (442: the two order-4 cones, then the order-2 cone; corners
  for mirror groups), or None / "auto" to spread them automatically (marks= is the same).
options: the run options by their JSON keys (orbifold.options(); README "Options"), e.g.
  weights="cotan" (default) | "mvc" | "uniform", solver="auto", shape_fix=True,
  tile_shape=[[1, 0], [0, 2]], amg={"sweeps": 2} (or **{"amg.sweeps": 2}). None = the default.
The GIL is released while solving. A result that solved but is not usable (flipped faces,
residual too large) comes back with status != "ok" and a message.
Raises InputError (bad arrays, marks, group name), ConfigError (unknown option key or bad
value), MeshError (mesh problems, wrong topology), SolverError.)");

  py::class_<PySolver>(m, "Solver", R"(Solver(V, F, group="442", cones=None, **options)

Cuts, assembles and factors once (arguments as embed()); solve() then gives the Result, and
solve(tile_shape=D) re-solves with the tile mapped by the 2x2 map D (det > 0, commuting with the
group's point group: any map for o and 2222, diag(s1, s2) for rectangular groups) reusing the
factorization. Safe to share between threads (solves are serialized; the GIL is released).)")
      .def(py::init([](py::handle V, py::handle F, py::handle group, py::handle cones, py::kwargs kw) {
             auto s = std::make_unique<PySolver>();
             s->args = embed_args(V, F, group, cones, kw);
             s->group = std::make_shared<const orb::WallpaperGroup>(s->args.group);
             py::gil_scoped_release nogil;
             fill_marks(s->args);
             s->solver = std::make_unique<orb::OrbifoldSolver>(*s->args.mesh, s->args.group, s->args.marks, s->args.options);
             return s;
           }),
           py::arg("V"), py::arg("F"), py::arg("group") = "442", py::arg("cones") = py::none())
      .def(
          "solve",
          [](PySolver& s, py::handle tile_shape) {
            if (tile_shape.is_none()) return s.solve(nullptr);
            const Eigen::Matrix2d D = matrix2(tile_shape, "tile_shape");
            return s.solve(&D);
          },
          py::arg("tile_shape") = py::none(),
          R"(solve(tile_shape=None) -> Result

With tile_shape=None the options' tile shape (default the reference tile, then the shape fix);
with a 2x2 map D the tile mapped by D, without the shape fix (the fix chooses a shape itself),
reusing the factorization. Raises InputError for a D that does not fit the group.)")
      .def_property_readonly("marks", [](const PySolver& s) { return s.args.marks; }, "the marks used")
      .def_property_readonly("group", [](const PySolver& s) { return s.args.group.conway; }, "Conway symbol")
      .def_property_readonly(
          "setup_times", [](const PySolver& s) { return to_python(s.solver->setup_times().to_json()); },
          "dict: seconds of the one-time stages (cut, weights, assemble, analyze, factorize, ...)");

  m.def(
      "suggest_marks",
      [](py::handle V, py::handle F, py::handle group) {
        orb::TriMesh mesh;
        mesh.V = float_rows3(V, "V");
        mesh.F = index_rows3(F, "F");
        const orb::WallpaperGroup g = group_arg(group);
        py::gil_scoped_release nogil;
        orb::check_topology(mesh, g);
        return orb::suggest_marks(mesh, g);
      },
      py::arg("V"), py::arg("F"), py::arg("group") = "442",
      R"(suggest_marks(V, F, group="442") -> list of int

The marks embed() chooses for cones=None (vertex ids in the group's Conway order: cones far
apart, corners spread along the boundary). Raises MeshError (topology not the group's, too few
vertices).)");

  m.def(
      "options",
      [] {
        py::list l;
        for (const auto& s : orb::run_option_table())
          l.append(py::dict(py::arg("key") = s.key, py::arg("flag") = s.first_flag(), py::arg("type") = s.type,
                            py::arg("default") = to_python(s.write(orb::EmbedOptions{})), py::arg("help") = s.help));
        return l;
      },
      R"(options() -> list of dict

Every run option (the keyword arguments of embed and Solver): key, CLI flag, type, default, help.)");
}

}  // namespace orbpy
