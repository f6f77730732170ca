#pragma once
// An output folder written in place as work goes on, for kinds that resume from what an earlier
// run left (sweep). Unlike OutputFolder nothing is staged; the rules on other files are the same:
//  * `<DIR>/.orbifold-manifest.json` (written before any work, marked "in_place") claims the
//    kind's names (files, and folders ending in '/' whose whole content is orbifold's);
//  * a target that exists, is not empty and has no manifest is refused (InputError, nothing
//    touched) unless `force`; a target holding another kind of orbifold output is refused;
//  * a claimed name taken by a file or folder orbifold did not write is an IOError before
//    anything is written (even with force). Other files are never touched.
#include <string>
#include <vector>

namespace orb {

class InPlaceFolder {
public:
  /// Checks the target, creates it if missing, writes the manifest. names: relative file names
  /// and folder names with a trailing '/'. Throws InputError / IOError as above.
  InPlaceFolder(const std::string& target, bool force, const std::vector<std::string>& names);
  const std::string& path() const { return target_; }  ///< write here
  bool resumed() const { return resumed_; }            ///< it held an earlier output of this kind
  std::string notice() const;  ///< one line for stderr about an existing target ("" if new)
  /// When the work failed before writing anything: removes the folder again if this object
  /// created it and it holds only the manifest (nothing else is ever removed).
  void discard_if_unused() noexcept;

private:
  std::string target_;
  bool resumed_ = false, created_ = false;
  int foreign_entries_ = 0;
};

}  // namespace orb
