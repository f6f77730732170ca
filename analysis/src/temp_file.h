#pragma once
// Internal to orb_analysis: a picture is written to `<path>.tmp` and renamed onto its name only
// when complete; the temporary file is removed if it is never committed.
#include <filesystem>
#include <string>
#include <system_error>
#include "orbifold/core/errors.h"

namespace orb::detail {

class TempFile {
public:
  explicit TempFile(std::string final_path) : final_(std::move(final_path)), tmp_(final_ + ".tmp") {
    // A stale temporary file (from a crash) is overwritten; anything else there is not ours.
    std::error_code ec;
    const auto st = std::filesystem::symlink_status(tmp_, ec);
    if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
      throw IOError("cannot write " + final_ + ": " + tmp_ + " exists and is not a regular file");
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (committed_) return;
    std::error_code ec;
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(tmp_, ec)))
      std::filesystem::remove(tmp_, ec);
  }
  const std::string& tmp() const { return tmp_; }
  void commit() {
    std::error_code ec;
    std::filesystem::rename(tmp_, final_, ec);
    if (ec) throw IOError("cannot rename " + tmp_ + " to " + final_ + ": " + ec.message());
    committed_ = true;
  }

private:
  std::string final_, tmp_;
  bool committed_ = false;
};

/// Throws IOError unless `path` names a file in an existing folder (not a folder itself).
inline void check_picture_folder(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.filename().empty()) throw IOError("picture path has no file name: " + path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IOError("cannot write " + path + ": folder " + dir.string() + " does not exist");
  if (fs::is_directory(p, ec)) throw IOError("cannot write " + path + ": it is a folder");
}

}  // namespace orb::detail
