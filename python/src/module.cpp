// orbifold._orbifold: the compiled part of the Python package `orbifold` (python/orbifold/).
#include "bindings.h"
#include "orbifold/experiments/version.h"

PYBIND11_MODULE(_orbifold, m) {
  m.doc() = "Orbifold Tutte embeddings onto the 17 wallpaper groups (compiled part of the orbifold package)";
  orbpy::bind_errors(m);
  orbpy::bind_mesh(m);
  orbpy::bind_groups(m);
  orbpy::bind_embed(m);
  orbpy::bind_analysis(m);
  orbpy::bind_applications(m);
  orbpy::bind_render(m);
  orbpy::bind_experiments(m);
  m.attr("__version__") = orb::version_string();
  m.attr("git_revision") = orb::git_revision();
}
