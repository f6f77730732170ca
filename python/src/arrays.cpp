#include "arrays.h"
#include <climits>
#include <cstring>
#include <string>
#include "orbifold/core/errors.h"

namespace orbpy {

namespace {

std::string found(py::handle obj) {
  py::array a = py::array::ensure(obj);
  if (!a) return "found " + std::string(py::str(py::type::handle_of(obj).attr("__name__")));
  return "found shape " + std::string(py::str(a.attr("shape"))) + " and dtype " + std::string(py::str(a.dtype()));
}

/// The numpy array of obj if it has two dimensions, `cols` columns and a dtype of one of `kinds`.
py::array checked(py::handle obj, const char* name, int cols, const char* kinds, const char* what) {
  py::array a = py::array::ensure(obj);
  const bool ok = a && a.ndim() == 2 && a.shape(1) == cols && std::strchr(kinds, a.dtype().kind()) != nullptr;
  if (!ok)
    throw orb::InputError(std::string(name) + ": expected " + what + " array of shape (n, " + std::to_string(cols) +
                          "), " + found(obj));
  return a;
}

template <class Mat>
Mat float_rows(py::handle obj, const char* name) {
  constexpr int cols = Mat::ColsAtCompileTime;
  py::array a = checked(obj, name, cols, "f", "a float");
  // No copy when `a` already is C-contiguous float64; one conversion otherwise.
  auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d) throw py::error_already_set();
  Mat out(d.shape(0), cols);
  if (out.size() > 0) std::memcpy(out.data(), d.data(), sizeof(double) * static_cast<size_t>(out.size()));
  return out;
}

}  // namespace

orb::RowMat3d float_rows3(py::handle obj, const char* name) { return float_rows<orb::RowMat3d>(obj, name); }
orb::RowMat2d float_rows2(py::handle obj, const char* name) { return float_rows<orb::RowMat2d>(obj, name); }

orb::RowMat3i index_rows3(py::handle obj, const char* name) {
  py::array a = checked(obj, name, 3, "iu", "an integer");
  orb::RowMat3i out(a.shape(0), 3);
  if (out.size() == 0) return out;
  if (a.dtype().kind() == 'i' && a.itemsize() == 4) {
    auto d = py::array_t<int32_t, py::array::c_style | py::array::forcecast>::ensure(a);
    std::memcpy(out.data(), d.data(), sizeof(int32_t) * static_cast<size_t>(out.size()));
    return out;
  }
  auto d = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const int64_t* p = d.data();
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    if (p[i] < INT_MIN || p[i] > INT_MAX)
      throw orb::InputError(std::string(name) + ": index " + std::to_string(p[i]) + " at row " +
                            std::to_string(i / 3) + " does not fit a 32-bit vertex id");
    out.data()[i] = static_cast<int>(p[i]);
  }
  return out;
}

Eigen::Matrix2d matrix2(py::handle obj, const char* name) {
  py::array a = py::array::ensure(obj);
  const bool ok = a && a.ndim() == 2 && a.shape(0) == 2 && a.shape(1) == 2 && std::strchr("fiu", a.dtype().kind());
  if (!ok) throw orb::InputError(std::string(name) + ": expected a 2x2 array of numbers, " + found(obj));
  auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  Eigen::Matrix2d m;
  m << d.at(0, 0), d.at(0, 1), d.at(1, 0), d.at(1, 1);
  return m;
}

std::vector<int> int_list(py::handle obj, const char* name) {
  std::vector<int> out;
  if (obj.is_none()) return out;
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw orb::InputError(std::string(name) + ": expected a list of vertex ids, found " +
                          std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  py::sequence s = py::reinterpret_borrow<py::sequence>(obj);
  for (size_t i = 0; i < s.size(); ++i) {
    py::object v = s[i];
    if (py::isinstance<py::bool_>(v) || !PyIndex_Check(v.ptr()))
      throw orb::InputError(std::string(name) + "[" + std::to_string(i) + "]: expected a vertex id, found " +
                            std::string(py::repr(v)));
    const long long x = py::int_(v).cast<long long>();
    if (x < INT_MIN || x > INT_MAX)
      throw orb::InputError(std::string(name) + "[" + std::to_string(i) + "]: " + std::to_string(x) +
                            " does not fit a 32-bit vertex id");
    out.push_back(static_cast<int>(x));
  }
  return out;
}

}  // namespace orbpy
