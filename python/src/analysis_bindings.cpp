// Analysis: orbifold.measure (analysis/layout_measure.h), the distortion measures of any UV
// layout of a triangle mesh.
#include "arrays.h"
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/analysis/layout_measure.h"

namespace py = pybind11;

namespace orbpy {

void bind_analysis(py::module_& m) {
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
        py::dict d;
        d["distortion"] = to_python(lm.distortion_json());
        d["measures"] = to_python(orb::measures_to_json(lm.faces));
        d["flipped_faces"] = lm.flipped_faces;
        for (size_t k = 0; k < lm.faces.values.size(); ++k) {
          Eigen::VectorXd x = lm.faces.values[k];
          const py::ssize_t n = x.size();
          d[orb::measure_table()[k].name] = owning(std::move(x), {n});
        }
        const py::ssize_t n = lm.faces.area3d.size();
        d["area3d"] = owning(std::move(lm.faces.area3d), {n});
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
