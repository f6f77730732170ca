// Analysis: orbifold.measure (analysis/layout_measure.h), the distortion measures of any UV
// layout of a triangle mesh; orbifold.surface_map (analysis/surface_map.h), the map between two
// surfaces through a common orbifold.
#include <pybind11/stl.h>
#include "arrays.h"
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/analysis/layout_measure.h"
#include "orbifold/analysis/measure_table.h"
#include "orbifold/analysis/surface_map.h"
#include "orbifold/embeddings/option_table.h"

namespace py = pybind11;

namespace orbpy {

py::dict measures_dict(orb::FaceMeasures& fm) {
  py::dict d;
  for (size_t k = 0; k < fm.values.size(); ++k) {
    Eigen::VectorXd x = std::move(fm.values[k]);
    const py::ssize_t n = x.size();
    d[orb::measure_table()[k].name] = owning(std::move(x), {n});
  }
  const py::ssize_t n = fm.area3d.size();
  d["area3d"] = owning(std::move(fm.area3d), {n});
  return d;
}

namespace {

py::dict direction_dict(orb::MapDirection& d) {
  const py::ssize_t n = static_cast<py::ssize_t>(d.image.size());
  std::vector<int> face(d.image.size());
  orb::RowMat3d bary(n, 3);
  for (size_t i = 0; i < d.image.size(); ++i) {
    face[i] = d.image[i].face;
    bary.row(static_cast<Eigen::Index>(i)) = d.image[i].bary.transpose();
  }
  py::dict out;
  out["face"] = owning(std::move(face), {n});
  out["bary"] = owning(std::move(bary), {n, 3});
  const py::ssize_t np = d.positions.rows();
  out["positions"] = owning(std::move(d.positions), {np, 3});
  return out;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "surface_map",
      [](py::handle VA, py::handle FA, py::handle VB, py::handle FB, py::handle cones_a, py::handle cones_b,
         py::handle group, double locate_tolerance, py::kwargs kw) {
        orb::TriMesh a, b;
        a.V = float_rows3(VA, "VA");
        a.F = index_rows3(FA, "FA");
        b.V = float_rows3(VB, "VB");
        b.F = index_rows3(FB, "FB");
        const orb::WallpaperGroup g = group_arg(group);
        const std::vector<int> ma = int_list(cones_a, "cones_a"), mb = int_list(cones_b, "cones_b");
        orb::SurfaceMapOptions o;
        o.embed = embed_options_from(kw);
        o.locate_tolerance = locate_tolerance;
        std::string why;
        if (!o.valid(&why)) throw orb::InputError(why);
        orb::SurfaceMapResult r;
        {
          py::gil_scoped_release nogil;
          r = orb::compute_surface_map(a, b, g, ma, mb, o);
        }
        py::dict d;
        d["status"] = orb::to_string(r.status);
        d["message"] = r.message;
        d["summary"] = to_python(r.to_json());
        d["a_to_b"] = direction_dict(r.a_to_b);
        d["b_to_a"] = direction_dict(r.b_to_a);
        d["distortion"] = measures_dict(r.distortion);
        return d;
      },
      py::arg("VA"), py::arg("FA"), py::arg("VB"), py::arg("FB"), py::arg("cones_a"), py::arg("cones_b"),
      py::arg("group") = "2222", py::arg("locate_tolerance") = 1e-9,
      R"(surface_map(VA, FA, VB, FB, cones_a, cones_b, group="2222", locate_tolerance=1e-9, **options) -> dict

The map between surfaces A (VA (#VA, 3) floats, FA (#FA, 3) ints) and B through a common
orbifold (analysis/surface_map.h, the paper's Section 6): both embedded onto `group` (no shape
fix) with cones_a[k] and cones_b[k] on the same role; options are embed()'s run options.
Returns "status" ("ok" or why not), "message", "summary" (every check, statistics and timings,
as the map kind's summary.json), "a_to_b" / "b_to_a": {"face" (#V,) int32 (-1: not located),
"bary" (#V, 3) float64 barycentric coordinates in that face of the other mesh as given,
"positions" (#V, 3) float64 3D images (NaN where not located)}, and "distortion": per-face
(#FA,) arrays of the piecewise-linear map from A's faces (conformal, area_log, ..., area3d).
Raises InputError (different mark counts, bad options), MeshError, SolverError.)");

  m.def(
      "measure",
      [](py::handle V, py::handle F, py::handle uv, py::handle uv_faces) {
        const orb::RowMat3d v = float_rows3(V, "V");
        const orb::RowMat3i f = index_rows3(F, "F");
        const orb::RowMat2d u = float_rows2(uv, "uv");
        const orb::RowMat3i fu = index_rows3(uv_faces, "uv_faces");
        orb::LayoutMeasurement lm;
        {
          py::gil_scoped_release nogil;
          lm = orb::measure_layout(v, f, u, fu);
        }
        const nlohmann::json stats = orb::measures_to_json(lm.faces);
        py::dict d = measures_dict(lm.faces);
        d["distortion"] = to_python(lm.distortion_json());
        d["measures"] = to_python(stats);
        d["flipped_faces"] = lm.flipped_faces;
        return d;
      },
      py::arg("V"), py::arg("F"), py::arg("uv"), py::arg("uv_faces"),
      R"(measure(V, F, uv, uv_faces) -> dict

Distortion measures of the map from the 3D faces V (#V, 3) / F (#F, 3) to the plane faces
uv (#UV, 2) / uv_faces (#F, 3) (row f of F and uv_faces is the same face), as `orbifold
measure` computes them. Returns per-face (#F,) float64 arrays "conformal", "area_log",
"dirichlet", "lscm", "symmetric_dirichlet", "area3d"; "distortion" (the dict of embed's
summary.json: area_weighted_mean, max (-1 if infinite), mean, median, p95, ...), "measures"
(statistics of every measure) and "flipped_faces".
Raises InputError: shapes or dtypes, different face counts, indices out of range, non-finite
values, zero-area 3D or UV faces (ids listed).)");
}

}  // namespace orbpy
