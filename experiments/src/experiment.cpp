// The kind-independent layer of experiments: file, overrides, dispatch on "kind", output folder,
// config.resolved.json, meta.json, progress and the experiment's exit code.
#include "orbifold/experiments/experiment.h"
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <thread>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/in_place_folder.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

RunRecord run_guarded(const std::string& name, const std::function<RunRecord()>& fn) {
  RunRecord r;
  const auto t0 = std::chrono::steady_clock::now();
  auto fail = [&](int code, const std::string& msg) {
    r = RunRecord{};
    r.status = "error";
    r.exit_code = code;
    r.message = msg;
  };
  try {
    r = fn();
  } catch (const InternalError& e) {
    fail(5, e.what());
  } catch (const SolverError& e) {
    fail(3, std::string("solver error: ") + e.what());
  } catch (const Error& e) {
    fail(2, e.what());
  } catch (const std::bad_alloc&) {
    fail(3, "out of memory");
  } catch (const std::exception& e) {
    fail(5, std::string("internal error: ") + e.what());
  }
  r.name = name;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<RunRecord> run_each(const std::string& dir, int n, const std::function<std::string(int)>& name,
                                const std::function<RunRecord(int, const std::string& run_dir)>& run_one,
                                const std::function<nlohmann::json(int)>& error_extra, const ProgressFn& progress) {
  std::vector<RunRecord> records;
  for (int i = 0; i < n; ++i) {
    const std::string run_name = name(i), run_dir = dir + "/" + run_name;
    RunRecord rec = run_guarded(run_name, [&] { return run_one(i, run_dir); });
    if (rec.status == "error")
      write_error_summary(run_dir, rec.name, rec.message, rec.exit_code,
                          error_extra ? error_extra(i) : nlohmann::json::object());
    records.push_back(rec);
    if (progress) progress(i, n, rec);
  }
  return records;
}

const ExperimentKind& find_experiment_kind(const std::string& name) {
  for (const auto& k : experiment_kinds())
    if (k.name == name) return k;
  std::string all;
  for (const auto& k : experiment_kinds()) all += (all.empty() ? "" : ", ") + k.name;
  throw ConfigError("kind: unknown experiment kind '" + name + "' (known kinds: " + all + ")");
}

json read_experiment_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IOError(path + ": cannot open experiment file");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(path + ": invalid JSON (" + e.what() + ")");
  }
}

namespace {

/// Keys whose value is always a string (so "--set group=442" stays the text "442").
bool is_string_key(const std::string& key) {
  for (const char* k : {"kind", "name", "description", "group", "group_file", "file", "generator"})
    if (key == k) return true;
  for (const auto& s : run_option_table())
    if (s.key == key && s.type.find('|') != std::string::npos) return true;
  return false;
}

}  // namespace

void apply_override(json& j, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key=value (e.g. runs.0.weights=mvc)");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  size_t b = 0;
  for (size_t e; (e = path.find('.', b)) != std::string::npos; b = e + 1) parts.push_back(path.substr(b, e - b));
  parts.push_back(path.substr(b));
  json* cur = &j;
  std::string walked;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (p.empty()) throw ConfigError("--set " + path + ": empty key in the path");
    if (cur->is_array()) {
      size_t idx = 0, used = 0;
      try {
        idx = std::stoul(p, &used);
      } catch (...) {
        used = 0;
      }
      if (used != p.size() || p[0] == '-' || p[0] == '+')
        throw ConfigError("--set " + path + ": " + walked + " is a list; '" + p + "' is not an index");
      if (idx >= cur->size())
        throw ConfigError("--set " + path + ": " + walked + " has " + std::to_string(cur->size()) + " entries (indices 0.." +
                          std::to_string(static_cast<long>(cur->size()) - 1) + ")");
      cur = &(*cur)[idx];
    } else if (cur->is_object()) {
      if (!last && !cur->contains(p)) (*cur)[p] = json::object();
      cur = &(*cur)[p];
    } else {
      throw ConfigError("--set " + path + ": " + walked + " is " + std::string(cur->type_name()) + ", not an object or list");
    }
    walked += (walked.empty() ? "" : ".") + p;
  }
  // The key's own name, and a dotted run-option key (amg.strength) ending here.
  const std::string leaf = parts.back();
  const std::string dotted = parts.size() >= 2 ? parts[parts.size() - 2] + "." + leaf : leaf;
  json v;
  if (cur->is_string() || is_string_key(leaf) || is_string_key(dotted)) {
    v = text;
  } else {
    try {
      v = json::parse(text);
    } catch (const json::parse_error&) {
      v = text;  // a bare word
    }
  }
  *cur = std::move(v);
}

