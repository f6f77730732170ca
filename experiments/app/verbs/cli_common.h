// Helpers shared by several verbs: mark lists, --repair, mesh problem lines, option-table flags.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>
#include "orbifold/core/errors.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/progress.h"
#include "orbifold/core/repair.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/groups/group.h"

namespace orb::cli {

/// "12,40,77" -> {12, 40, 77}; "" or "auto" -> {} (choose automatically). Throws InputError on a bad id.
std::vector<int> parse_marks(const std::string& s);

/// --repair: the default repairs (plus the largest component if asked), each action on stderr.
PolyMesh repaired(const PolyMesh& p, bool keep_largest, RepairLog* log);

/// Marks given as ids of the file's vertices, renumbered for the repaired mesh (said on stderr).
/// Throws InputError for an id out of range or removed by the repair.
std::vector<int> marks_after_repair(const std::vector<int>& marks, const RepairLog& log);

/// One line naming every problem of the report, with a hint when --repair may help.
std::string problems_line(const std::string& path, const MeshReport& r, bool repaired_already);

/// A mesh file read and checked, not repaired. Throws IOError (unreadable, malformed) or MeshError
/// naming every problem found (with the --repair hint where the verb has it).
TriMesh read_clean_mesh(const std::string& path);

/// The ids of --cones, or for "auto" / "" marks chosen by suggest_marks after the mesh's topology
/// is checked for the group (MeshError naming both). A group without marks gets {}.
std::vector<int> marks_or_suggested(const std::string& cones, const TriMesh& m, const WallpaperGroup& g);

/// --no-png, --width and --render-up of the application verbs (map, pattern, quads).
struct PictureFlags {
  bool no_png = false;
  int width = 1200;
  std::string render_up = "y";
  /// `pictures`: what --no-png leaves out; `sized`: the picture whose width --width sets.
  void add_to(CLI::App* command, const std::string& pictures, const std::string& sized);
  /// As output options; throws InputError naming the flag for a width out of range or a bad axis.
  OutputOptions outputs() const;
};

/// The output folder's notice (if any) on stderr, then the folder committed.
void commit_with_notice(OutputFolder& folder);

/// `--quiet,-q`: no progress lines on stderr (errors and warnings still go there).
CLI::Option* add_quiet_flag(CLI::App* command, bool& quiet);
/// Progress on stderr (core/progress.h): silenced by quiet, redrawn in place when stderr is a terminal.
ProgressOptions progress_options(bool quiet);

/// CLI flags made from an option table: a text value per option, a count per bool flag.
template <class T>
struct TableFlags {
  const std::vector<OptionSpec<T>>* table = nullptr;
  std::vector<std::string> text;
  std::vector<bool> set;

  void add_to(CLI::App* app, const std::vector<OptionSpec<T>>& t, const std::string& json_prefix = "") {
    table = &t;
    text.assign(t.size(), "");
    set.assign(t.size(), false);
    for (size_t i = 0; i < t.size(); ++i) {
      const auto& s = t[i];
      const bool off = s.flag.rfind("--no-", 0) == 0;
      const std::string help = (off ? "turn off: " : "") + s.help + " [" + s.type + "; JSON " + json_prefix + s.key +
                               ", default " + default_text(s) + "]";
      if (s.is_flag()) {
        app->add_flag_callback(s.flag, [this, i] { set[i] = true; }, help);
      } else {
        auto* opt = app->add_option(s.flag, text[i], help)->each([this, i](const std::string&) { set[i] = true; });
        // A mistyped number is a command-line error (exit 1), like CLI11's own typed options.
        if (s.type == "number" || s.type == "integer")
          opt->check([&s](const std::string& v) {
            try {
              s.parse_text(v);
            } catch (const InputError& e) {
              return std::string(e.what());
            }
            return std::string();
          });
      }
    }
  }
  /// The given flags applied over `o` (bad values: InputError naming the flag and the JSON key).
  void apply(T& o) const {
    for (size_t i = 0; i < table->size(); ++i) {
      if (!set[i]) continue;
      const auto& s = (*table)[i];
      try {
        const nlohmann::json v = s.is_flag() ? nlohmann::json(s.first_flag().rfind("--no-", 0) != 0) : s.parse_text(text[i]);
        s.read(v, o);
      } catch (const InputError& e) {
        throw InputError(s.first_flag() + " (" + s.key + "): " + e.what());
      }
    }
  }
};


}  // namespace orb::cli
