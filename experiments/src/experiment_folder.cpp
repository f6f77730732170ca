// `orbifold run FOLDER`: parse every experiment file, run each into its subfolder of one output
// folder, then write the results page.
#include "orbifold/experiments/experiment_folder.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <new>
#include <system_error>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/results_page.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

std::vector<std::string> experiment_files(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IOError(dir + ": not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json" && fs::is_regular_file(e.path(), ec)) files.push_back(e.path().string());
  if (ec) throw IOError(dir + ": cannot list (" + ec.message() + ")");
  if (files.empty()) throw IOError(dir + ": no experiment file (*.json) in the folder");
  std::sort(files.begin(), files.end());
  return files;
}

int FolderRunSummary::exit_code() const {
  int c = 0;
  for (const auto& e : experiments) c = std::max(c, e.exit_code());
  return c;
}

FolderRunSummary run_experiment_folder(const std::string& dir, const std::string& out_dir, const RunExperimentOptions& o,
                                       const std::vector<std::string>& overrides) {
  using Clock = std::chrono::steady_clock;
  const std::vector<std::string> files = experiment_files(dir);
  std::vector<std::unique_ptr<Experiment>> exps;
  std::map<std::string, std::string> names;
  for (const auto& f : files) {
    exps.push_back(load_experiment(f, overrides));
    const std::string name = exps.back()->name();
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
      throw ConfigError(f + ": name '" + name + "' cannot name a folder");
    const auto [it, fresh] = names.emplace(name, f);
    if (!fresh) throw ConfigError(f + ": experiment name '" + name + "' is also the name in " + it->second);
  }
  OutputFolder folder(out_dir, o.force);
  if (o.progress && !folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  FolderRunSummary sum;
  sum.out_dir = folder.target();
  const int n = static_cast<int>(exps.size());
  for (int i = 0; i < n; ++i) {
    Experiment& e = *exps[static_cast<size_t>(i)];
    FolderRunEntry entry;
    entry.file = files[static_cast<size_t>(i)];
    entry.name = e.name();
    const std::string sub = folder.path() + "/" + entry.name;
    if (o.progress) std::fprintf(stderr, "orbifold: experiment [%d/%d] %s (%s)\n", i + 1, n, entry.name.c_str(), e.kind().c_str());
    const auto t0 = Clock::now();
    auto fail = [&](int code, const std::string& msg) {
      entry.error = msg;
      entry.error_code = code;
      std::error_code ec;
      fs::remove_all(sub, ec);  // inside the staging folder: only what this experiment wrote
      fs::create_directories(sub, ec);
      json meta = {{"kind", e.kind()}, {"name", entry.name}, {"error", msg}, {"exit_code", code},
                   {"git_revision", git_revision()}, {"runs", json::array()}};
      if (!e.paper.is_null()) meta["paper"] = e.paper;
      write_text_file_atomic(sub + "/meta.json", meta.dump(2) + "\n");
    };
    try {
      entry.summary = run_experiment_in(e, sub, o);
    } catch (const InternalError& x) {
      fail(5, x.what());
    } catch (const SolverError& x) {
      fail(3, std::string("solver error: ") + x.what());
    } catch (const Error& x) {
      fail(2, x.what());
    } catch (const std::bad_alloc&) {
      fail(3, "out of memory");
    }
    entry.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o.progress) {
      if (entry.error.empty())
        std::fprintf(stderr, "orbifold: experiment %s: %zu runs, %d usable (%.1f s)\n", entry.name.c_str(),
                     entry.summary.runs.size(), entry.summary.usable_runs(), entry.seconds);
      else
        std::fprintf(stderr, "orbifold: experiment %s failed: %s\n", entry.name.c_str(), entry.error.c_str());
    }
    sum.experiments.push_back(std::move(entry));
  }
  const int images = write_results_page(folder.path());
  if (o.progress) std::fprintf(stderr, "orbifold: results page %s/index.html (%d images)\n", sum.out_dir.c_str(), images);
  folder.commit();
  return sum;
}

}  // namespace orb
