// One run of an embed experiment: group, marks and the run options of run_option_table().
#include "json_checks.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/embeddings/option_table.h"

using nlohmann::json;

namespace orb {

const std::vector<std::string>& run_config_keys() {
  static const std::vector<std::string> k = {"name", "group", "group_file", "marks"};
  return k;
}

void read_run_config(const json& o, const std::string& path, RunConfig& r) {
  using namespace detail;
  read_string(o, path, "name", r.name);
  read_string(o, path, "group", r.group);
  read_string(o, path, "group_file", r.group_file);
  if (o.contains("group") && o.contains("group_file"))
    throw ConfigError(key_path(path, "group_file") + ": give either \"group\" or \"group_file\", not both");
  if (o.contains("group")) r.group_file.clear();
  if (o.contains("marks")) {
    const json& m = o.at("marks");
    r.marks.clear();
    if (m.is_string() && m.get<std::string>() == "auto") {
    } else if (m.is_array()) {
      for (size_t i = 0; i < m.size(); ++i) {
        if (!m[i].is_number_integer())
          throw ConfigError(key_path(path, "marks") + "[" + std::to_string(i) + "]: expected a vertex id, found " + m[i].dump());
        r.marks.push_back(m[i].get<int>());
      }
    } else {
      throw ConfigError(key_path(path, "marks") + ": expected a list of vertex ids or \"auto\", found " + m.dump());
    }
  }
  read_options(run_option_table(), o, path, r.embed);
  std::string why;
  if (!r.embed.valid(&why)) throw ConfigError((path.empty() ? std::string("options") : path) + ": " + why);
  if (r.group_file.empty()) {
    try {
      find_group(r.group);
    } catch (const InputError& e) {
      throw ConfigError(key_path(path, "group") + ": " + e.what());
    }
  }
}

json run_config_json(const RunConfig& r) {
  json j = {{"name", r.name}};
  if (r.group_file.empty()) j["group"] = r.group;
  else j["group_file"] = r.group_file;
  if (r.marks.empty()) j["marks"] = "auto";
  else j["marks"] = r.marks;
  const json opts = write_options(run_option_table(), r.embed);
  for (auto it = opts.begin(); it != opts.end(); ++it) j[it.key()] = it.value();
  return j;
}

}  // namespace orb
