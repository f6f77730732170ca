#pragma once
// The rows of a dataset sweep: one per mesh and run, their CSV form (sweep.csv, the columns of
// sweep_columns()) and their journal form (one JSON object per line of sweep.rows.jsonl, the
// row plus the key a resumed sweep skips by: mesh path, content hash, options hash).
#include <limits>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

namespace orb {

struct SweepRow {
  std::string mesh;          ///< path as listed (list_sweep_inputs)
  std::string run;           ///< run name
  std::string group;         ///< Conway symbol of the group used ("" if none could be chosen)
  std::string status;        ///< "ok", "flipped-faces", "inaccurate-solve" (EmbedStatus) or "error"
  std::string error;         ///< why the status is not ok ("" if ok)
  int vertices = -1, faces = -1;      ///< of the mesh as read; -1 = unknown (empty cell)
  int genus = -1;                     ///< orientable genus or crosscap count (MeshReport); -1 = NA
  int boundary_loops = -1;
  double seconds = 0;                 ///< wall time: reading the mesh + this run
  double mean_K = nan(), median_K = nan(), p95_K = nan(), max_K = nan();  ///< conformal distortion; NaN = none
  int flips = -1, collapsed = -1;     ///< flipped / degenerate (zero-area) faces; -1 = none
  std::string solver;                 ///< linear-solver path that ran
  int exit_code = 0;                  ///< what `orbifold embed` would exit with (README exit codes)
  // The key (journal only).
  std::string content_hash;           ///< file_content_hash of the mesh ("" unreadable)
  std::string options_hash;           ///< hash of the run's resolved options
  int run_index = 0;                  ///< position of the run in the sweep's runs (table order)

  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  /// mesh, run, content hash and options hash: rows with equal keys are the same work.
  std::string key() const;
};

/// mesh,run,group,status,error,vertices,faces,genus,boundary_loops,seconds,mean_K,median_K,p95_K,max_K,flips,collapsed,solver
const std::vector<std::string>& sweep_columns();
/// The header line (with '\n').
std::string sweep_csv_header();
/// One CSV line (with '\n'): text fields quoted when they hold a comma, quote or line break
/// (RFC 4180; line breaks become spaces), unknown numbers empty, K with 6 significant digits
/// ("inf" for an infinite one), seconds with 3 decimals.
std::string sweep_csv_line(const SweepRow& r);
/// Header and the rows in the order given.
std::string sweep_csv(const std::vector<SweepRow>& rows);

/// The journal object of a row (every field, numbers exact; NaN as null, inf as "inf").
nlohmann::json sweep_row_to_json(const SweepRow& r);
/// Inverse of sweep_row_to_json. Throws ConfigError naming the first missing or mistyped key.
SweepRow sweep_row_from_json(const nlohmann::json& j);

/// Sorts rows into table order: by mesh path, then run index, then run name.
void sort_sweep_rows(std::vector<SweepRow>& rows);
/// The last row per (mesh, run) of rows in journal order, in table order.
std::vector<SweepRow> latest_sweep_rows(const std::vector<SweepRow>& rows);

}  // namespace orb
