// Meshes: read_mesh, write_mesh, generate (core/io.h, core/generators.h).
#include <map>
#include "arrays.h"
#include "bindings.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include <pybind11/stl.h>

namespace py = pybind11;

namespace orbpy {

namespace {

py::tuple mesh_tuple(orb::TriMesh&& m) {
  const py::ssize_t nv = m.V.rows(), nf = m.F.rows();
  return py::make_tuple(owning(std::move(m.V), {nv, 3}), owning(std::move(m.F), {nf, 3}));
}

std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

}  // namespace

void bind_mesh(py::module_& m) {
  m.def(
      "read_mesh",
      [](py::object path) {
        const std::string p = path_text(path);
        orb::TriMesh mesh;
        {
          py::gil_scoped_release nogil;
          mesh = orb::read_mesh(p);
        }
        return mesh_tuple(std::move(mesh));
      },
      py::arg("path"),
      R"(read_mesh(path) -> (V, F)

Reads an OBJ, OFF or PLY triangle mesh. V: (#V, 3) float64 positions, F: (#F, 3) int32
0-based vertex ids, as the file has them (no repair).
Raises IOError (unreadable or malformed file, with file:line), MeshError (a face that is not a
triangle).)");
  m.def(
      "write_mesh",
      [](py::object path, py::handle V, py::handle F) {
        orb::TriMesh mesh;
        mesh.V = float_rows3(V, "V");
        mesh.F = index_rows3(F, "F");
        const std::string p = path_text(path);
        py::gil_scoped_release nogil;
        orb::write_mesh(p, mesh);
      },
      py::arg("path"), py::arg("V"), py::arg("F"),
      R"(write_mesh(path, V, F)

Writes V (#V, 3) floats and F (#F, 3) integer vertex ids as OBJ, OFF or PLY (by extension;
coordinates read back bit-exactly). Raises InputError (bad arrays), IOError.)");
  m.def(
      "generate",
      [](const std::string& name, py::kwargs params) {
        std::map<std::string, double> p;
        for (auto kv : params) {
          const std::string k = kv.first.cast<std::string>();
          if (py::isinstance<py::bool_>(kv.second) || !(PyFloat_Check(kv.second.ptr()) || PyIndex_Check(kv.second.ptr())))
            throw orb::InputError("generate " + name + ": parameter " + k + " must be a number, found " +
                                  std::string(py::repr(kv.second)));
          p[k] = py::float_(py::reinterpret_borrow<py::object>(kv.second)).cast<double>();
        }
        orb::TriMesh mesh;
        {
          py::gil_scoped_release nogil;
          mesh = orb::make_generated(name, p);
        }
        return mesh_tuple(std::move(mesh));
      },
      py::arg("name"),
      R"(generate(name, **params) -> (V, F)

A mesh generated in code (the generators of `orbifold generate` and the experiments' "mesh"
generator key): icosphere(subdivisions, noise, seed), icosphere_near(target_vertices, ...),
bumpy_blob(subdivisions, amplitude, seed), disk, torus, annulus, moebius, klein_bottle,
projective_plane. V: (#V, 3) float64, F: (#F, 3) int32. Raises InputError naming an unknown
generator or parameter, or a value out of range.)");
  m.attr("generator_names") = orb::generator_names();
}

}  // namespace orbpy
