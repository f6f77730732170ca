// Applications: orbifold.compare (analysis/method_comparison.h, as the compare kind: the methods of
// `orbifold compare` on the orbifold run's cut disk, the compare.csv table as arrays), orbifold.quads
// (analysis/quad_mesh.h, as `orbifold quads`) and orbifold.pattern (analysis/symmetric_pattern.h,
// as `orbifold pattern`). Keyword names are the JSON keys of the kinds compare, quads and pattern;
// the rest are embed()'s run options.
#include <algorithm>
#include <limits>
#include <optional>
#include <set>
#include <pybind11/stl.h>
#include "arrays.h"
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/analysis/application_renders.h"
#include "orbifold/analysis/method_comparison.h"
#include "orbifold/analysis/quad_mesh.h"
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/analysis/uv_plane_picture.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/pattern_outputs.h"
#include "orbifold/experiments/quad_outputs.h"
#include "orbifold/experiments/study_outputs.h"

namespace py = pybind11;
using nlohmann::json;

namespace orbpy {

namespace {

py::array points2(const std::vector<Eigen::Vector2d>& p) {
  orb::RowMat2d m(static_cast<Eigen::Index>(p.size()), 2);
  for (size_t i = 0; i < p.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
  const py::ssize_t n = m.rows();
  return owning(std::move(m), {n, 2});
}

template <class M>
py::array matrix_copy(const M& m) {
  Eigen::Matrix<typename M::Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c = m;
  const py::ssize_t r = c.rows(), k = c.cols();
  return owning(std::move(c), {r, k});
}

py::array image_array(orb::Image img) {
  const py::ssize_t h = img.height, w = img.width;
  return owning(std::move(img.rgb), {h, w, 3});
}

/// The "outputs" dict of a kind (None: the defaults). Throws ConfigError naming a bad key.
orb::OutputOptions outputs_arg(py::handle outputs) {
  if (outputs.is_none()) return {};
  if (!py::isinstance<py::dict>(outputs))
    throw orb::ConfigError("outputs: expected a dict of output options, found " +
                           py::str(outputs.get_type().attr("__name__")).cast<std::string>());
  return output_options_from(outputs.cast<py::dict>());
}

/// The methods list of the compare kind: names of comparison_methods(), each once.
std::vector<std::string> method_list(py::handle methods) {
  std::vector<std::string> out;
  if (methods.is_none()) return orb::default_comparison_methods();
  if (py::isinstance<py::str>(methods) || !py::hasattr(methods, "__iter__"))
    throw orb::InputError("methods: expected a list of method names, found " +
                          py::str(methods.get_type().attr("__name__")).cast<std::string>());
  std::set<std::string> seen;
  for (py::handle m : methods) {
    if (!py::isinstance<py::str>(m))
      throw orb::InputError("methods: expected method names, found " + std::string(py::str(m.get_type().attr("__name__"))));
    const std::string name = m.cast<std::string>();
    orb::find_comparison_method(name);  // InputError listing the names
    if (!seen.insert(name).second) throw orb::InputError("methods: '" + name + "' listed twice");
    out.push_back(name);
  }
  if (out.empty()) throw orb::InputError("methods: expected a non-empty list of method names");
  return out;
}

}  // namespace

void bind_applications(py::module_& m) {
  m.def(
      "compare",
      [](py::handle V, py::handle F, py::handle group, py::handle cones, py::handle methods, double away_radius,
         py::handle histogram, py::kwargs kw) {
        const std::vector<std::string> names = method_list(methods);
        const orb::HistogramSettings hs =
            histogram.is_none() ? orb::HistogramSettings{} : orb::parse_histogram_settings(from_python(histogram, "histogram"), "histogram");
        EmbedArgs a = embed_args(V, F, group, cones, kw);
        orb::ComparisonSetup setup;
        // As the compare kind: a method that throws gets an error row (run_guarded's status and
        // message); the others still run.
        struct Run {
          std::string name;
          orb::RunRecord rec;
          std::optional<orb::ComparedMethod> c;
          orb::Histogram hist;
        };
        std::vector<Run> runs;
        double k_max = 0;
        {
          py::gil_scoped_release nogil;
          fill_marks(a);
          // As the compare kind: the orbifold run first; every method maps its cut disk.
          setup = orb::comparison_setup(*a.mesh, a.group, a.marks, a.options, away_radius);
          for (const std::string& name : names) {
            Run r;
            r.name = name;
            r.rec = orb::run_guarded(name, [&] {
              r.c = orb::run_compared_method(name, *a.mesh, a.group, a.marks, a.options, setup);
              orb::RunRecord ok;
              ok.status = orb::to_string(r.c->result->status);
              return ok;
            });
            if (r.rec.status == "error") r.c.reset();
            runs.push_back(std::move(r));
          }
          std::vector<const orb::MapStatistics*> stats;
          for (const Run& r : runs)
            if (r.c) stats.push_back(&r.c->stats);
          k_max = orb::histogram_k_max(hs, stats);
          for (Run& r : runs)
            if (r.c) r.hist = orb::conformal_histogram(r.c->stats, hs.bins, k_max);
        }
        // The compare.csv columns, one entry per method (error rows: NaN, flips -1).
        const py::ssize_t n = static_cast<py::ssize_t>(runs.size());
        const double nan = std::numeric_limits<double>::quiet_NaN();
        py::list col_method, col_status;
        Eigen::VectorXd sec(n), mean(n), median(n), p95(n), kmax(n), area(n);
        std::vector<int> flips(runs.size(), -1);
        py::dict per_method;
        for (py::ssize_t i = 0; i < n; ++i) {
          Run& run = runs[static_cast<size_t>(i)];
          col_method.append(run.name);
          col_status.append(run.rec.status);
          py::dict d;
          if (!run.c) {
            sec[i] = mean[i] = median[i] = p95[i] = kmax[i] = area[i] = nan;
            d["status"] = run.rec.status;
            d["usable"] = false;
            d["message"] = run.rec.message;
            per_method[py::str(run.name)] = d;
            continue;
          }
          orb::ComparedMethod& r = *run.c;
          const orb::MeasureStats& K = r.stats.K;
          sec[i] = r.seconds, mean[i] = K.weighted_mean, median[i] = K.median, p95[i] = K.p95, kmax[i] = K.max;
          area[i] = r.stats.area_distortion_mean;
          flips[static_cast<size_t>(i)] = r.stats.flipped_faces;
          d["status"] = orb::to_string(r.result->status);
          d["usable"] = r.result->usable();
          d["message"] = r.result->message;
          d["seconds"] = r.seconds;
          d["statistics"] = to_python(json{{"conformal", K.to_json()},
                                           {"conformal_away", r.stats.K_away.to_json()},
                                           {"area_distortion_mean", r.stats.area_distortion_mean},
                                           {"flipped_faces", r.stats.flipped_faces}});
          d["record"] = to_python(r.result->to_json());  // the method's own record (CETM: its cetm block)
          d["histogram"] = to_python(run.hist.to_json());
          d["outline"] = points2(r.outline);
          const py::ssize_t nu = r.result->uv.rows(), nf = r.result->uv_faces.rows();
          d["uv"] = owning(orb::RowMat2d(r.result->uv), {nu, 2});
          d["uv_faces"] = owning(orb::RowMat3i(r.result->uv_faces), {nf, 3});
          d["distortion"] = owning(Eigen::VectorXd(r.result->distortion), {nf});
          d["measures"] = measures_dict(r.stats.faces);
          per_method[py::str(r.name)] = d;
        }
        py::dict table;
        table["method"] = col_method;
        table["status"] = col_status;
        table["seconds"] = owning(std::move(sec), {n});
        table["mean_K"] = owning(std::move(mean), {n});
        table["median_K"] = owning(std::move(median), {n});
        table["p95_K"] = owning(std::move(p95), {n});
        table["max_K"] = owning(std::move(kmax), {n});
        table["flips"] = owning(std::move(flips), {n});
        table["area_distortion_mean"] = owning(std::move(area), {n});
        py::dict out;
        out["table"] = table;
        out["methods"] = per_method;
        out["group"] = a.group.conway;
        out["marks"] = a.marks;
        out["away_radius_mesh_units"] = setup.away_radius;
        out["away_faces"] = static_cast<int>(std::count(setup.away.begin(), setup.away.end(), 1));
        out["histogram"] = to_python(json{{"bins", hs.bins}, {"k_lo", 1.0}, {"k_max", k_max}});
        const py::ssize_t cv = setup.cut.V.rows(), cf = setup.cut.F.rows();
        out["cut_mesh"] = py::make_tuple(owning(std::move(setup.cut.V), {cv, 3}), owning(std::move(setup.cut.F), {cf, 3}));
        out["orbifold"] = make_result(std::move(setup.orbifold), a.mesh, a.group, a.options, a.marks, setup.orbifold_seconds);
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("group") = "442", py::arg("cones") = py::none(),
      py::arg("methods") = py::none(), py::arg("away_radius") = 0.05, py::arg("histogram") = py::none(),
      R"(compare(V, F, group="442", cones=None, methods=None, away_radius=0.05, histogram=None, **options) -> dict

The methods of `orbifold compare` (kind "compare", analysis/comparison_methods.h) on one cut
disk: the orbifold embedding of V (#V, 3) / F (#F, 3) onto `group` through `cones` (None /
"auto": automatic) runs first; every method maps its cut disk. methods: names of
"orbifold", "fixed-square", "fixed-circle", "orbifold-affine-fix", "cetm", "cetm-ceres"
(default the first three); away_radius: the "away" statistics skip faces within this fraction of
the bounding-box diagonal of a mark; histogram: {"bins": 40, "k_max": 0, "log_counts": false}
(k_max 0: from the data); options: embed()'s run options.
Returns "table": the compare.csv columns, one entry per method: "method", "status" (lists),
"seconds", "mean_K" (area-weighted), "median_K", "p95_K", "max_K", "area_distortion_mean"
(float64 arrays), "flips" (int32); "methods": {name: {"status", "usable", "message", "seconds",
"statistics" (as summary.json's), "record" (the method's summary.json record), "histogram"
(counts over the shared bins), "outline" (k, 2) the domain's outline, "uv" (#Vc, 2), "uv_faces"
(#F, 3) rows of uv per face of the cut mesh, "distortion" (#F,) K, "measures" (every measure
per face)}}. A method that raises (CETM on a group without cones: xx, *x) does not stop the
others: as compare.csv's error row, its "status" is "error", its numbers NaN and "flips" -1, and
"methods"[name] is {"status": "error", "usable": False, "message": the error (as summary.json's)};
the shared histogram bins come from the other methods. "cut_mesh" (V, F) of the cut disk; "orbifold" (the orbifold Result); "group",
"marks", "away_radius_mesh_units", "away_faces", "histogram" (bins, k_lo, k_max).
Raises InputError (unknown or repeated method, away_radius < 0, bad arrays, marks), ConfigError
(options, histogram), MeshError, SolverError (from the orbifold run every method needs).)");

  m.def(
      "quads",
      [](py::handle V, py::handle F, py::handle group, py::handle cones, int resolution, bool picture,
         bool plane_picture, py::handle outputs, py::kwargs kw) {
        const orb::OutputOptions oo = outputs_arg(outputs);
        orb::QuadMeshOptions qo;
        qo.resolution = resolution;
        std::string why;
        if (!qo.valid(&why)) throw orb::InputError("resolution: " + why);
        EmbedArgs a = embed_args(V, F, group, cones, kw);
        auto s = std::make_shared<orb::MappedSurface>();
        orb::QuadMeshResult q;
        orb::Image img, plane;
        std::string status, message;
        {
          py::gil_scoped_release nogil;
          fill_marks(a);
          *s = orb::embed_for_map(*a.mesh, a.group, a.marks, a.options);
          q = orb::extract_quads(*s, a.group, qo);
          // As the quads kind: the checks against the input's Euler characteristic.
          const int chi = a.mesh->num_vertices() - orb::EdgeTopology(*a.mesh).num_edges() + a.mesh->num_faces();
          status = s->embedding.usable() ? orb::quad_status(q, chi, &message) : orb::to_string(s->embedding.status);
          if (!s->embedding.usable()) message = s->embedding.message;
          // quads.png as the quads kind draws it.
          if (picture) img = orb::render_quads(q, *s, orb::application_view(oo, 2 * static_cast<long long>(q.quads.size()), oo.image_width));
          // quads_plane.png as the quads kind draws it.
          if (plane_picture) plane = orb::quad_plane_picture(s->embedding, qo.resolution, orb::quad_plane_width(oo));
        }
        const py::ssize_t nq = static_cast<py::ssize_t>(q.quads.size()), nv = q.V.rows();
        std::vector<int> quads(q.quads.size() * 4), face(q.vertex_point.size()), valence(q.valence.begin(), q.valence.end());
        orb::RowMat3d bary(nv, 3);
        for (size_t i = 0; i < q.quads.size(); ++i)
          for (int k = 0; k < 4; ++k) quads[4 * i + static_cast<size_t>(k)] = q.quads[i][static_cast<size_t>(k)];
        for (size_t i = 0; i < q.vertex_point.size(); ++i) {
          face[i] = q.vertex_point[i].face;
          bary.row(static_cast<Eigen::Index>(i)) = q.vertex_point[i].bary.transpose();
        }
        py::dict out;
        out["status"] = status;
        out["message"] = message;
        out["checks"] = to_python(q.to_json());
        out["euler_characteristic"] = q.euler_characteristic;
        out["mark_vertex"] = q.mark_vertex;
        out["vertex_uv"] = points2(q.vertex_uv);
        out["V"] = owning(std::move(q.V), {nv, 3});
        out["quads"] = owning(std::move(quads), {nq, 4});
        out["vertex_face"] = owning(std::move(face), {nv});
        out["vertex_bary"] = owning(std::move(bary), {nv, 3});
        out["valence"] = owning(std::move(valence), {nv});
        if (picture) out["picture"] = image_array(std::move(img));
        if (plane_picture) out["plane_picture"] = image_array(std::move(plane));
        auto refined = std::shared_ptr<const orb::TriMesh>(s, &s->refined);
        out["embedding"] = make_result(std::move(s->embedding), refined, a.group, a.options, a.marks);
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("group") = "2222", py::arg("cones") = py::none(),
      py::arg("resolution") = orb::QuadMeshOptions{}.resolution, py::arg("picture") = false,
      py::arg("plane_picture") = false, py::arg("outputs") = py::none(),
      R"(quads(V, F, group="2222", cones=None, resolution=8, picture=False, plane_picture=False, outputs=None, **options) -> dict

The quad mesh of `orbifold quads` (kind "quads", analysis/quad_mesh.h): V (#V, 3) / F (#F, 3)
embedded onto 2222 or 442 without the shape fix (its cones on integer points of the tile), the
tile scaled by `resolution` (grid cells per tile unit); the integer iso-lines cut the surface
into quads. Returns "V" (#Q, 3) float64 quad vertices on the surface, "quads" (#Q, 4) int32
(counter-clockwise in the plane), "vertex_uv" (#Q, 2) the integer grid point of each vertex
(scaled plane), "vertex_face" (#Q,) int32 / "vertex_bary" (#Q, 3): where each vertex lies on
the mesh as given, "valence" (#Q,) int32, "mark_vertex" (the quad vertex at each mark),
"euler_characteristic", "checks" (as summary.json), "status" ("ok", else "not-a-quad-mesh" or
the embedding's status) with "message", and "embedding" (the Result; its mesh is the one
embedded). picture=True: also "picture", quads.png as (h, w, 3) uint8 (the quad mesh in 3D, its
edges as tubes, the cones as spheres), drawn with outputs (the kind's "outputs" keys:
image_width, render_up, render_auto_view, render_azimuth, render_elevation).
plane_picture=True: also "plane_picture", quads_plane.png as (h, w, 3) uint8 (the embedding in
the plane, the quad cells as a checkerboard; outputs' image_width, at most 1000).
Raises InputError (another group, a tile shape, resolution outside 1..4096, bad arrays, marks,
no quads to draw), ConfigError (options, outputs), MeshError, SolverError.)");

  m.def(
      "pattern",
      [](py::handle V, py::handle F, py::handle group, py::handle cones, const std::string& pattern, int scale,
         py::handle image, int texture_size, bool picture, bool plane_picture, py::handle outputs, py::kwargs kw) {
        const orb::OutputOptions oo = outputs_arg(outputs);
        orb::PatternOptions po;
        po.kind = orb::pattern_kind_from_string(pattern);
        po.scale = scale;
        if (!image.is_none()) po.image = py::str(image).cast<std::string>();
        std::string why;
        if (!po.valid(&why)) throw orb::InputError(why);
        if (texture_size < 8 || texture_size > 8192)
          throw orb::InputError("texture_size: expected an integer from 8 to 8192, found " + std::to_string(texture_size));
        EmbedArgs a = embed_args(V, F, group, cones, kw);
        orb::EmbedResult res;
        orb::RowMat2d tc;
        orb::RowMat3d rgb;
        orb::Image texture;
        orb::PatternInvariance inv;
        orb::GroupFrame frame;
        orb::Image img, plane;
        {
          py::gil_scoped_release nogil;
          fill_marks(a);
          res = orb::embed(*a.mesh, a.group, a.marks, a.options);
          // As the pattern kind: the pattern of the result's tile, its texture of one lattice cell.
          const orb::SymmetricPattern p(orb::group_frame(a.group, res.tile), po);
          frame = p.frame();
          texture = p.texture(texture_size, texture_size);
          inv = orb::check_pattern_invariance(p, texture, res.tile);
          tc.resize(res.uv.rows(), 2);
          rgb.resize(res.uv.rows(), 3);
          for (Eigen::Index c = 0; c < res.uv.rows(); ++c) {
            const Eigen::Vector2d x = res.uv.row(c).transpose();
            tc.row(c) = p.texture_coordinates(x).transpose();
            const orb::Rgb col = p.colour(x);
            rgb.row(c) << col.r, col.g, col.b;
          }
          // render.png as the pattern kind draws it.
          if (picture)
            img = orb::render_pattern(res.mesh(*a.mesh), res, p, texture,
                                      orb::application_view(oo, res.mesh(*a.mesh).num_faces(), oo.image_width));
          // pattern_plane.png as the pattern kind draws it.
          if (plane_picture) plane = orb::pattern_plane_picture(res, p, oo.image_width);
        }
        const py::ssize_t nc = tc.rows();
        const py::ssize_t k = static_cast<py::ssize_t>(frame.cosets.size());
        std::vector<double> A(static_cast<size_t>(k) * 4), t(static_cast<size_t>(k) * 2);
        for (py::ssize_t i = 0; i < k; ++i) {
          const orb::Isometry& g = frame.cosets[static_cast<size_t>(i)];
          for (int r = 0; r < 2; ++r) {
            for (int c = 0; c < 2; ++c) A[static_cast<size_t>(4 * i + 2 * r + c)] = g.A(r, c);
            t[static_cast<size_t>(2 * i + r)] = g.t(r);
          }
        }
        py::dict out;
        out["texture_coordinates"] = owning(std::move(tc), {nc, 2});
        out["colours"] = owning(std::move(rgb), {nc, 3});
        out["texture"] = image_array(std::move(texture));
        out["lattice"] = matrix_copy(frame.lattice);
        out["origin"] = owning(Eigen::VectorXd(frame.origin), {2});
        out["cosets"] = py::make_tuple(owning(std::move(A), {k, 2, 2}), owning(std::move(t), {k, 2}));
        out["invariance"] = to_python(inv.to_json());
        if (picture) out["picture"] = image_array(std::move(img));
        if (plane_picture) out["plane_picture"] = image_array(std::move(plane));
        out["status"] = orb::to_string(res.status);
        out["embedding"] = make_result(std::move(res), a.mesh, a.group, a.options, a.marks);
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("group") = "442", py::arg("cones") = py::none(),
      py::arg("pattern") = "squares", py::arg("scale") = orb::PatternOptions{}.scale, py::arg("image") = py::none(),
      py::arg("texture_size") = 1024, py::arg("picture") = false, py::arg("plane_picture") = false,
      py::arg("outputs") = py::none(),
      R"(pattern(V, F, group="442", cones=None, pattern="squares", scale=2, image=None, texture_size=1024, picture=False, plane_picture=False, outputs=None, **options) -> dict

The group-invariant pattern of `orbifold pattern` (kind "pattern", analysis/symmetric_pattern.h)
pulled back through the embedding of V (#V, 3) / F (#F, 3) onto `group`: pattern "stripes",
"squares", "triangles", "hexagons", "checker" or "image" (with image= a PNG path); scale: motif
repeats per lattice period (integer >= 1). Returns, per cut vertex of the embedding (rows of
its uv), "texture_coordinates" (#Vc, 2) lattice coordinates L^-1 (uv - origin) and "colours"
(#Vc, 3) float64 RGB in [0, 1] of the pattern at its UV (equal on every copy of a mesh vertex:
the pattern is seamless); "texture" (texture_size, texture_size, 3) uint8: one lattice cell
(as texture.png; v up); "lattice" (2, 2) (columns: the translations), "origin" (2,), "cosets"
(A (k, 2, 2), t (k, 2)): one group element per coset of the translations; "invariance" (as
summary.json); "status" and "embedding" (the Result). picture=True: also "picture", render.png
as (h, w, 3) uint8 (the mesh in 3D textured with the pattern), drawn with outputs (the kind's
"outputs" keys: image_width, render_up, ...). plane_picture=True: also "plane_picture",
pattern_plane.png as (h, w, 3) uint8 (the embedding in the plane coloured by the pattern;
outputs' image_width).
Raises InputError (unknown pattern, scale < 1, texture_size outside 8..8192, bad arrays,
marks), IOError (an image that cannot be read), ConfigError (options, outputs), MeshError,
SolverError.)");
}

}  // namespace orbpy
