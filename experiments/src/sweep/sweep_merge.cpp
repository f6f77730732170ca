// sweep-merge: the tables of several sweep folders (shards) as one.
#include <filesystem>
#include <map>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/in_place_folder.h"
#include "orbifold/experiments/sweep.h"
#include "orbifold/experiments/sweep_journal.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

std::vector<SweepRow> merge_sweep_rows(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("sweep-merge: no sweep folders given");
  std::map<std::pair<std::string, std::string>, std::pair<SweepRow, std::string>> merged;
  for (const auto& d : dirs) {
    const std::string path = (fs::path(d) / kSweepJournalName).string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw InputError(d + ": holds no sweep (no " + std::string(kSweepJournalName) + ")");
    for (auto& r : latest_sweep_rows(read_sweep_journal(path))) {
      const auto k = std::make_pair(r.mesh, r.run);
      const auto it = merged.find(k);
      if (it == merged.end()) {
        merged.emplace(k, std::make_pair(std::move(r), d));
      } else if (it->second.first.key() != r.key()) {
        throw InputError(r.mesh + " (run " + r.run + "): in " + it->second.second + " and in " + d +
                         " with different mesh contents or options; merge sweeps of one configuration");
      }
    }
  }
  std::vector<SweepRow> rows;
  for (auto& kv : merged) rows.push_back(std::move(kv.second.first));
  sort_sweep_rows(rows);
  return rows;
}

std::vector<SweepRow> merge_sweeps(const std::vector<std::string>& dirs, const std::string& out, bool force) {
  const fs::path o = fs::absolute(out).lexically_normal();
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::absolute(d).lexically_normal() == o || fs::equivalent(d, out, ec))
      throw InputError("sweep-merge: --out " + out + " is one of the folders merged; choose another output folder");
  }
  const std::vector<SweepRow> rows = merge_sweep_rows(dirs);
  InPlaceFolder folder(out, force, sweep_folder_names());
  const std::string dir = folder.path();
  {
    SweepJournal lock(dir + "/" + kSweepJournalName);  // refuses a sweep writing there now
    std::string text;
    for (const auto& r : rows) text += sweep_row_to_json(r).dump() + "\n";
    write_text_file_atomic(dir + "/" + kSweepJournalName, text);
  }
  write_text_file_atomic(dir + "/sweep.csv", sweep_csv(rows));
  nlohmann::json summary = sweep_summary(rows);
  summary["merged_from"] = dirs;
  write_text_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  write_sweep_picture(rows, dir + "/sweep.png", "merged sweep (" + std::to_string(dirs.size()) + " folders)");
  const nlohmann::json meta = {{"kind", "sweep-merge"}, {"merged_from", dirs}, {"rows", rows.size()},
                               {"git_revision", git_revision()}, {"version", version_string()}};
  write_text_file_atomic(dir + "/meta.json", meta.dump(2) + "\n");
  return rows;
}

}  // namespace orb