namespace {
// Dispatches on "kind" (default "embed"); messages are prefixed with the file.
std::unique_ptr<Experiment> parse_kind(const json& j, const ExperimentSource& src) {
  std::string kind = "embed";
  if (j.is_object() && j.contains("kind")) {
    if (!j.at("kind").is_string()) throw ConfigError(src.file + ": kind: expected a string, found " + j.at("kind").dump());
    kind = j.at("kind").get<std::string>();
  }
  try {
    return find_experiment_kind(kind).parse(j, src);
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    if (m.rfind(src.file + ": ", 0) == 0) throw;
    throw ConfigError(src.file + ": " + m);
  }
}
}  // namespace

void check_paper_block(const json& p) {
  if (!p.is_object()) throw ConfigError("paper: expected an object, found " + p.dump());
  auto str = [&](const json& o, const std::string& path, const std::string& k, bool required) {
    if (!o.contains(k)) {
      if (required) throw ConfigError(path + ": missing \"" + k + "\"");
      return;
    }
    if (!o.at(k).is_string()) throw ConfigError(path + "." + k + ": expected a string, found " + o.at(k).dump());
  };
  for (auto it = p.begin(); it != p.end(); ++it)
    if (it.key() != "figure" && it.key() != "title" && it.key() != "mesh" && it.key() != "numbers")
      throw ConfigError("paper." + it.key() + ": unknown key (known: figure, title, mesh, numbers)");
  str(p, "paper", "figure", true);
  str(p, "paper", "title", false);
  str(p, "paper", "mesh", false);
  if (!p.contains("numbers")) return;
  const json& ns = p.at("numbers");
  if (!ns.is_array()) throw ConfigError("paper.numbers: expected a list, found " + ns.dump());
  for (size_t i = 0; i < ns.size(); ++i) {
    const std::string path = "paper.numbers[" + std::to_string(i) + "]";
    const json& n = ns[i];
    if (!n.is_object()) throw ConfigError(path + ": expected an object");
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it.key() != "what" && it.key() != "paper" && it.key() != "ours" && it.key() != "note")
        throw ConfigError(path + "." + it.key() + ": unknown key (known: what, paper, ours, note)");
    str(n, path, "what", true);
    str(n, path, "ours", false);
    str(n, path, "note", false);
    if (n.contains("paper") && !n.at("paper").is_string() && !n.at("paper").is_number())
      throw ConfigError(path + ".paper: expected a number or a string, found " + n.at("paper").dump());
    if (n.contains("ours")) {
      const std::string o = n.at("ours").get<std::string>();
      const auto colon = o.find(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == o.size() || o.find("..") != std::string::npos ||
          o[0] == '/')
        throw ConfigError(path + ".ours: expected FILE:key.path inside the experiment's output (e.g. "
                          "\"run0/summary.json:distortion.max\"), found '" + o + "'");
    }
  }
}

std::unique_ptr<Experiment> parse_experiment(const json& j_in, const ExperimentSource& src) {
  json paper;
  const json* jp = &j_in;
  json stripped;
  if (j_in.is_object() && j_in.contains("paper")) {
    try {
      check_paper_block(j_in.at("paper"));
    } catch (const ConfigError& e) {
      throw ConfigError(src.file + ": " + e.what());
    }
    paper = j_in.at("paper");
    stripped = j_in;
    stripped.erase("paper");
    jp = &stripped;
  }
  auto e = parse_kind(*jp, src);
  e->paper = paper;
  return e;
}


