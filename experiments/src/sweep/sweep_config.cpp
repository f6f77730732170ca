// Sweep configuration: validity, the automatic group per topology, the options hash, the names
// a sweep folder holds.
#include <cmath>
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/sweep.h"
#include "orbifold/experiments/sweep_journal.h"

namespace orb {

const char* auto_group_name(SurfaceType t) {
  switch (t) {
    case SurfaceType::Sphere: return "442";
    case SurfaceType::Disk: return "*2222";
    case SurfaceType::Torus: return "o";
    case SurfaceType::Annulus: return "**";
    case SurfaceType::MobiusBand: return "*x";
    case SurfaceType::KleinBottle: return "xx";
    case SurfaceType::ProjectivePlane: return "22x";
    case SurfaceType::Other: return nullptr;
  }
  return nullptr;
}

bool SweepConfig::valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (inputs.empty()) return fail("inputs: no inputs (expected a folder, a glob, a mesh file or a list file)");
  if (runs.empty()) return fail("runs: no runs");
  if (jobs < 1 || jobs > 1024) return fail("jobs: expected 1..1024, found " + std::to_string(jobs));
  if (max_meshes < 0) return fail("max_meshes: expected >= 0 (0 = no limit), found " + std::to_string(max_meshes));
  std::string w;
  if (!shard.valid(&w)) return fail(w);
  if (!outputs.valid(&w)) return fail("outputs: " + w);
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunConfig& r = runs[i];
    if (!r.embed.valid(&w)) return fail("runs[" + std::to_string(i) + "]: " + w);
    if (r.name.empty() || r.name.find('/') != std::string::npos || r.name == "." || r.name == "..")
      return fail("runs[" + std::to_string(i) + "].name: '" + r.name + "' cannot name a folder");
    for (size_t k = 0; k < i; ++k)
      if (runs[k].name == r.name) return fail("runs[" + std::to_string(i) + "].name: duplicate run name '" + r.name + "'");
  }
  return true;
}

std::string sweep_options_hash(const RunConfig& r, bool repair) {
  nlohmann::json j = run_config_json(r);
  j.erase("name");  // the run name is part of the key already
  j["repair"] = repair;
  return hex64(fnv1a64(j.dump()));
}

const std::vector<std::string>& sweep_folder_names() {
  static const std::vector<std::string> n = {kSweepJournalName, "sweep.csv", "summary.json", "sweep.png",
                                             "config.resolved.json", "meta.json", "meshes/"};
  return n;
}

}  // namespace orb
