#pragma once
// An output folder orbifold writes without ever touching files it did not write.
//  * The results are written into a staging folder beside the target (`<DIR>.partial-<pid>`)
//    and moved in by commit(); a failure before commit leaves nothing under the target name.
//  * `<DIR>/.orbifold-manifest.json` lists every file orbifold wrote there. A target that exists,
//    is not empty and has no manifest is refused (InputError, nothing touched) unless `force`.
//  * commit() replaces only files of the previous manifest; a file of ours whose name is taken
//    by a file orbifold did not write is an IOError before anything moves (even with force).
#include <string>
#include <vector>

namespace orb {

inline constexpr const char* kManifestName = ".orbifold-manifest.json";

class OutputFolder {
public:
  /// Checks the target and creates the staging folder. Throws InputError (refused target: not a
  /// folder, or a foreign non-empty folder without force) or IOError.
  OutputFolder(const std::string& target, bool force);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return stage_; }    ///< write here
  const std::string& target() const { return target_; }
  /// The target holds an earlier orbifold output (its files get replaced).
  bool replaces_previous_output() const { return !previous_.empty() || had_manifest_; }
  /// One line for stderr describing what commit() will do with an existing target ("" if new).
  std::string notice() const;
  /// Moves every staged file into the target, removes the files of the previous manifest that
  /// this output no longer has, writes the new manifest. Throws IOError.
  void commit();

private:
  std::string target_, stage_;
  bool force_ = false, exists_ = false, had_manifest_ = false, committed_ = false;
  int foreign_entries_ = 0;
  std::vector<std::string> previous_, previous_dirs_;  ///< relative paths from the old manifest
};

}  // namespace orb