std::unique_ptr<Experiment> load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  json j = read_experiment_json(path);
  for (const auto& o : overrides) {
    try {
      apply_override(j, o);
    } catch (const ConfigError& e) {
      throw ConfigError(path + ": " + e.what());
    }
  }
  ExperimentSource src;
  src.file = path;
  src.dir = fs::path(path).parent_path().string();
  return parse_experiment(j, src);
}

int ExperimentSummary::usable_runs() const {
  int n = 0;
  for (const auto& r : runs) n += r.exit_code == 0;
  return n;
}

std::vector<std::string> ExperimentSummary::failed_runs() const {
  std::vector<std::string> v;
  for (const auto& r : runs)
    if (r.exit_code != 0) v.push_back(r.name);
  return v;
}

int ExperimentSummary::exit_code() const {
  int c = 0;
  for (const auto& r : runs) c = std::max(c, r.exit_code);
  return c;
}

ExperimentSummary run_experiment_in(Experiment& e, const std::string& dir, const RunExperimentOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  json meta = json::object();
  ProgressFn progress;
  if (o.progress)
    progress = [](int i, int n, const RunRecord& r) {
      std::fprintf(stderr, "orbifold: [%d/%d] %s: %s (%.2f s)%s%s\n", i + 1, n, r.name.c_str(), r.status.c_str(), r.seconds,
                   r.message.empty() ? "" : ": ", r.message.c_str());
    };
  ExperimentSummary sum;
  sum.out_dir = dir;
  sum.runs = e.run(dir, meta, progress);
  json resolved = e.resolved_json();
  if (!e.paper.is_null()) resolved["paper"] = e.paper;
  write_text_file_atomic(dir + "/config.resolved.json", resolved.dump(2) + "\n");
  json runs = json::array();
  for (const auto& r : sum.runs) {
    json rj = {{"name", r.name}, {"status", r.status}, {"exit_code", r.exit_code}, {"total_s", r.seconds}};
    if (!r.message.empty()) rj["message"] = r.message;
    for (auto it = r.extra.begin(); it != r.extra.end(); ++it) rj[it.key()] = it.value();
    runs.push_back(rj);
  }
  meta["kind"] = e.kind();
  meta["name"] = e.name();
  if (!e.paper.is_null()) meta["paper"] = e.paper;
  meta["git_revision"] = git_revision();
  meta["version"] = version_string();
  meta["hardware_threads"] = std::thread::hardware_concurrency();
  meta["runs"] = runs;
  meta["failed_runs"] = sum.failed_runs();
  meta["total_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  write_text_file_atomic(dir + "/meta.json", meta.dump(2) + "\n");
  if (o.progress)
    std::fprintf(stderr, "orbifold: experiment %s: %zu runs, %d usable, total %.2f s\n", e.name().c_str(), sum.runs.size(),
                 sum.usable_runs(), meta["total_s"].get<double>());
  return sum;
}

ExperimentSummary run_experiment(Experiment& e, const std::string& out_dir, const RunExperimentOptions& o) {
  const std::vector<std::string> in_place = e.in_place_names();
  if (!in_place.empty()) {
    // Kinds that resume from their folder (sweep) write into the target itself, not a staging copy.
    InPlaceFolder folder(out_dir, o.force, in_place);
    if (o.progress && !folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
    ExperimentSummary sum;
    try {
      sum = run_experiment_in(e, folder.path(), o);
    } catch (...) {
      folder.discard_if_unused();  // e.g. inputs that name nothing: no empty folder left
      throw;
    }
    sum.out_dir = folder.path();
    return sum;
  }
  OutputFolder folder(out_dir, o.force);
  if (o.progress && !folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  ExperimentSummary sum = run_experiment_in(e, folder.path(), o);
  sum.out_dir = folder.target();
  folder.commit();
  return sum;
}

}  // namespace orb
