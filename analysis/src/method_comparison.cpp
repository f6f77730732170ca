#include "orbifold/analysis/method_comparison.h"
#include <chrono>
#include "orbifold/analysis/geodesic_mask.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

ComparisonSetup comparison_setup(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                 const EmbedOptions& options, double away_fraction) {
  if (!(away_fraction >= 0))
    throw InputError("away_radius: expected a number >= 0 (a fraction of the bounding-box diagonal), found " +
                     std::to_string(away_fraction));
  ComparisonSetup s;
  const auto t0 = Clock::now();
  s.orbifold = embed(mesh, group, marks, options);
  s.orbifold_seconds = seconds_since(t0);
  const TriMesh& surface = s.orbifold.mesh(mesh);
  s.cut = cut_disk_mesh(mesh, s.orbifold);
  s.away_radius = away_fraction * bounding_box_diagonal(surface);
  s.away = faces_away_from(surface, marks, s.away_radius);
  return s;
}

ComparedMethod run_compared_method(const std::string& name, const TriMesh& mesh, const WallpaperGroup& group,
                                   const std::vector<int>& marks, const EmbedOptions& options,
                                   const ComparisonSetup& setup) {
  const ComparisonMethod& m = find_comparison_method(name);
  const MethodInput in{mesh, group, marks, options, setup.orbifold, setup.cut};
  ComparedMethod c;
  c.name = name;
  const auto t0 = Clock::now();
  c.result = m.run(in);
  ORB_ASSERT(c.result != nullptr, "comparison method " + name + " returned no result");
  c.seconds = seconds_since(t0) + (name == "orbifold" ? setup.orbifold_seconds : 0);
  c.stats = map_statistics(setup.cut.V, setup.cut.F, *c.result, setup.away);
  if (m.outline) c.outline = m.outline(in, *c.result);
  return c;
}

}  // namespace orb
