// Kind "compare": one mesh, one group and marks, several parameterization methods of the same cut
// disk (analysis/comparison_methods.h) side by side (Figs 8, 11, 12).
//   {"kind": "compare", "mesh": {...}, "group": "442", "marks": [..] | "auto", <run options>,
//    "methods": ["orbifold", "fixed-square", "fixed-circle"], "away_radius": 0.05,
//    "histogram": {"bins": 40, "k_max": 0, "log_counts": false}, "outputs": {...}}
// Writes compare.csv (one row per method), histograms.png / .csv (every method's K histogram
// overlaid, same bins), summary.json and one folder per method (map_outputs.h).
#include <algorithm>
#include <cstdio>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "../study_config.h"
#include "orbifold/analysis/comparison_methods.h"
#include "orbifold/analysis/method_comparison.h"
#include "orbifold/analysis/histogram_plot.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

using nlohmann::json;

namespace orb {

namespace {

struct CompareConfig {
  detail::StudyConfig study;
  std::vector<std::string> methods = default_comparison_methods();
};

CompareConfig parse_compare_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  CompareConfig c;
  return with_file_name(src, [&] {
    c.study = parse_study_config(j, src, {"methods"});
    if (j.contains("methods")) {
      const json& m = j.at("methods");
      if (!m.is_array() || m.empty()) throw ConfigError("methods: expected a non-empty list of method names");
      c.methods.clear();
      std::set<std::string> seen;
      for (size_t i = 0; i < m.size(); ++i) {
        const std::string path = "methods[" + std::to_string(i) + "]";
        if (!m[i].is_string()) throw ConfigError(path + ": expected a method name, found " + m[i].dump());
        const std::string name = m[i].get<std::string>();
        try {
          find_comparison_method(name);
        } catch (const InputError& e) {
          throw ConfigError(path + ": " + e.what());
        }
        if (!seen.insert(name).second) throw ConfigError(path + ": method '" + name + "' listed twice");
        c.methods.push_back(name);
      }
    }
    return c;
  });
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

class CompareExperiment : public Experiment {
public:
  explicit CompareExperiment(CompareConfig c) : c_(std::move(c)), resolved_marks_(c_.study.run.marks) {}
  std::string kind() const override { return "compare"; }
  std::string name() const override { return c_.study.name; }
  json resolved_json() const override {
    json j = detail::study_config_json(c_.study, "compare");
    if (!resolved_marks_.empty()) j["marks"] = resolved_marks_;
    j["methods"] = c_.methods;
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    const detail::StudyConfig& sc = c_.study;
    const TriMesh mesh = load_mesh_source(sc.mesh, sc.source_dir);
    const WallpaperGroup g = detail::study_group(sc);
    const std::vector<int> marks = detail::study_marks(sc, mesh, g);
    resolved_marks_ = marks;
    meta["mesh"] = {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}};
    // Every method maps the orbifold run's cut disk: the orbifold embedding comes first.
    const ComparisonSetup setup = comparison_setup(mesh, g, marks, sc.run.embed, sc.away_radius);
    const EmbedResult& orb = setup.orbifold;
    const TriMesh& cut = setup.cut;
    const double radius = setup.away_radius;
    const std::vector<char>& away = setup.away;

    struct Done {
      std::string name;
      RunRecord rec;
      MethodResult result;
      MapStatistics stats;
      double seconds = 0;
      bool ok = false;
      std::vector<Eigen::Vector2d> outline;
    };
    std::vector<Done> done;
    for (const std::string& name : c_.methods) {
      Done d;
      d.name = name;
      d.rec = run_guarded(name, [&] {
        ComparedMethod c = run_compared_method(name, mesh, g, marks, sc.run.embed, setup);
        d.result = std::move(c.result);
        d.seconds = c.seconds;
        d.stats = std::move(c.stats);
        d.outline = std::move(c.outline);
        d.ok = true;
        RunRecord r;
        r.status = to_string(d.result->status);
        r.message = d.result->message;
        r.exit_code = d.result->usable() ? 0 : 4;
        return r;
      });
      done.push_back(std::move(d));
    }
    std::vector<const MapStatistics*> stats;
    for (const Done& d : done) if (d.ok) stats.push_back(&d.stats);
    const double k_max = histogram_k_max(sc.histogram, stats);

