// summary.json of a sweep table: pass rates, distortion over the dataset, time against size.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <Eigen/Core>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/experiments/sweep.h"

using nlohmann::json;

namespace orb {

namespace {

json stats_json(const std::vector<double>& v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) x[static_cast<Eigen::Index>(i)] = v[i];
  const MeasureStats s = measure_stats(x);
  return {{"count", s.count}, {"nonfinite", s.nonfinite}, {"mean", s.mean}, {"median", s.median},
          {"p95", s.p95},     {"min", s.min},             {"max", s.max}};
}

/// The part of an error message that names its kind: up to the first ':' or '(' (or 60 characters).
std::string error_kind(const std::string& e) {
  std::string k = e.substr(0, std::min(e.find_first_of(":("), static_cast<size_t>(60)));
  while (!k.empty() && k.back() == ' ') k.pop_back();
  return k;
}

json block(const std::vector<const SweepRow*>& rows) {
  std::map<std::string, int> status;
  std::vector<double> mean_k, max_k, secs_per_kface;
  double seconds = 0;
  for (const SweepRow* r : rows) {
    ++status[r->status];
    seconds += r->seconds;
    if (r->status == "ok") {
      mean_k.push_back(r->mean_K);
      max_k.push_back(r->max_K);
    }
    if (r->faces > 0 && r->status != "error") secs_per_kface.push_back(r->seconds / (r->faces / 1000.0));
  }
  const int ok = status.count("ok") ? status.at("ok") : 0;
  return {{"rows", rows.size()},
          {"status_counts", status},
          {"ok", ok},
          {"pass_rate", rows.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(rows.size())},
          {"mean_K_over_ok", stats_json(mean_k)},
          {"max_K_over_ok", stats_json(max_k)},
          {"seconds_total", seconds},
          {"seconds_per_1000_faces", stats_json(secs_per_kface)}};
}

}  // namespace

json sweep_summary(const std::vector<SweepRow>& rows) {
  std::vector<const SweepRow*> all;
  std::map<int, std::pair<std::string, std::vector<const SweepRow*>>> by_run;
  std::set<std::string> meshes;
  std::map<std::string, int> errors, groups;
  for (const auto& r : rows) {
    all.push_back(&r);
    auto& e = by_run[r.run_index];
    e.first = r.run;
    e.second.push_back(&r);
    meshes.insert(r.mesh);
    if (r.status == "error") ++errors[error_kind(r.error)];
    if (!r.group.empty()) ++groups[r.group];
  }
  json j = block(all);
  j["meshes"] = meshes.size();
  j["errors_by_kind"] = errors;
  j["groups_used"] = groups;
  json runs = json::array();
  for (const auto& kv : by_run) {
    json b = block(kv.second.second);
    b["run"] = kv.second.first;
    runs.push_back(b);
  }
  j["runs"] = runs;
  // The slowest rows (time against size is in sweep.png).
  std::vector<const SweepRow*> slow = all;
  std::sort(slow.begin(), slow.end(), [](const SweepRow* a, const SweepRow* b) { return a->seconds > b->seconds; });
  json top = json::array();
  for (size_t i = 0; i < slow.size() && i < 5; ++i)
    top.push_back({{"mesh", slow[i]->mesh}, {"run", slow[i]->run}, {"faces", slow[i]->faces}, {"seconds", slow[i]->seconds}});
  j["slowest"] = top;
  return j;
}

}  // namespace orb
