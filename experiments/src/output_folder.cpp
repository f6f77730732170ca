#include "orbifold/experiments/output_folder.h"
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

namespace {

/// Relative paths (generic form) of every regular file (dirs: every folder) under root, sorted.
std::vector<std::string> entries_under(const fs::path& root, bool dirs) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (dirs ? e.is_directory() : e.is_regular_file()) out.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

bool safe_relative(const std::string& p) {
  const fs::path q(p);
  if (q.empty() || q.is_absolute()) return false;
  for (const auto& part : q)
    if (part == "..") return false;
  return true;
}

}  // namespace

OutputFolder::OutputFolder(const std::string& target, bool force) : force_(force) {
  if (target.empty()) throw InputError("output folder: empty name");
  // Absolute and normal, so the staging folder is a sibling also for "." or "dir/".
  fs::path t = fs::absolute(fs::path(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  if (t == t.root_path()) throw InputError(target + ": cannot write into the root folder");
  target_ = t.string();
  std::error_code ec;
  const auto st = fs::symlink_status(t, ec);
  exists_ = fs::exists(st);
  if (exists_) {
    if (!fs::is_directory(fs::status(t, ec)))
      throw InputError(target_ + ": exists and is not a folder (choose another output folder)");
    const fs::path manifest = t / kManifestName;
    if (fs::exists(manifest)) {
      try {
        std::ifstream in(manifest);
        const nlohmann::json j = nlohmann::json::parse(in);
        for (const auto& f : j.at("files")) previous_.push_back(f.get<std::string>());
        if (j.contains("dirs"))
          for (const auto& d : j.at("dirs")) previous_dirs_.push_back(d.get<std::string>());
        had_manifest_ = true;
      } catch (const std::exception&) {
        previous_.clear();
        previous_dirs_.clear();
        if (!force_)
          throw InputError(target_ + ": its " + kManifestName + " is unreadable, so orbifold cannot tell which "
                           "files it wrote there; choose another output folder or pass --force (only files "
                           "orbifold writes now are added; nothing is deleted)");
      }
      previous_.erase(std::remove_if(previous_.begin(), previous_.end(), [](const std::string& p) { return !safe_relative(p); }),
                      previous_.end());
      previous_dirs_.erase(std::remove_if(previous_dirs_.begin(), previous_dirs_.end(),
                                          [](const std::string& p) { return !safe_relative(p); }),
                           previous_dirs_.end());
    }
    const std::set<std::string> ours(previous_.begin(), previous_.end());
    const std::set<std::string> our_dirs(previous_dirs_.begin(), previous_dirs_.end());
    for (const auto& e : fs::recursive_directory_iterator(t)) {
      const std::string rel = fs::relative(e.path(), t).generic_string();
      if (rel == kManifestName || ours.count(rel) || (e.is_directory() && our_dirs.count(rel))) continue;
      if (e.is_directory() && !had_manifest_) { ++foreign_entries_; continue; }
      if (!e.is_directory()) ++foreign_entries_;
    }
    if (!had_manifest_ && foreign_entries_ > 0 && !force_)
      throw InputError(target_ + ": folder is not empty and holds no orbifold output (no " + kManifestName +
                       "); orbifold never writes into a folder of other files. Choose another output folder, "
                       "or pass --force to add orbifold's files beside the others (none of them is touched)");
  }
  stage_ = target_ + ".partial-" + std::to_string(::getpid());
  fs::remove_all(stage_, ec);  // a leftover of this very process id: ours
  fs::create_directories(stage_, ec);
  if (ec) throw IOError(target_ + ": cannot create staging folder " + stage_ + " (" + ec.message() + ")");
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(stage_, ec);
}

std::string OutputFolder::notice() const {
  if (!exists_) return "";
  if (had_manifest_)
    return target_ + " holds an earlier orbifold output: replacing its " + std::to_string(previous_.size()) +
           " files" + (foreign_entries_ ? " (" + std::to_string(foreign_entries_) + " other files are left alone)" : "");
  if (foreign_entries_)
    return target_ + ": --force: adding orbifold's files beside " + std::to_string(foreign_entries_) +
           " other files (none of them is touched)";
  return "";
}

void OutputFolder::commit() {
  ORB_ASSERT(!committed_, "OutputFolder committed twice");
  const fs::path t(target_), s(stage_);
  const std::vector<std::string> files = entries_under(s, false);
  std::vector<std::string> new_dirs = entries_under(s, true);
  std::error_code ec;
  auto write_manifest = [&](const fs::path& dir, const std::vector<std::string>& dirs) {
    const nlohmann::json j = {{"written_by", "orbifold"},
                              {"version", version_string()},
                              {"git_revision", git_revision()},
                              {"note", "files orbifold wrote in this folder; it replaces only these"},
                              {"files", files},
                              {"dirs", dirs}};
    write_text_file_atomic((dir / kManifestName).string(), j.dump(2) + "\n");
  };
  if (!exists_ || !fs::exists(t)) {
    // A new folder: everything in it is ours; one rename moves it into place.
    write_manifest(s, new_dirs);
    if (t.has_parent_path()) fs::create_directories(t.parent_path(), ec);
    fs::rename(s, t, ec);
    if (ec) throw IOError(target_ + ": cannot move results into place (" + ec.message() + ")");
    committed_ = true;
    return;
  }
  // Check every name first: nothing moves if one of ours is taken by a file orbifold did not write.
  const std::set<std::string> prev(previous_.begin(), previous_.end());
  for (const auto& f : files) {
    fs::path q = t;
    for (const auto& part : fs::path(f)) {
      q /= part;
      const auto st = fs::symlink_status(q, ec);
      if (!fs::exists(st)) break;
      const bool last = q == t / f;
      if (!last && !fs::is_directory(fs::status(q, ec)))
        throw IOError(q.string() + ": exists and is not a folder (orbifold did not write it); nothing was replaced. "
                      "Move it away or choose another output folder");
      if (last && !prev.count(f))
        throw IOError(q.string() + ": exists and orbifold did not write it (not in " + kManifestName +
                      "); nothing was replaced. Move it away or choose another output folder");
      if (last && !fs::is_regular_file(st))
        throw IOError(q.string() + ": is not a regular file; nothing was replaced");
    }
  }
  std::vector<std::string> created_dirs;
  for (const auto& d : new_dirs)
    if (!fs::exists(t / d)) created_dirs.push_back(d);
  for (const auto& f : files) {
    fs::create_directories((t / f).parent_path(), ec);
    fs::rename(s / f, t / f, ec);
    if (ec) throw IOError((t / f).string() + ": cannot move into place (" + ec.message() + ")");
  }
  // Files of the previous output that this one no longer has: ours, so they go.
  const std::set<std::string> now(files.begin(), files.end());
  for (const auto& f : previous_)
    if (!now.count(f) && fs::is_regular_file(fs::symlink_status(t / f, ec))) fs::remove(t / f, ec);
  // Folders orbifold created earlier that are empty now.
  std::vector<std::string> dirs(previous_dirs_);
  std::sort(dirs.begin(), dirs.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  std::set<std::string> kept_dirs(created_dirs.begin(), created_dirs.end());
  for (const auto& d : dirs) {
    if (fs::is_directory(t / d, ec) && fs::is_empty(t / d, ec)) fs::remove(t / d, ec);
    else if (fs::is_directory(t / d, ec)) kept_dirs.insert(d);
  }
  write_manifest(t, std::vector<std::string>(kept_dirs.begin(), kept_dirs.end()));
  fs::remove_all(s, ec);
  committed_ = true;
}

}  // namespace orb
