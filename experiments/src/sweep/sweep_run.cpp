// run_sweep: the inputs of this shard minus the rows already in the journal, one worker process
// per mesh (at most `jobs` at once), rows appended as they arrive, the table written at the end.
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/fork_safety.h"
#include "orbifold/core/io.h"
#include "orbifold/core/repair.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/sweep.h"
#include "orbifold/experiments/sweep_journal.h"
#include "orbifold/groups/group_json.h"

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace orb {

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string problems_text(const MeshReport& r) {
  std::string m;
  for (const auto& p : r.problems()) m += (m.empty() ? "" : "; ") + p;
  return m;
}

/// The folder a kept mesh's outputs go to: meshes/<stem>-<8 hex digits of the path hash>.
std::string keep_folder_name(const std::string& mesh) {
  return fs::path(mesh).stem().string() + "-" + hex64(fnv1a64(mesh)).substr(0, 8);
}

}  // namespace

std::vector<SweepRow> sweep_one_mesh(const std::string& mesh_path, const SweepConfig& c, const std::vector<int>& run_ids,
                                     const std::string& keep_dir) {
  const auto t0 = Clock::now();
  PolyMesh poly;
  MeshReport rep;
  bool have_report = false;
  TriMesh mesh;
  const RunRecord load = run_guarded("load", [&] {
    poly = read_poly_mesh(mesh_path);
    if (c.repair) {
      RepairLog log;
      poly = repair(poly, RepairOptions{}, &log);
    }
    rep = make_report(poly);
    have_report = true;
    if (!rep.clean()) throw MeshError("mesh problems: " + problems_text(rep) + (c.repair ? "" : " (repair: false)"));
    mesh = to_trimesh(poly);
    return RunRecord{};
  });
  const double load_s = since(t0);
  std::vector<SweepRow> rows;
  for (int id : run_ids) {
    const RunConfig& r = c.runs.at(static_cast<size_t>(id));
    SweepRow row;
    row.mesh = mesh_path;
    row.run = r.name;
    row.run_index = id;
    row.options_hash = sweep_options_hash(r, c.repair);
    if (have_report) {
      row.vertices = rep.vertices;
      row.faces = rep.faces;
      row.genus = rep.genus;
      row.boundary_loops = rep.boundary_loops;
    }
    std::unique_ptr<OutputFolder> keep;
    const RunRecord rec = run_guarded(r.name, [&] {
      if (!keep_dir.empty()) keep = std::make_unique<OutputFolder>(keep_dir + "/" + r.name, false);
      if (load.status == "error") {
        if (r.group != kAutoGroup && r.group_file.empty()) row.group = find_group(r.group).conway;
        RunRecord failed = load;
        failed.seconds = 0;
        return failed;
      }
      WallpaperGroup g;
      if (!r.group_file.empty()) {
        g = load_group_file(resolve_path(r.group_file, c.source_dir));
      } else if (r.group == kAutoGroup) {
        const char* name = auto_group_name(rep.surface);
        if (!name)
          throw MeshError("group auto: no wallpaper group for this topology: " + rep.topology_string() +
                          " (orbifolds: sphere, disk, torus, annulus, Moebius band, Klein bottle, projective plane)");
        g = find_group(name);
      } else {
        g = find_group(r.group);
      }
      row.group = g.conway;
      std::vector<int> marks = r.marks;
      const bool suggest = marks.empty() && !g.marks().empty();  // cones chosen after embed's mesh check
      const EmbedResult res = suggest ? embed(mesh, g, kSuggestedMarks, r.embed) : embed(mesh, g, marks, r.embed);
      if (suggest) marks = res.marks;
      const MeasureStats st = measure_stats(res.distortion);
      row.mean_K = res.distortion_mean;
      row.max_K = res.distortion_max;
      row.median_K = st.median;
      row.p95_K = st.p95;
      row.flips = res.flipped_faces;
      row.collapsed = res.degenerate_faces;
      row.solver = res.solver;
      if (keep) {
        write_embedding_outputs(keep->path(), mesh, g, res, r.embed, c.outputs,
                                {{"mesh", mesh_path}, {"run", r.name}, {"marks", marks}});
        keep->commit();
      }
      RunRecord ok;
      ok.status = to_string(res.status);
      ok.message = res.message;
      ok.exit_code = res.usable() ? 0 : 4;
      return ok;
    });
    row.status = rec.status;
    row.error = rec.status == "ok" ? "" : rec.message;
    row.exit_code = rec.exit_code;
    row.seconds = load_s + rec.seconds;
    if (rec.status == "error" && keep) {
      try {
        write_error_summary(keep->path(), r.name, rec.message, rec.exit_code, {{"mesh", mesh_path}});
        keep->commit();
      } catch (const std::exception&) {
      }
    }
    rows.push_back(row);
  }
  return rows;
}

