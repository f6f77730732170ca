#include "orbifold/analysis/refinement_study.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include "orbifold/analysis/comparison_methods.h"
#include "orbifold/analysis/geodesic_mask.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

bool RefinementOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (levels < 1 || levels > 8) return fail("levels must be in [1, 8] (each level has 4 times the faces), found " + std::to_string(levels));
  if (!(away_radius >= 0) || !std::isfinite(away_radius)) return fail("away_radius must be a finite number >= 0");
  return true;
}

double distance_modulo(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const std::vector<Isometry>& elements) {
  double best = std::numeric_limits<double>::infinity();
  for (const Isometry& g : elements) best = std::min(best, (p - g(q)).norm());
  return best;
}

namespace {

double mean_edge_length(const TriMesh& m) {
  const EdgeTopology t(m);
  double s = 0;
  for (const auto& e : t.edge_v) s += (m.V.row(e[0]) - m.V.row(e[1])).norm();
  return t.num_edges() ? s / t.num_edges() : 0;
}

double slope(const std::vector<double>& h, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    if (!(y[i] > 0) || !std::isfinite(y[i]) || !(h[i] > 0)) continue;
    const double x = std::log(h[i]), v = std::log(y[i]);
    sx += x, sy += v, sxx += x * x, sxy += x * v;
    ++n;
  }
  if (n < 2 || !(n * sxx - sx * sx > 0)) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string RefinementStudyResult::levels_csv() const {
  std::string s = "level,vertices,faces,h,mean_K,median_K,p95_K,max_K,mean_K_away,map_change_L2,map_change_Linf,seconds\n";
  char buf[512];
  for (const RefinementLevel& l : levels) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g\n", l.level, l.vertices, l.faces,
                  l.h, l.stats.K.weighted_mean, l.stats.K.median, l.stats.K.p95, l.stats.K.max,
                  l.stats.K_away.weighted_mean, l.map_change_L2, l.map_change_Linf, l.seconds);
    s += buf;
  }
  return s;
}

nlohmann::json RefinementStudyResult::to_json() const {
  nlohmann::json ls = nlohmann::json::array();
  for (const RefinementLevel& l : levels)
    ls.push_back({{"level", l.level}, {"vertices", l.vertices}, {"faces", l.faces}, {"h", l.h}, {"status", l.status},
                  {"conformal", l.stats.K.to_json()}, {"conformal_away", l.stats.K_away.to_json()},
                  {"area_distortion_mean", l.stats.area_distortion_mean}, {"flipped_faces", l.stats.flipped_faces},
                  {"map_change_L2", l.map_change_L2}, {"map_change_Linf", l.map_change_Linf}, {"seconds", l.seconds},
                  {"times", l.times.to_json()}});
  return {{"levels", ls},
          {"slopes", {{"mean_K_minus_1", number_or_null(slope_mean_K)},
                      {"mean_K_away_minus_1", number_or_null(slope_mean_K_away)},
                      {"map_change_L2", number_or_null(slope_map_change)}}},
          {"slopes_fit", "least squares of log(y) on log(h) over the levels with y > 0"}};
}

RefinementStudy::RefinementStudy(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                 const EmbedOptions& options, const RefinementOptions& ro)
    : mesh_(mesh), group_(group), marks_(marks), options_(options), ro_(ro), level_mesh_(mesh) {
  std::string why;
  if (!ro.valid(&why)) throw InputError("refinement study: " + why);
  radius_ = ro.away_radius * bounding_box_diagonal(mesh);
}

const RefinementLevel& RefinementStudy::run_level(int level, const RefinementLevelFn& each_level) {
  using Clock = std::chrono::steady_clock;
  if (level < refined_to_ || level > ro_.levels || (!levels_.empty() && levels_.back().level >= level))
    throw InputError("refinement study: level " + std::to_string(level) + " out of order or range (levels 0.." +
                     std::to_string(ro_.levels) + ", each once, in increasing order)");
  const auto t0 = Clock::now();
  // Ids 0..#V_input-1 stay the input's vertices at every level.
  for (; refined_to_ < level; ++refined_to_) level_mesh_ = subdivide(level_mesh_, ro_.subdivision).mesh;
  const EmbedResult r = embed(level_mesh_, group_, marks_, options_);
  const TriMesh& surface = r.mesh(level_mesh_);
  const TriMesh cut = cut_disk_mesh(level_mesh_, r);
  const std::vector<char> away = faces_away_from(surface, marks_, radius_);
  RefinementLevel L;
  L.level = level;
  L.vertices = surface.num_vertices();
  L.faces = surface.num_faces();
  L.h = mean_edge_length(surface);
  L.stats = map_statistics(cut.V, cut.F, r, away);
  L.status = to_string(r.status);
  L.times = r.times;
  const int n0 = mesh_.num_vertices();
  L.uv_input.resize(n0, 2);
  for (int v = 0; v < n0; ++v) L.uv_input.row(v) = r.uv.row(r.cut.reference_copy[v]);
  L.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (each_level) each_level(level, cut, r, L.stats);
  finest_tile_ = r.tile;
  levels_.push_back(std::move(L));
  return levels_.back();
}

RefinementStudyResult RefinementStudy::finish() const {
  RefinementStudyResult out;
  out.levels = levels_;
  if (out.levels.empty()) {
    out.slope_mean_K = out.slope_mean_K_away = out.slope_map_change = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  // Map change against the finest level, modulo the group of the finest tile.
  const int n0 = mesh_.num_vertices();
  const double diam = tile_diameter(finest_tile_);
  const std::vector<Isometry> elements = group_elements_near(finest_tile_, 2.0 * diam);
  const RefinementLevel& fine = out.levels.back();
  for (RefinementLevel& L : out.levels) {
    double sum2 = 0, worst = 0;
    for (int v = 0; v < n0; ++v) {
      const double d = distance_modulo(L.uv_input.row(v).transpose(), fine.uv_input.row(v).transpose(), elements) / diam;
      sum2 += d * d;
      worst = std::max(worst, d);
    }
    L.map_change_L2 = n0 ? std::sqrt(sum2 / n0) : 0;
    L.map_change_Linf = worst;
  }
  std::vector<double> h, k, ka, mc;
  for (const RefinementLevel& L : out.levels) {
    h.push_back(L.h);
    k.push_back(L.stats.K.weighted_mean - 1);
    ka.push_back(L.stats.K_away.count > 0 ? L.stats.K_away.weighted_mean - 1 : 0.0);
    mc.push_back(&L == &out.levels.back() ? 0.0 : L.map_change_L2);
  }
  out.slope_mean_K = slope(h, k);
  out.slope_mean_K_away = slope(h, ka);
  out.slope_map_change = slope(h, mc);
  return out;
}

RefinementStudyResult refinement_study(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                       const EmbedOptions& options, const RefinementOptions& ro,
                                       const RefinementLevelFn& each_level) {
  RefinementStudy study(mesh, group, marks, options, ro);
  for (int level = 0; level < study.num_levels(); ++level) study.run_level(level, each_level);
  return study.finish();
}

}  // namespace orb
