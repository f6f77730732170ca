#pragma once
// Running the methods of comparison_methods.h on one mesh, as `orbifold compare` (kind "compare")
// and orbifold.compare (Python) do: the orbifold embedding first, its cut disk, the faces away
// from the marks; then each method on that disk with its timing, statistics and outline.
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/comparison_methods.h"
#include "orbifold/analysis/map_statistics.h"

namespace orb {

/// What every compared method shares.
struct ComparisonSetup {
  EmbedResult orbifold;         ///< the orbifold run (its cut is every method's domain)
  double orbifold_seconds = 0;  ///< wall time of that embed
  TriMesh cut;                  ///< cut_disk_mesh(mesh, orbifold)
  double away_radius = 0;       ///< mesh units: away_fraction x the bounding-box diagonal of the embedded mesh
  std::vector<char> away;       ///< #F: faces farther than away_radius from every mark (faces_away_from)
};

/// Embeds (mesh, group, marks, options) and prepares the cut disk. away_fraction >= 0. Throws
/// InputError for a negative away_fraction, and as embed() does.
ComparisonSetup comparison_setup(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                 const EmbedOptions& options, double away_fraction);

/// One method's map of the setup's cut disk.
struct ComparedMethod {
  std::string name;
  MethodResult result;                  ///< never null; uv / uv_faces index setup.cut ("orbifold": points at setup.orbifold)
  MapStatistics stats;                  ///< map_statistics on setup.cut with setup.away
  std::vector<Eigen::Vector2d> outline; ///< the method's domain outline (may be empty)
  double seconds = 0;                   ///< the method's own time; "orbifold": the whole embed
};

/// Runs the method named `name` (find_comparison_method: InputError listing the names) with the
/// arguments the setup was made with. Throws what the method throws.
ComparedMethod run_compared_method(const std::string& name, const TriMesh& mesh, const WallpaperGroup& group,
                                   const std::vector<int>& marks, const EmbedOptions& options,
                                   const ComparisonSetup& setup);

}  // namespace orb
