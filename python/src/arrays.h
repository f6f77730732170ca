#pragma once
// numpy arguments and results. Arguments are checked for shape and dtype (orb::InputError naming
// the shape and dtype found) and copied once into the library's matrices (the C++ API takes owning
// Eigen matrices). Results are never copied: arrays view the C++ result they belong to (kept alive
// by the Python object owning it) or own a C++ matrix moved to the heap.
#include <utility>
#include <vector>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include "orbifold/core/mesh.h"

namespace orbpy {

namespace py = pybind11;

/// `obj` (an array or anything numpy converts) as an n by 3 / n by 2 float64 matrix; any float
/// dtype is accepted. Throws orb::InputError "<name>: expected a float array of shape (n, 3),
/// found shape (4, 2) and dtype int64".
orb::RowMat3d float_rows3(py::handle obj, const char* name);
orb::RowMat2d float_rows2(py::handle obj, const char* name);
/// `obj` as an n by 3 int32 matrix of indices; any integer dtype whose values fit int32.
/// Throws orb::InputError naming the shape/dtype found or the first value out of range.
orb::RowMat3i index_rows3(py::handle obj, const char* name);
/// A 2 by 2 float matrix (tile shapes); throws orb::InputError naming what was found.
Eigen::Matrix2d matrix2(py::handle obj, const char* name);

/// A read-only array over `data` (C order, `shape`), kept alive by `owner` (no copy).
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), {}, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

/// A writeable array owning `m` (moved to the heap, freed with the array; no copy of the data).
/// M: an Eigen matrix/vector or std::vector; shape must match its size.
template <class M>
py::array owning(M&& m, std::vector<py::ssize_t> shape) {
  using T = std::decay_t<decltype(*m.data())>;
  auto* heap = new std::decay_t<M>(std::forward<M>(m));
  py::capsule free_it(heap, [](void* p) { delete static_cast<std::decay_t<M>*>(p); });
  return py::array(py::dtype::of<T>(), std::move(shape), {}, heap->data(), free_it);
}

/// A Python list of ints from any integer sequence (None -> empty); throws orb::InputError.
std::vector<int> int_list(py::handle obj, const char* name);

}  // namespace orbpy
