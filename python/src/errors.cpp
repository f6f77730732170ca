// Python exception classes mirroring orb::Error and its subclasses (core/errors.h), with the same
// messages. orbifold.Error derives from Exception; each subclass also derives from the built-in
// exception a Python user would catch for it (IOError: OSError; MeshError, InputError,
// ConfigError: ValueError; SolverError, InternalError: RuntimeError).
#include <new>
#include "bindings.h"
#include "orbifold/core/errors.h"

namespace py = pybind11;

namespace orbpy {

namespace {

/// A new exception class orbifold.<name> with the given bases, added to the module.
py::object new_exception(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("orbifold.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!cls) throw py::error_already_set();
  py::object o = py::reinterpret_steal<py::object>(cls);
  m.attr(name) = o;
  return o;
}

// Owned by the module (set once at import, never freed: classes live as long as the interpreter).
PyObject* g_error = nullptr;
PyObject* g_io = nullptr;
PyObject* g_mesh = nullptr;
PyObject* g_input = nullptr;
PyObject* g_config = nullptr;
PyObject* g_solver = nullptr;
PyObject* g_internal = nullptr;

}  // namespace

void bind_errors(py::module_& m) {
  py::object base = new_exception(m, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                                  "Base of every error orbifold raises on purpose (C++ orb::Error).");
  auto sub = [&](const char* name, PyObject* builtin, const char* doc) {
    py::object c = new_exception(m, name, py::make_tuple(base, py::handle(builtin)), doc);
    return c.release().ptr();
  };
  g_io = sub("IOError", PyExc_OSError, "A file could not be read or written, or is malformed (orb::IOError).");
  g_mesh = sub("MeshError", PyExc_ValueError, "The mesh is unusable for the request (orb::MeshError).");
  g_input = sub("InputError", PyExc_ValueError,
                "Bad cone/corner list, group name, option value or array argument (orb::InputError).");
  g_config = sub("ConfigError", PyExc_ValueError, "Bad experiment/group JSON or options (orb::ConfigError).");
  g_solver = sub("SolverError", PyExc_RuntimeError, "Factorization or solve failed (orb::SolverError).");
  g_internal = sub("InternalError", PyExc_RuntimeError, "A broken internal invariant: a bug (orb::InternalError).");
  g_error = base.release().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const orb::IOError& e) {
      PyErr_SetString(g_io, e.what());
    } catch (const orb::MeshError& e) {
      PyErr_SetString(g_mesh, e.what());
    } catch (const orb::InputError& e) {
      PyErr_SetString(g_input, e.what());
    } catch (const orb::ConfigError& e) {
      PyErr_SetString(g_config, e.what());
    } catch (const orb::SolverError& e) {
      PyErr_SetString(g_solver, e.what());
    } catch (const orb::InternalError& e) {
      PyErr_SetString(g_internal, e.what());
    } catch (const orb::Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });
}

}  // namespace orbpy