namespace {

/// One mesh to compute: its path, content hash and the runs not done yet.
struct Task {
  std::string mesh, hash;
  std::vector<int> runs;
};

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  size_t task = 0;
  std::string buf;
  std::set<int> received;  ///< run ids whose row arrived
  Clock::time_point start;
};

void write_all(int fd, const std::string& s) {
  size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(5);  // the parent is gone
    off += static_cast<size_t>(n);
  }
}

std::string death_message(int status, int* exit_code) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    *exit_code = sig == SIGKILL ? 3 : 5;
    return std::string("the worker process for this mesh died: signal ") + std::to_string(sig) + " (" +
           strsignal(sig) + ")" + (sig == SIGKILL ? "; out of memory? (lower --jobs or set --memory-budget)" : "");
  }
  *exit_code = 5;
  return "the worker process for this mesh exited with code " + std::to_string(WEXITSTATUS(status)) +
         " before writing its rows";
}

/// MemAvailable of /proc/meminfo in MB (0 if unknown).
double available_mb() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb / 1024.0;
  return 0;
}

}  // namespace

SweepReport run_sweep(const SweepConfig& c, const std::string& dir, const ProgressFn& progress) {
  const auto t0 = Clock::now();
  std::string why;
  if (!c.valid(&why)) throw ConfigError(why);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IOError(dir + ": sweep folder does not exist");
  SweepReport rep;
  const SweepInputList listed = list_sweep_inputs(c.inputs, c.source_dir);
  rep.listed = static_cast<int>(listed.meshes.size());
  rep.ignored = listed.ignored;
  const std::vector<std::string> meshes = shard_meshes(listed.meshes, c.shard);
  rep.in_shard = static_cast<int>(meshes.size());

  // Each budget is per factorization, so per job: warn when they cannot all fit at once.
  double budget = 0;
  for (const auto& r : c.runs) budget = std::max(budget, r.embed.memory_budget_mb);
  const double avail = available_mb();
  if (budget > 0 && avail > 0 && budget * c.jobs > avail)
    std::fprintf(stderr, "orbifold: sweep: %d jobs x memory budget %.0f MB = %.0f MB, above the %.0f MB available\n",
                 c.jobs, budget, budget * c.jobs, avail);

  SweepJournal journal(dir + "/" + kSweepJournalName);
  if (journal.bad_lines() > 0)
    std::fprintf(stderr, "orbifold: sweep: %s: skipped %d torn or malformed lines (their meshes are run again)\n",
                 kSweepJournalName, journal.bad_lines());
  std::map<std::string, SweepRow> done;  // key -> latest row
  for (const auto& r : journal.existing()) done[r.key()] = r;

  std::vector<std::string> options_hash;
  for (const auto& r : c.runs) options_hash.push_back(sweep_options_hash(r, c.repair));
  std::vector<Task> tasks;
  std::vector<SweepRow> table;  // rows of this sweep, done earlier or now
  for (const auto& m : meshes) {
    Task t{m, file_content_hash(m), {}};
    for (size_t i = 0; i < c.runs.size(); ++i) {
      SweepRow probe;
      probe.mesh = m;
      probe.run = c.runs[i].name;
      probe.content_hash = t.hash;
      probe.options_hash = options_hash[i];
      const auto it = done.find(probe.key());
      if (it == done.end()) {
        t.runs.push_back(static_cast<int>(i));
      } else {
        SweepRow r = it->second;
        r.run_index = static_cast<int>(i);
        table.push_back(r);
      }
    }
    if (t.runs.empty()) ++rep.already_done;
    else tasks.push_back(std::move(t));
  }
  if (c.max_meshes > 0 && static_cast<int>(tasks.size()) > c.max_meshes) tasks.resize(static_cast<size_t>(c.max_meshes));

  // sweep.csv holds the rows done so far in table order, then gets each new row appended.
  sort_sweep_rows(table);
  const std::string csv_path = dir + "/sweep.csv";
  write_text_file_atomic(csv_path, sweep_csv(table));
  const int csv_fd = ::open(csv_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (csv_fd < 0) throw IOError(csv_path + ": cannot open for appending (" + std::strerror(errno) + ")");
  struct CloseFd {
    int fd;
    ~CloseFd() { ::close(fd); }
  } close_csv{csv_fd};

  int total_rows = 0, row_no = 0;
  for (const auto& t : tasks) total_rows += static_cast<int>(t.runs.size());
  auto accept = [&](SweepRow r, const Task& t) {
    r.content_hash = t.hash;
    journal.append(r);
    const std::string line = sweep_csv_line(r);
    if (::write(csv_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      throw IOError(csv_path + ": cannot append a row");
    if (progress) {
      RunRecord rec;
      rec.name = r.mesh + " " + r.run + (r.group.empty() ? "" : " (" + r.group + ")");
      rec.status = r.status;
      rec.message = r.error;
      rec.exit_code = r.exit_code;
      rec.seconds = r.seconds;
      progress(row_no, total_rows, rec);
    }
    ++row_no;
    table.push_back(std::move(r));
  };
  // The error row of a run of task t that left no row of its own.
  auto accept_missing = [&](const Task& t, int id, const std::string& error, int exit_code, Clock::time_point start) {
    SweepRow r;
    r.mesh = t.mesh;
    r.run = c.runs[static_cast<size_t>(id)].name;
    r.run_index = id;
    r.options_hash = options_hash[static_cast<size_t>(id)];
    r.status = "error";
    r.error = error;
    r.exit_code = exit_code;
    r.seconds = since(start);
    accept(std::move(r), t);
  };

  // A forked worker inherits this process's OpenMP thread pool without its threads and would wait
  // for them forever in its first factorization (core/fork_safety.h): after one, run here.
  rep.in_process = openmp_may_have_started();
  if (rep.in_process && !tasks.empty())
    std::fprintf(stderr,
                 "orbifold: sweep: this process has already run a factorization (OpenMP threads), so the %zu "
                 "meshes run in this process one after another instead of in %d forked workers\n",
                 tasks.size(), c.jobs);
  for (size_t k = 0; rep.in_process && k < tasks.size(); ++k) {
    const Task& t = tasks[k];
    const auto start = Clock::now();
    const std::string keep = c.keep_outputs ? dir + "/meshes/" + keep_folder_name(t.mesh) : std::string();
    if (!keep.empty()) fs::create_directories(keep, ec);
    std::vector<SweepRow> rows;
    std::string failure;
    try {
      rows = sweep_one_mesh(t.mesh, c, t.runs, keep);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    std::set<int> received;
    for (SweepRow& r : rows) {
      received.insert(r.run_index);
      accept(std::move(r), t);
    }
    for (int id : t.runs)
      if (!received.count(id)) accept_missing(t, id, failure.empty() ? "the mesh's run ended without its row" : failure, 5, start);
    ++rep.processed;
  }

  std::fflush(nullptr);  // nothing buffered may be written twice by the children
  std::vector<Worker> active;
  size_t next = rep.in_process ? tasks.size() : 0;
  while (next < tasks.size() || !active.empty()) {
    while (next < tasks.size() && static_cast<int>(active.size()) < c.jobs) {
      const Task& t = tasks[next];
      const std::string keep =
          c.keep_outputs ? dir + "/meshes/" + keep_folder_name(t.mesh) : std::string();
      if (!keep.empty()) fs::create_directories(keep, ec);
      int p[2];
      if (::pipe2(p, O_CLOEXEC) != 0) throw IOError(std::string("sweep: cannot create a pipe (") + std::strerror(errno) + ")");
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(p[0]);
        ::close(p[1]);
        throw IOError(std::string("sweep: cannot start a worker process (") + std::strerror(errno) + ")");
      }
      if (pid == 0) {  // worker: one mesh, its rows as JSON lines on the pipe
        // Only the pipe: the journal's lock must end with the sweep, not with an orphaned worker.
        ::close(p[0]);
        ::close(journal.fd());
        ::close(csv_fd);
        for (const auto& other : active) ::close(other.fd);
        std::signal(SIGPIPE, SIG_DFL);
        try {
          for (const auto& r : sweep_one_mesh(t.mesh, c, t.runs, keep)) write_all(p[1], sweep_row_to_json(r).dump() + "\n");
        } catch (...) {
          ::_exit(5);
        }
        ::close(p[1]);
        ::_exit(0);
      }
      ::close(p[1]);
      Worker w;
      w.pid = pid;
      w.fd = p[0];
      w.task = next++;
      w.start = Clock::now();
      active.push_back(std::move(w));
    }
    std::vector<pollfd> fds;
    for (const auto& w : active) fds.push_back({w.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw IOError(std::string("sweep: poll failed (") + std::strerror(errno) + ")");
    }
    for (size_t i = active.size(); i-- > 0;) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = active[i];
      char buf[65536];
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.buf.append(buf, static_cast<size_t>(n));
        size_t e;
        while ((e = w.buf.find('\n')) != std::string::npos) {
          const std::string line = w.buf.substr(0, e);
          w.buf.erase(0, e + 1);
          SweepRow r = sweep_row_from_json(json::parse(line));
          w.received.insert(r.run_index);
          accept(std::move(r), tasks[w.task]);
        }
        continue;
      }
      // End of the worker's rows.
      ::close(w.fd);
      int status = 0;
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      const Task& t = tasks[w.task];
      const bool clean_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!clean_exit || w.received.size() < t.runs.size()) ++rep.crashed;
      for (int id : t.runs) {
        if (w.received.count(id)) continue;
        int code = 5;
        const std::string error =
            clean_exit ? "the worker process for this mesh ended without its row" : death_message(status, &code);
        accept_missing(t, id, error, code, w.start);
      }
      ++rep.processed;
      active.erase(active.begin() + static_cast<long>(i));
    }
  }

  sort_sweep_rows(table);
  rep.complete = static_cast<int>(table.size()) == rep.in_shard * static_cast<int>(c.runs.size());
  rep.rows = table;
  write_text_file_atomic(csv_path, sweep_csv(table));
  rep.summary = sweep_summary(table);
  rep.summary["sweep"] = {{"name", c.name},
                          {"inputs", c.inputs},
                          {"listed", rep.listed},
                          {"ignored_files", rep.ignored},
                          {"duplicates", listed.duplicates},
                          {"shard", c.shard.to_string()},
                          {"in_shard", rep.in_shard},
                          {"already_done", rep.already_done},
                          {"processed", rep.processed},
                          {"crashed_workers", rep.crashed},
                          {"complete", rep.complete},
                          {"jobs", c.jobs},
                          {"workers", rep.in_process ? "in-process (this process had run a factorization: forked "
                                                       "workers would wait for its OpenMP threads)"
                                                     : "forked"},
                          {"wall_s", since(t0)}};
  write_text_file_atomic(dir + "/summary.json", rep.summary.dump(2) + "\n");
  write_sweep_picture(table, dir + "/sweep.png", c.name + (c.shard.count > 1 ? " (shard " + c.shard.to_string() + ")" : ""));
  return rep;
}

}  // namespace orb
