// Kind "refinement": a refinement convergence study (Fig 10, analysis/refinement_study.h).
//   {"kind": "refinement", "mesh": {...}, "group": "442", "marks": [..] | "auto", <run options>,
//    "levels": 3, "subdivision": "midpoint" | "loop", "away_radius": 0.05, "histogram": {...}}
// Writes levels.csv, convergence.png (log-log: mean_K - 1, mean_K_away - 1, map_change_L2
// against h), summary.json (levels and fitted slopes) and level<k>/ per level (study_outputs.h).
#include <cmath>
#include <cstdio>
#include "../json_checks.h"
#include "../study_config.h"
#include "orbifold/analysis/line_plot.h"
#include "orbifold/analysis/refinement_study.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

using nlohmann::json;

namespace orb {

namespace {

struct RefinementConfig {
  detail::StudyConfig study;
  RefinementOptions refine;
};

RefinementConfig parse_refinement_experiment(const json& j, const ExperimentSource& src) {
  RefinementConfig c;
  try {
    c.study = detail::parse_study_config(j, src, {"levels", "subdivision"});
    if (j.contains("levels")) {
      if (!j["levels"].is_number_integer()) throw ConfigError("levels: expected an integer, found " + j["levels"].dump());
      c.refine.levels = j["levels"].get<int>();
    }
    if (j.contains("subdivision")) {
      if (!j["subdivision"].is_string()) throw ConfigError("subdivision: expected midpoint or loop, found " + j["subdivision"].dump());
      try {
        c.refine.subdivision = subdivision_from_string(j["subdivision"].get<std::string>());
      } catch (const InputError& e) {
        throw ConfigError(std::string("subdivision: ") + e.what());
      }
    }
    c.refine.away_radius = c.study.away_radius;
    std::string why;
    if (!c.refine.valid(&why)) throw ConfigError(why);
  } catch (const ConfigError& e) {
    throw ConfigError(src.file + ": " + e.what());
  } catch (const json::exception& e) {
    throw ConfigError(src.file + ": " + e.what());
  }
  return c;
}

/// " (slope 1.23)" for a fitted log-log slope, "" if none.
std::string slope_label(double s) {
  if (!std::isfinite(s)) return "";
  char b[40];
  std::snprintf(b, sizeof b, " (slope %.2f)", s);
  return b;
}

class RefinementExperiment : public Experiment {
public:
  explicit RefinementExperiment(RefinementConfig c) : c_(std::move(c)), resolved_marks_(c_.study.run.marks) {}
  std::string kind() const override { return "refinement"; }
  std::string name() const override { return c_.study.name; }
  json resolved_json() const override {
    json j = detail::study_config_json(c_.study, "refinement");
    if (!resolved_marks_.empty()) j["marks"] = resolved_marks_;
    j["levels"] = c_.refine.levels;
    j["subdivision"] = to_string(c_.refine.subdivision);
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    const detail::StudyConfig& sc = c_.study;
    const TriMesh mesh = load_mesh_source(sc.mesh, sc.source_dir);
    const WallpaperGroup g = detail::study_group(sc);
    const std::vector<int> marks = detail::study_marks(sc, mesh, g);
    resolved_marks_ = marks;
    meta["mesh"] = {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}};
    RefinementStudy study(mesh, g, marks, sc.run.embed, c_.refine);
    double k_max = sc.histogram.k_max;
    // Each level's folder is written as soon as it is embedded; the histograms share the range
    // of the first level embedded (the coarsest, most distorted) unless k_max is given.
    bool have_range = false;
    const std::vector<RunRecord> records = run_each(
        dir, study.num_levels(), [](int level) { return "level" + std::to_string(level); },
        [&](int level, const std::string& run_dir) {
          RunRecord rec;
          const RefinementLevel& L = study.run_level(level, [&](int, const TriMesh& cut, const EmbedResult& r,
                                                                const MapStatistics& s) {
            if (!have_range) k_max = histogram_k_max(sc.histogram, {&s}), have_range = true;
            StudyPicture pic;
            pic.title = "level " + std::to_string(level) + ": " + std::to_string(r.cut.cut.F.rows()) + " faces, mean K " +
                        std::to_string(s.K.weighted_mean).substr(0, 6);
            for (const auto& v : r.tile.vertices) pic.outline.push_back(v.pos);
            pic.marks = detail::mark_points(g, r, r.uv, marks);
            write_study_outputs(run_dir, cut, r, s, pic, conformal_histogram(s, sc.histogram.bins, k_max),
                                sc.histogram.log_counts, sc.outputs, r.to_json(), {{"level", level}, {"marks", marks}});
            rec.status = to_string(r.status);
            rec.message = r.message;
            rec.exit_code = r.usable() ? 0 : 4;
            rec.extra = {{"faces", r.cut.cut.F.rows()}, {"mean_K", s.K.weighted_mean}};
          });
          rec.seconds = L.seconds;
          return rec;
        },
        [](int level) { return json{{"level", level}}; }, progress);
    const RefinementStudyResult res = study.finish();
    write_text_file_atomic(dir + "/levels.csv", res.levels_csv());
    json written = {"levels.csv", "summary.json"};
    if (sc.outputs.png && res.levels.size() >= 2) {
      LineSeries k{"mean_K - 1" + slope_label(res.slope_mean_K), {}, {}},
          ka{"mean_K_away - 1" + slope_label(res.slope_mean_K_away), {}, {}},
          mc{"map_change_L2" + slope_label(res.slope_map_change), {}, {}};
      const int m = static_cast<int>(res.levels.size());
      for (LineSeries* s : {&k, &ka, &mc}) s->x.resize(m), s->y.resize(m);
      for (int i = 0; i < m; ++i) {
        const RefinementLevel& L = res.levels[static_cast<size_t>(i)];
        k.x[i] = ka.x[i] = mc.x[i] = L.h;
        k.y[i] = L.stats.K.weighted_mean - 1;
        ka.y[i] = L.stats.K_away.weighted_mean - 1;
        mc.y[i] = i + 1 < m ? L.map_change_L2 : 0;  // the finest level is the reference (left out)
      }
      LinePlotOptions lo;
      lo.title = sc.name + ": " + to_string(c_.refine.subdivision) + " refinement, " + g.conway;
      lo.x_label = "h (mean edge length)";
      write_line_plot_png({k, ka, mc}, lo, dir + "/convergence.png");
      written.push_back("convergence.png");
    }
    json summary = res.to_json();
    summary["kind"] = "refinement";
    summary["name"] = sc.name;
    summary["group"] = g.conway;
    summary["marks"] = marks;
    summary["subdivision"] = to_string(c_.refine.subdivision);
    summary["away_radius"] = sc.away_radius;
    summary["away_distance"] = "Dijkstra on the mesh edges from the marks (an upper bound of the geodesic distance)";
    summary["map_change"] = "RMS / max over the input's vertices of the distance to the finest map modulo the group, "
                            "relative to the tile diameter";
    json failed = json::array();
    for (const RunRecord& r : records)
      if (r.status == "error") failed.push_back({{"level", r.name}, {"message", r.message}});
    summary["levels_failed"] = failed;  // left out of levels.csv, the slopes and the plot
    summary["symbolic_analysis"] = "not shared between levels (each level is a new sparsity pattern); "
                                   "per level one analysis, reused by any re-solve (levels[].times)";
    summary["git_revision"] = git_revision();
    summary["outputs"] = {{"written", written}};
    write_text_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
    return records;
  }

private:
  RefinementConfig c_;
  std::vector<int> resolved_marks_;
};

}  // namespace

ExperimentKind refinement_kind() {
  return {"refinement", "one mesh refined N times (midpoint or Loop), embedded per level: convergence of K and of the map",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new RefinementExperiment(parse_refinement_experiment(j, src)));
          }};
}

}  // namespace orb
