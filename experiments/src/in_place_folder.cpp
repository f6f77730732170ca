#include "orbifold/experiments/in_place_folder.h"
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

InPlaceFolder::InPlaceFolder(const std::string& target, bool force, const std::vector<std::string>& names) {
  if (target.empty()) throw InputError("output folder: empty name");
  fs::path t = fs::absolute(fs::path(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  if (t == t.root_path()) throw InputError(target + ": cannot write into the root folder");
  target_ = t.string();
  std::set<std::string> files, dirs;
  for (const auto& n : names) {
    ORB_ASSERT(!n.empty() && n.front() != '/' && n.find("..") == std::string::npos, "in-place name must be relative");
    if (n.back() == '/') dirs.insert(n.substr(0, n.size() - 1));
    else files.insert(n);
  }
  std::error_code ec;
  if (fs::exists(fs::symlink_status(t, ec))) {
    if (!fs::is_directory(fs::status(t, ec)))
      throw InputError(target_ + ": exists and is not a folder (choose another output folder)");
    const fs::path manifest = t / kManifestName;
    bool had_manifest = false;
    std::set<std::string> ours, our_dirs;
    if (fs::exists(manifest)) {
      nlohmann::json j;
      try {
        std::ifstream in(manifest);
        j = nlohmann::json::parse(in);
        for (const auto& f : j.at("files")) ours.insert(f.get<std::string>());
        if (j.contains("dirs"))
          for (const auto& d : j.at("dirs")) our_dirs.insert(d.get<std::string>());
        had_manifest = true;
      } catch (const std::exception&) {
        if (!force)
          throw InputError(target_ + ": its " + kManifestName + " is unreadable, so orbifold cannot tell which files "
                           "it wrote there; choose another output folder or pass --force");
      }
      if (had_manifest && !j.value("in_place", false))
        throw InputError(target_ + ": holds another kind of orbifold output (not a sweep); choose another output folder");
      resumed_ = had_manifest;
    }
    for (auto it = fs::directory_iterator(t, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const std::string rel = it->path().filename().string();
      if (rel == kManifestName) continue;
      const bool is_dir = it->is_directory(ec);
      const bool claimed = is_dir ? dirs.count(rel) > 0 : files.count(rel) > 0;
      const bool written = had_manifest && (is_dir ? our_dirs.count(rel) > 0 : ours.count(rel) > 0);
      if (written) continue;
      if (rel.size() > 4 && rel.compare(rel.size() - 4, 4, ".tmp") == 0 && files.count(rel.substr(0, rel.size() - 4)) &&
          had_manifest)
        continue;  // a temp file of one of ours, left by a killed run
      if (claimed)
        throw IOError((t / rel).string() + ": exists and orbifold did not write it (not in " + kManifestName +
                      "); nothing was written. Move it away or choose another output folder");
      ++foreign_entries_;
    }
    if (!had_manifest && foreign_entries_ > 0 && !force)
      throw InputError(target_ + ": folder is not empty and holds no orbifold output (no " + kManifestName +
                       "); orbifold never writes into a folder of other files. Choose another output folder, "
                       "or pass --force to add orbifold's files beside the others (none of them is touched)");
  } else {
    fs::create_directories(t, ec);
    if (ec) throw IOError(target_ + ": cannot create folder (" + ec.message() + ")");
    created_ = true;
  }
  const nlohmann::json j = {{"written_by", "orbifold"},
                            {"version", version_string()},
                            {"git_revision", git_revision()},
                            {"in_place", true},
                            {"note", "files orbifold writes in this folder (written in place, resumable); the folders "
                                     "listed are wholly orbifold's; it replaces only these"},
                            {"files", std::vector<std::string>(files.begin(), files.end())},
                            {"dirs", std::vector<std::string>(dirs.begin(), dirs.end())}};
  write_text_file_atomic((t / kManifestName).string(), j.dump(2) + "\n");
}

std::string InPlaceFolder::notice() const {
  if (resumed_)
    return target_ + " holds an earlier sweep: resuming (rows already done with the same mesh and options are kept)" +
           (foreign_entries_ ? " (" + std::to_string(foreign_entries_) + " other entries are left alone)" : "");
  if (foreign_entries_)
    return target_ + ": --force: adding orbifold's files beside " + std::to_string(foreign_entries_) +
           " other entries (none of them is touched)";
  return "";
}

void InPlaceFolder::discard_if_unused() noexcept {
  if (!created_) return;
  std::error_code ec;
  const fs::path t(target_);
  for (auto it = fs::directory_iterator(t, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().filename() != kManifestName) return;
  fs::remove(t / kManifestName, ec);
  fs::remove(t, ec);
}

}  // namespace orb