    std::string csv = "method,status,seconds,mean_K,median_K,p95_K,max_K,flips,area_distortion_mean\n";
    std::vector<HistogramSeries> series;
    json methods = json::array();
    std::vector<RunRecord> records;
    const int n = static_cast<int>(done.size());
    for (int i = 0; i < n; ++i) {
      Done& d = done[static_cast<size_t>(i)];
      const std::string mdir = dir + "/" + d.name;
      if (d.ok) {
        // Writing the folder can fail too (a picture, the disk): that makes the method's record an error.
        const RunRecord w = run_guarded(d.name, [&] {
          const Histogram h = conformal_histogram(d.stats, sc.histogram.bins, k_max);
          series.push_back({d.name, h});
          StudyPicture pic;
          pic.title = d.name + " (" + g.conway + "), mean K " + num(d.stats.K.weighted_mean).substr(0, 6);
          pic.outline = d.outline;
          pic.marks = detail::mark_points(g, orb, d.result->uv, marks);
          json record = d.result->to_json();
          write_study_outputs(mdir, cut, *d.result, d.stats, pic, h, sc.histogram.log_counts, sc.outputs, record,
                            {{"compare_method", d.name}, {"seconds", d.seconds}, {"marks", marks},
                             {"away_radius", sc.away_radius}});
          return RunRecord{};
        });
        if (w.status == "error") d.rec = w, d.ok = false;
      }
      const MeasureStats& K = d.stats.K;
      csv += d.name + "," + d.rec.status + "," + (d.ok ? num(d.seconds) : "") + ",";
      csv += d.ok ? num(K.weighted_mean) + "," + num(K.median) + "," + num(K.p95) + "," + num(K.max) + "," +
                        std::to_string(d.stats.flipped_faces) + "," + num(d.stats.area_distortion_mean)
                  : std::string(",,,,,");
      csv += "\n";
      json mj = {{"method", d.name}, {"status", d.rec.status}, {"message", d.rec.message}};
      if (d.ok) {
        mj["seconds"] = d.seconds;
        mj["statistics"] = {{"conformal", K.to_json()}, {"conformal_away", d.stats.K_away.to_json()},
                            {"area_distortion_mean", d.stats.area_distortion_mean}, {"flipped_faces", d.stats.flipped_faces}};
        d.rec.extra = {{"mean_K", K.weighted_mean}, {"max_K", K.max}, {"flips", d.stats.flipped_faces}};
      } else {
        write_error_summary(mdir, d.name, d.rec.message, d.rec.exit_code, {{"compare_method", d.name}});
      }
      methods.push_back(mj);
      if (d.ok) d.rec.seconds = d.seconds;  // the method's own time, not the folder's writing
      records.push_back(d.rec);
      if (progress) progress(i, n, d.rec);
    }
    write_text_file_atomic(dir + "/compare.csv", csv);
    json written = {"compare.csv", "summary.json"};
    if (!series.empty()) {
      write_text_file_atomic(dir + "/histograms.csv", histogram_csv(series));
      written.push_back("histograms.csv");
      if (sc.outputs.png) {
        HistogramPlotOptions ho;
        ho.log_counts = sc.histogram.log_counts;
        ho.title = sc.name + ": conformal distortion per method (" + g.conway + ")";
        write_histogram_png(series, ho, dir + "/histograms.png");
        written.push_back("histograms.png");
      }
    }
    json summary = {{"kind", "compare"}, {"name", sc.name}, {"group", g.conway}, {"marks", marks},
                    {"away_radius", sc.away_radius}, {"away_radius_mesh_units", radius},
                    {"away_faces", static_cast<int>(std::count(away.begin(), away.end(), 1))},
                    {"away_distance", "Dijkstra on the mesh edges from the marks (an upper bound of the geodesic distance)"},
                    {"histogram", {{"bins", sc.histogram.bins}, {"k_lo", 1.0}, {"k_max", k_max}}},
                    {"methods", methods}, {"git_revision", git_revision()}, {"outputs", {{"written", written}}}};
    write_text_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
    return records;
  }

private:
  CompareConfig c_;
  std::vector<int> resolved_marks_;
};

}  // namespace

ExperimentKind compare_kind() {
  return {"compare", "one mesh, group and marks: parameterization methods of the same cut disk side by side",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new CompareExperiment(parse_compare_experiment(j, src)));
          }};
}

}  // namespace orb
