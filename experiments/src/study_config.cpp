#include "study_config.h"
#include "kind_parsing.h"
#include <cmath>
#include <filesystem>
#include "json_checks.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/mark_label.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb::detail {

StudyConfig parse_study_config(const json& j, const ExperimentSource& src, const std::vector<std::string>& extra_keys) {
  StudyConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  expect_object(j, "");
  std::vector<std::string> top = {"kind", "description", "mesh", "outputs", "away_radius", "histogram", "group",
                                  "group_file", "marks", "name"};
  for (const auto& k : extra_keys) top.push_back(k);
  check_known_keys(run_option_table(), j, "", top);
  read_header(j, c.name, c.description, &c.outputs);
  if (j.contains("mesh")) c.mesh = parse_mesh_source(j.at("mesh"), "mesh");
  if (j.contains("away_radius")) {
    const json& a = j.at("away_radius");
    if (!a.is_number() || !(a.get<double>() >= 0) || !std::isfinite(a.get<double>()))
      throw ConfigError("away_radius: expected a number >= 0 (a fraction of the bounding-box diagonal), found " + a.dump());
    c.away_radius = a.get<double>();
  }
  if (j.contains("histogram")) c.histogram = parse_histogram_settings(j.at("histogram"), "histogram");
  json run = json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "name") run[it.key()] = it.value();
  c.run.name = c.name;
  read_run_config(run, "", c.run);
  return c;
}

json study_config_json(const StudyConfig& c, const std::string& kind) {
  json j = run_config_json(c.run);
  j["kind"] = kind;
  j["name"] = c.name;
  j["description"] = c.description;
  j["mesh"] = mesh_source_json(c.mesh);
  j["outputs"] = write_options(output_option_table(), c.outputs);
  j["away_radius"] = c.away_radius;
  j["histogram"] = to_json(c.histogram);
  return j;
}

WallpaperGroup study_group(const StudyConfig& c) {
  return run_group(c.run, c.source_dir);
}

std::vector<int> study_marks(const StudyConfig& c, const TriMesh& mesh, const WallpaperGroup& g) {
  if (!c.run.marks.empty() || g.marks().empty()) return c.run.marks;
  check_topology(mesh, g);
  return suggest_marks(mesh, g);
}

std::vector<std::pair<Eigen::Vector2d, std::string>> mark_points(const WallpaperGroup& g, const EmbedResult& r,
                                                                 const RowMat2d& uv, const std::vector<int>& marks) {
  std::vector<std::pair<Eigen::Vector2d, std::string>> out;
  for (size_t k = 0; k < marks.size() && k < r.cut.mark_roles.size(); ++k) {
    const std::string label = mark_label(g.role(r.cut.mark_roles[k]));
    for (int c = 0; c < r.cut.cut.num_vertices(); ++c)
      if (r.cut.cut.orig[c] == marks[k]) out.push_back({Eigen::Vector2d(uv.row(c)), label});
  }
  return out;
}

}  // namespace orb::detail
