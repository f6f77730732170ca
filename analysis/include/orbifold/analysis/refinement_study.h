#pragma once
// Refinement convergence study (Fig 10): the mesh refined N times (midpoint or Loop, vertex ids
// kept so the marks stay the same vertices), embedded at every level with the same group, marks
// and options; per level the statistics of K (all faces, and the faces away from the marks) and
// the change of the map against the finest level's at the input's vertices, measured modulo the
// group (the nearest image under the group, as different levels may cut differently).
// Symbolic analysis: every level is a new sparsity pattern (4x the unknowns), so none is shared
// between levels; within a level embed() analyzes once and every re-solve (shape fix, AMG
// fall-back) reuses it. Each level's analyze / factorize / solve seconds are reported.
#include <functional>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/map_statistics.h"
#include "orbifold/core/subdivision.h"
#include "orbifold/embeddings/embed.h"

namespace orb {

struct RefinementOptions {
  int levels = 3;                                ///< refinements: levels 0 (the input) .. levels
  Subdivision subdivision = Subdivision::Midpoint;
  double away_radius = 0.05;                     ///< K_away: faces farther than this fraction of the input's bounding-box diagonal from every mark
  bool valid(std::string* why) const;            ///< levels in [1, 8], away_radius >= 0
};

struct RefinementLevel {
  int level = 0, vertices = 0, faces = 0;
  double h = 0;                 ///< mean edge length of the level's mesh (mesh units)
  MapStatistics stats;          ///< K (area-weighted), K_away, ...
  /// RMS and max over the input's vertices of the distance to the finest level's map modulo the
  /// group, relative to the finest tile's diameter (0 at the finest level).
  double map_change_L2 = 0, map_change_Linf = 0;
  double seconds = 0;           ///< refinement + embedding + measurement of this level
  StageTimes times;             ///< the embedding's stages (analyze, factorize, solve, ...)
  std::string status;           ///< the embedding's status
  RowMat2d uv_input;            ///< #V_input by 2: each input vertex's UV (its reference copy)
};

struct RefinementStudyResult {
  std::vector<RefinementLevel> levels;  ///< the levels that were embedded, coarsest first
  /// Least-squares slopes of log(y) against log(h) over the levels with y > 0 (NaN with fewer
  /// than two): y = mean_K - 1, mean_K_away - 1, map_change_L2 (the finest level left out).
  double slope_mean_K = 0, slope_mean_K_away = 0, slope_map_change = 0;
  /// `level,vertices,faces,h,mean_K,median_K,p95_K,max_K,mean_K_away,map_change_L2,map_change_Linf,seconds`
  std::string levels_csv() const;
  nlohmann::json to_json() const;  ///< levels (without the UVs) and the slopes (null if NaN)
};

/// Called after each level is embedded: level, the cut disk mesh (as embedded: refined, chords
/// split), the embedding and its statistics on the cut disk mesh.
using RefinementLevelFn =
    std::function<void(int level, const TriMesh& cut_mesh, const EmbedResult& r, const MapStatistics& s)>;

/// The study level by level (a kind runs each level guarded: a failed level leaves the others).
class RefinementStudy {
public:
  /// Throws InputError (bad options). The marks are checked by the first embedding.
  RefinementStudy(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                  const EmbedOptions& options, const RefinementOptions& ro);
  int num_levels() const { return ro_.levels + 1; }
  /// Refines to `level` (levels in increasing order, each once; the refinement does not depend
  /// on the embeddings) and embeds it; the level is kept for finish(). Throws as embed().
  const RefinementLevel& run_level(int level, const RefinementLevelFn& each_level = {});
  /// Map change against the finest level embedded (modulo the group of its tile) and slopes.
  RefinementStudyResult finish() const;
private:
  TriMesh mesh_;
  WallpaperGroup group_;
  std::vector<int> marks_;
  EmbedOptions options_;
  RefinementOptions ro_;
  double radius_ = 0;
  TriMesh level_mesh_;
  int refined_to_ = 0;
  std::vector<RefinementLevel> levels_;
  Tile finest_tile_;
};

/// Every level in order, then finish(). Throws InputError (bad options, marks), MeshError,
/// SolverError as embed does.
RefinementStudyResult refinement_study(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                       const EmbedOptions& options, const RefinementOptions& ro,
                                       const RefinementLevelFn& each_level = {});

/// The distance of p to the nearest of g(q) over the elements: min_g |p - g(q)|.
double distance_modulo(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const std::vector<Isometry>& elements);

}  // namespace orb
