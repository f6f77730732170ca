// Sweep rows: CSV and journal (JSON line) forms, table order.
#include "orbifold/experiments/sweep_table.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include "orbifold/core/errors.h"

using nlohmann::json;

namespace orb {

std::string SweepRow::key() const { return mesh + '\t' + run + '\t' + content_hash + '\t' + options_hash; }

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> c = {"mesh",   "run",     "group",    "status",   "error", "vertices",
                                             "faces",  "genus",   "boundary_loops", "seconds", "mean_K", "median_K",
                                             "p95_K",  "max_K",   "flips",    "collapsed", "solver"};
  return c;
}

std::string sweep_csv_header() {
  std::string h;
  for (const auto& c : sweep_columns()) h += (h.empty() ? "" : ",") + c;
  return h + "\n";
}

namespace {

std::string csv_text(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_int(int v) { return v < 0 ? std::string() : std::to_string(v); }

std::string csv_k(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

json num(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double num_of(const json& j, const std::string& key) {
  if (!j.contains(key)) throw ConfigError("sweep row: missing key '" + key + "'");
  const json& v = j.at(key);
  if (v.is_null()) return SweepRow::nan();
  if (v.is_number()) return v.get<double>();
  if (v == "inf") return std::numeric_limits<double>::infinity();
  if (v == "-inf") return -std::numeric_limits<double>::infinity();
  throw ConfigError("sweep row: '" + key + "': expected a number, found " + v.dump());
}

int int_of(const json& j, const std::string& key) {
  if (!j.contains(key) || !j.at(key).is_number_integer())
    throw ConfigError("sweep row: '" + key + "': expected an integer" + (j.contains(key) ? ", found " + j.at(key).dump() : ""));
  return j.at(key).get<int>();
}

std::string str_of(const json& j, const std::string& key) {
  if (!j.contains(key) || !j.at(key).is_string())
    throw ConfigError("sweep row: '" + key + "': expected a string" + (j.contains(key) ? ", found " + j.at(key).dump() : ""));
  return j.at(key).get<std::string>();
}

}  // namespace

std::string sweep_csv_line(const SweepRow& r) {
  char sec[32];
  std::snprintf(sec, sizeof sec, "%.3f", r.seconds);
  const std::vector<std::string> cells = {csv_text(r.mesh),   csv_text(r.run),       csv_text(r.group),
                                          csv_text(r.status), csv_text(r.error),     csv_int(r.vertices),
                                          csv_int(r.faces),   csv_int(r.genus),      csv_int(r.boundary_loops),
                                          sec,                csv_k(r.mean_K),       csv_k(r.median_K),
                                          csv_k(r.p95_K),     csv_k(r.max_K),        csv_int(r.flips),
                                          csv_int(r.collapsed), csv_text(r.solver)};
  ORB_ASSERT(cells.size() == sweep_columns().size(), "sweep row: one cell per column");
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line + "\n";
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string s = sweep_csv_header();
  for (const auto& r : rows) s += sweep_csv_line(r);
  return s;
}

json sweep_row_to_json(const SweepRow& r) {
  return {{"mesh", r.mesh},         {"run", r.run},
          {"group", r.group},       {"status", r.status},
          {"error", r.error},       {"vertices", r.vertices},
          {"faces", r.faces},       {"genus", r.genus},
          {"boundary_loops", r.boundary_loops}, {"seconds", num(r.seconds)},
          {"mean_K", num(r.mean_K)}, {"median_K", num(r.median_K)},
          {"p95_K", num(r.p95_K)},  {"max_K", num(r.max_K)},
          {"flips", r.flips},       {"collapsed", r.collapsed},
          {"solver", r.solver},     {"exit_code", r.exit_code},
          {"content_hash", r.content_hash}, {"options_hash", r.options_hash},
          {"run_index", r.run_index}};
}

SweepRow sweep_row_from_json(const json& j) {
  if (!j.is_object()) throw ConfigError("sweep row: expected an object, found " + std::string(j.type_name()));
  SweepRow r;
  r.mesh = str_of(j, "mesh");
  r.run = str_of(j, "run");
  r.group = str_of(j, "group");
  r.status = str_of(j, "status");
  r.error = str_of(j, "error");
  r.vertices = int_of(j, "vertices");
  r.faces = int_of(j, "faces");
  r.genus = int_of(j, "genus");
  r.boundary_loops = int_of(j, "boundary_loops");
  r.seconds = num_of(j, "seconds");
  r.mean_K = num_of(j, "mean_K");
  r.median_K = num_of(j, "median_K");
  r.p95_K = num_of(j, "p95_K");
  r.max_K = num_of(j, "max_K");
  r.flips = int_of(j, "flips");
  r.collapsed = int_of(j, "collapsed");
  r.solver = str_of(j, "solver");
  r.exit_code = int_of(j, "exit_code");
  r.content_hash = str_of(j, "content_hash");
  r.options_hash = str_of(j, "options_hash");
  r.run_index = int_of(j, "run_index");
  return r;
}

void sort_sweep_rows(std::vector<SweepRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) {
    if (a.mesh != b.mesh) return a.mesh < b.mesh;
    if (a.run_index != b.run_index) return a.run_index < b.run_index;
    return a.run < b.run;
  });
}

std::vector<SweepRow> latest_sweep_rows(const std::vector<SweepRow>& rows) {
  std::map<std::pair<std::string, std::string>, size_t> last;
  for (size_t i = 0; i < rows.size(); ++i) last[{rows[i].mesh, rows[i].run}] = i;
  std::vector<SweepRow> out;
  out.reserve(last.size());
  for (const auto& kv : last) out.push_back(rows[kv.second]);
  sort_sweep_rows(out);
  return out;
}

}  // namespace orb
