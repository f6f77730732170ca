// Dataset sweeps (experiments/sweep*.h): input listing, shards, the row formats, the journal,
// and whole sweeps over generated meshes with bad ones in the middle: every file gets its row,
// a stopped or killed sweep resumed gives the same table, shards merge into the unsharded one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "orbifold/core/errors.h"
#include "orbifold/core/fork_safety.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/sweep.h"
#include "orbifold/experiments/sweep_journal.h"
#include "orbifold/experiments/sweep_table.h"
#include "orbifold/groups/group.h"
#include "test_helpers.h"

namespace fs = std::filesystem;
using nlohmann::json;
using orb::test::message_of;
using orb::test::TempDir;

namespace orb {
namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& p, const std::string& text) {
  fs::create_directories(fs::path(p).parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// A small mixed dataset; the bad files sort between good ones. Returns the file names.
std::vector<std::string> make_dataset(const std::string& dir) {
  fs::create_directories(dir + "/sub");
  write_mesh(dir + "/a_sphere.obj", make_icosphere(2));
  write_mesh(dir + "/b_torus.off", make_torus(16, 8));
  // Three faces on one edge: non-manifold.
  write_file(dir + "/c_nonmanifold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  write_file(dir + "/d_garbage.ply", "this is not a PLY file\n");
  write_mesh(dir + "/e_disk.obj", make_disk(6));
  write_mesh(dir + "/f_sphere.ply", make_icosphere(2, 0.1, 7));
  write_file(dir + "/notes.txt", "not a mesh\n");
  write_mesh(dir + "/sub/g_annulus.obj", make_annulus(16, 4));
  return {"a_sphere.obj", "b_torus.off", "c_nonmanifold.obj", "d_garbage.ply", "e_disk.obj", "f_sphere.ply",
          "sub/g_annulus.obj"};
}

SweepConfig auto_sweep(const std::string& input) {
  SweepConfig c;
  c.inputs = {input};
  RunConfig r;
  r.name = "auto";
  r.group = kAutoGroup;
  c.runs = {r};
  return c;
}

/// The table without the seconds column (the only one that differs between equal runs).
std::vector<std::string> rows_without_time(const std::vector<SweepRow>& rows) {
  std::vector<std::string> out;
  for (SweepRow r : rows) {
    r.seconds = 0;
    out.push_back(sweep_csv_line(r));
  }
  return out;
}

/// Splits one CSV line (RFC 4180 quoting) into cells.
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\n') {
      cells.back() += c;
    }
  }
  return cells;
}

TEST(SweepHash, Fnv1aKnownValues) {
  // The published FNV-1a 64 test vectors: shard assignments rest on them staying fixed.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(hex64(0xaf63dc4c8601ec8cULL), "af63dc4c8601ec8c");
  TempDir t("sweep_hash");
  write_file(t / "f.txt", "foobar");
  EXPECT_EQ(file_content_hash(t / "f.txt"), "85944171f73967e8");
  EXPECT_EQ(file_content_hash(t / "missing.obj"), "");
}

TEST(SweepShard, DisjointCompleteStable) {
  std::vector<std::string> all;
  for (int i = 0; i < 300; ++i) all.push_back("data/set" + std::to_string(i % 7) + "/mesh_" + std::to_string(i) + ".obj");
  for (int n : {1, 2, 3, 8}) {
    std::multiset<std::string> seen;
    for (int k = 1; k <= n; ++k) {
      const auto part = shard_meshes(all, {k, n});
      EXPECT_FALSE(part.empty()) << k << "/" << n;
      for (const auto& m : part) {
        EXPECT_EQ(shard_of(m, n), k);
        seen.insert(m);
      }
    }
    // Complete and disjoint: every path exactly once over the shards.
    EXPECT_EQ(seen.size(), all.size());
    for (const auto& m : all) EXPECT_EQ(seen.count(m), 1u) << m;
  }
  // Stable: a path's shard depends on the path only, not on the other inputs or their order.
  std::vector<std::string> fewer(all.begin() + 100, all.end()), reversed(all.rbegin(), all.rend());
  fewer.push_back("another/new_mesh.off");
  for (int n : {2, 8}) {
    for (int k = 1; k <= n; ++k) {
      const auto a = shard_meshes(all, {k, n});
      const std::set<std::string> in_a(a.begin(), a.end());
      for (const auto& m : shard_meshes(fewer, {k, n}))
        if (m != "another/new_mesh.off") EXPECT_TRUE(in_a.count(m)) << m;
      const auto r = shard_meshes(reversed, {k, n});
      EXPECT_EQ(std::set<std::string>(r.begin(), r.end()), in_a);
    }
    EXPECT_EQ(shard_of("a", n), static_cast<int>(1 + 0xaf63dc4c8601ec8cULL % static_cast<unsigned>(n)));
  }
}

TEST(SweepShard, ParseShard) {
  const ShardSpec s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.to_string(), "3/8");
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "2", "", "1/2/3", "-1/2", "1/ 2"})
    EXPECT_NE(message_of<InputError>([&] { parse_shard(bad); }).find("--shard"), std::string::npos) << bad;
  EXPECT_NE(message_of<InputError>([] { parse_shard("0/4"); }).find("1..4"), std::string::npos);
}

TEST(SweepAutoGroup, EverySurfaceTypeGetsAGroupOfItsTopology) {
  for (SurfaceType t : all_surface_types()) {
    const char* name = auto_group_name(t);
    if (t == SurfaceType::Other) {
      EXPECT_EQ(name, nullptr);
      continue;
    }
    ASSERT_NE(name, nullptr) << to_string(t);
    EXPECT_EQ(find_group(name).topology, t) << to_string(t) << " -> " << name;
  }
}

TEST(SweepTable, CsvLineHasOneCellPerColumnAndQuotes) {
  const std::string header = sweep_csv_header();
  EXPECT_EQ(header,
            "mesh,run,group,status,error,vertices,faces,genus,boundary_loops,seconds,mean_K,median_K,p95_K,max_K,flips,"
            "collapsed,solver\n");
  SweepRow r;
  r.mesh = "dir,with comma/m \"q\".obj";
  r.run = "auto";
  r.status = "error";
  r.error = "bad: line 3\nsecond line";
  r.seconds = 0.12345;
  r.max_K = std::numeric_limits<double>::infinity();
  const std::string line = sweep_csv_line(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  const auto cells = csv_cells(line);
  ASSERT_EQ(cells.size(), sweep_columns().size());
  EXPECT_EQ(cells[0], r.mesh);
  EXPECT_EQ(cells[4], "bad: line 3 second line");
  EXPECT_EQ(cells[5], "");  // vertices unknown
  EXPECT_EQ(cells[9], "0.123");
  EXPECT_EQ(cells[10], "");  // mean_K none
  EXPECT_EQ(cells[13], "inf");
}

TEST(SweepTable, JournalJsonRoundTrip) {
  SweepRow r;
  r.mesh = "m.obj";
  r.run = "442";
  r.group = "442";
  r.status = "ok";
  r.vertices = 10;
  r.faces = 16;
  r.genus = 0;
  r.boundary_loops = 0;
  r.seconds = 0.1 + 0.2;
  r.mean_K = 1.0 / 3.0 + 1;
  r.median_K = 1.2;
  r.p95_K = 2.5;
  r.max_K = std::numeric_limits<double>::infinity();
  r.flips = 0;
  r.collapsed = 1;
  r.solver = "cholmod";
  r.content_hash = "00ff";
  r.options_hash = "ab";
  r.run_index = 2;
  const SweepRow b = sweep_row_from_json(json::parse(sweep_row_to_json(r).dump()));
  EXPECT_EQ(sweep_csv_line(b), sweep_csv_line(r));
  EXPECT_EQ(b.key(), r.key());
  EXPECT_EQ(b.seconds, r.seconds);  // exact
  EXPECT_EQ(b.mean_K, r.mean_K);
  EXPECT_TRUE(std::isinf(b.max_K));
  EXPECT_EQ(b.run_index, 2);
  json j = sweep_row_to_json(r);
  j.erase("options_hash");
  EXPECT_NE(message_of<ConfigError>([&] { sweep_row_from_json(j); }).find("options_hash"), std::string::npos);
}

TEST(SweepJournal, TornLineIgnoredAndClosedOffLockRefusesSecondWriter) {
  TempDir t("sweep_journal");
  const std::string p = t / kSweepJournalName;
  SweepRow r;
  r.mesh = "a.obj";
  r.run = "x";
  r.status = "ok";
  // One whole row, then half a row (a write cut off by a kill).
  const std::string whole = sweep_row_to_json(r).dump() + "\n";
  write_file(p, whole + whole.substr(0, whole.size() / 2));
  int bad = -1;
  EXPECT_EQ(read_sweep_journal(p, &bad).size(), 1u);
  EXPECT_EQ(bad, 1);
  {
    SweepJournal j(p);
    EXPECT_EQ(j.existing().size(), 1u);
    r.mesh = "b.obj";
    j.append(r);
    EXPECT_NE(message_of<InputError>([&] { SweepJournal second(p); }).find("another sweep"), std::string::npos);
  }
  const auto rows = read_sweep_journal(p, &bad);
  ASSERT_EQ(rows.size(), 2u);  // the new row is on a line of its own
  EXPECT_EQ(rows[1].mesh, "b.obj");
  EXPECT_EQ(bad, 1);
  SweepJournal again(p);  // the lock went with the first writer
}

TEST(SweepInputs, FolderListGlobAndErrors) {
  TempDir t("sweep_inputs");
  const auto names = make_dataset(t / "data");
  const SweepInputList l = list_sweep_inputs({t / "data"}, "");
  ASSERT_EQ(l.meshes.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(l.meshes[i], (t.path() / "data" / names[i]).string());
  ASSERT_EQ(l.ignored.size(), 1u);
  EXPECT_EQ(fs::path(l.ignored[0]).filename(), "notes.txt");
  // A list file: comments, blank lines, relative entries (against the list's folder), a missing
  // entry kept (it gets its error row), repeats counted once.
  write_file(t / "list.txt", "# meshes\n\ndata/a_sphere.obj\n  data/e_disk.obj  \nnot_there.off\ndata/a_sphere.obj\n");
  const SweepInputList fl = list_sweep_inputs({"list.txt"}, t.path().string());
  ASSERT_EQ(fl.meshes.size(), 3u);
  EXPECT_EQ(fl.meshes[1], (t.path() / "data/e_disk.obj").string());
  EXPECT_EQ(fl.meshes[2], (t.path() / "not_there.off").string());
  EXPECT_EQ(fl.duplicates, 1);
  const SweepInputList g = list_sweep_inputs({t / "data/*_sphere.*"}, "");
  ASSERT_EQ(g.meshes.size(), 2u);
  EXPECT_EQ(fs::path(g.meshes[1]).filename(), "f_sphere.ply");
  fs::create_directories(t / "empty");
  write_file(t / "empty/readme.md", "x");
  EXPECT_NE(message_of<InputError>([&] { list_sweep_inputs({t / "empty"}, ""); }).find("no mesh files"), std::string::npos);
  EXPECT_NE(message_of<InputError>([&] { list_sweep_inputs({t / "nope"}, ""); }).find("no such file"), std::string::npos);
  EXPECT_NE(message_of<InputError>([&] { list_sweep_inputs({t / "data/*.stl"}, ""); }).find("no file matches"),
            std::string::npos);
}

TEST(SweepRun, EveryFileGetsItsRowBadMeshesInTheMiddle) {
  TempDir t("sweep_run");
  const auto names = make_dataset(t / "data");
  fs::create_directories(t / "out");
  SweepConfig c = auto_sweep(t / "data");
  c.jobs = 2;
  const SweepReport rep = run_sweep(c, t / "out");
  EXPECT_TRUE(rep.complete);
  EXPECT_EQ(rep.processed, static_cast<int>(names.size()));
  ASSERT_EQ(rep.rows.size(), names.size());
  std::map<std::string, SweepRow> by;
  for (const auto& r : rep.rows) by[fs::path(r.mesh).lexically_relative(t.path() / "data").generic_string()] = r;
  const std::map<std::string, std::string> group = {{"a_sphere.obj", "442"}, {"b_torus.off", "o"}, {"e_disk.obj", "*2222"},
                                                    {"f_sphere.ply", "442"}, {"sub/g_annulus.obj", "**"}};
  for (const auto& [name, g] : group) {
    ASSERT_TRUE(by.count(name)) << name;
    const SweepRow& r = by.at(name);
    EXPECT_EQ(r.status, "ok") << name << ": " << r.error;
    EXPECT_EQ(r.group, g) << name;
    EXPECT_EQ(r.error, "");
    EXPECT_GE(r.mean_K, 1.0) << name;  // sigma_max / sigma_min
    EXPECT_LE(r.median_K, r.p95_K);
    EXPECT_LE(r.p95_K, r.max_K);
    EXPECT_EQ(r.flips, 0);
    EXPECT_FALSE(r.solver.empty());
    const TriMesh m = read_mesh((t.path() / "data" / name).string());
    EXPECT_EQ(r.vertices, m.num_vertices());
    EXPECT_EQ(r.faces, m.num_faces());
  }
  EXPECT_EQ(by.at("b_torus.off").genus, 1);
  EXPECT_EQ(by.at("sub/g_annulus.obj").boundary_loops, 2);
  const SweepRow& nm = by.at("c_nonmanifold.obj");
  EXPECT_EQ(nm.status, "error");
  EXPECT_EQ(nm.exit_code, 2);
  EXPECT_NE(nm.error.find("non-manifold"), std::string::npos) << nm.error;
  EXPECT_EQ(nm.faces, 3);  // the report of the mesh as read
  const SweepRow& gb = by.at("d_garbage.ply");
  EXPECT_EQ(gb.status, "error");
  EXPECT_EQ(gb.exit_code, 2);
  EXPECT_EQ(gb.faces, -1);
  EXPECT_NE(gb.error.find("d_garbage.ply"), std::string::npos) << gb.error;
  // sweep.csv: the header and one line per row, in table order; the journal holds every row.
  const std::string csv = slurp(t / "out/sweep.csv");
  EXPECT_EQ(csv, sweep_csv(rep.rows));
  EXPECT_EQ(read_sweep_journal(t / ("out/" + std::string(kSweepJournalName))).size(), names.size());
  const json s = json::parse(slurp(t / "out/summary.json"));
  EXPECT_EQ(s.at("rows"), names.size());
  EXPECT_EQ(s.at("ok"), 5);
  EXPECT_NEAR(s.at("pass_rate").get<double>(), 5.0 / 7.0, 1e-12);
  EXPECT_EQ(s.at("status_counts").at("error"), 2);
  EXPECT_EQ(s.at("sweep").at("ignored_files").size(), 1u);
  EXPECT_GT(fs::file_size(t / "out/sweep.png"), 1000u);
}

// CHOLMOD's supernodal factorization leaves GNU libgomp threads behind; a worker forked after it
// waited forever for them in its own first factorization (found with the whole test binary in one
// process; also `orbifold run` of a folder with an embed before a sweep, or Python embed then sweep).
// Now such a sweep runs its meshes in-process, says so, and gives the table a fresh process gives.
TEST(SweepRun, AfterAFactorizationInThisProcessTheSweepRunsInProcessWithTheSameTable) {
  TempDir t("sweep_after_factor");
  make_dataset(t / "data");
  fs::create_directories(t / "fresh");
  fs::create_directories(t / "after");
  SweepConfig c = auto_sweep(t / "data");
  c.jobs = 2;
  // The reference table from forked workers, in a child process that has not factorized.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    alarm(300);
    try {
      const SweepReport r = run_sweep(c, t / "fresh");
      ::_exit(!r.in_process && r.complete ? 0 : 1);
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the reference sweep failed: " << status;

  EmbedOptions o;
  o.solver = LinearSolver::Cholmod;
  ASSERT_TRUE(embed(make_icosphere(3), find_group("442"), {0, 1, 2}, o).usable());
  ASSERT_TRUE(openmp_may_have_started());
  alarm(300);  // a hang (the bug) fails the test instead of the ctest time limit
  const SweepReport rep = run_sweep(c, t / "after");
  alarm(0);
  EXPECT_TRUE(rep.in_process);
  EXPECT_TRUE(rep.complete);
  std::vector<SweepRow> fresh = read_sweep_journal(t / ("fresh/" + std::string(kSweepJournalName)));
  sort_sweep_rows(fresh);
  EXPECT_EQ(rows_without_time(rep.rows), rows_without_time(fresh));
  EXPECT_EQ(rep.rows.size(), 7u);
  const json s = json::parse(slurp(t / "after/summary.json"));
  EXPECT_NE(s.at("sweep").at("workers").get<std::string>().find("in-process"), std::string::npos);
}

TEST(SweepRun, StoppedAfterKMeshesThenResumedGivesTheSameTable) {
  TempDir t("sweep_resume");
  const auto names = make_dataset(t / "data");
  fs::create_directories(t / "full");
  fs::create_directories(t / "part");
  SweepConfig c = auto_sweep(t / "data");
  const SweepReport full = run_sweep(c, t / "full");
  c.max_meshes = 3;
  const SweepReport first = run_sweep(c, t / "part");
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.processed, 3);
  EXPECT_EQ(first.rows.size(), 3u);
  EXPECT_EQ(slurp(t / "part/sweep.csv"), sweep_csv(first.rows));
  c.max_meshes = 0;
  const SweepReport second = run_sweep(c, t / "part");
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.already_done, 3);
  EXPECT_EQ(second.processed, static_cast<int>(names.size()) - 3);
  EXPECT_EQ(rows_without_time(second.rows), rows_without_time(full.rows));
  // The rows done before were kept, not recomputed (their times are the first run's).
  for (const auto& r : first.rows) {
    const auto it = std::find_if(second.rows.begin(), second.rows.end(), [&](const SweepRow& x) { return x.mesh == r.mesh; });
    ASSERT_NE(it, second.rows.end());
    EXPECT_EQ(it->seconds, r.seconds);
  }
  // Nothing left: a re-run computes nothing and writes the same table.
  const SweepReport third = run_sweep(c, t / "part");
  EXPECT_EQ(third.processed, 0);
  EXPECT_EQ(third.already_done, static_cast<int>(names.size()));
  EXPECT_EQ(sweep_csv(third.rows), sweep_csv(second.rows));
  // A changed mesh file or a changed option recomputes exactly the rows it concerns.
  write_mesh(t / "data/a_sphere.obj", make_icosphere(2, 0.05, 3));
  EXPECT_EQ(run_sweep(c, t / "part").processed, 1);
  c.runs[0].embed.weights = WeightType::MeanValue;
  EXPECT_EQ(run_sweep(c, t / "part").processed, static_cast<int>(names.size()));
}

TEST(SweepRun, KilledSweepResumedGivesTheSameTable) {
  TempDir t("sweep_kill");
  fs::create_directories(t / "data");
  for (int i = 0; i < 12; ++i) write_mesh(t / ("data/m" + std::to_string(i) + ".obj"), make_icosphere(3, 0.05, 10 + i));
  fs::create_directories(t / "full");
  fs::create_directories(t / "killed");
  const SweepConfig c = auto_sweep(t / "data");
  const SweepReport full = run_sweep(c, t / "full");
  const std::string journal = t / ("killed/" + std::string(kSweepJournalName));
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      run_sweep(c, t / "killed");
    } catch (...) {
    }
    ::_exit(0);
  }
  // Kill (SIGKILL: no clean-up) as soon as the first row is in the journal.
  const auto t0 = std::chrono::steady_clock::now();
  while (read_sweep_journal(journal).empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const size_t done = read_sweep_journal(journal).size();
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, 12u) << "the sweep finished before it could be killed";
  const SweepReport resumed = run_sweep(c, t / "killed");  // the lock died with the sweep
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.already_done, static_cast<int>(done));
  EXPECT_EQ(rows_without_time(resumed.rows), rows_without_time(full.rows));
}

TEST(SweepRun, ShardsMergeIntoTheUnshardedTable) {
  TempDir t("sweep_shards");
  make_dataset(t / "data");
  SweepConfig c = auto_sweep(t / "data");
  fs::create_directories(t / "all");
  const SweepReport all = run_sweep(c, t / "all");
  std::vector<std::string> dirs;
  size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    c.shard = {k, 3};
    const std::string d = t / ("shard" + std::to_string(k));
    fs::create_directories(d);
    const SweepReport r = run_sweep(c, d);
    EXPECT_EQ(r.in_shard, static_cast<int>(r.rows.size()));
    for (const auto& row : r.rows) EXPECT_EQ(shard_of(row.mesh, 3), k);
    total += r.rows.size();
    dirs.push_back(d);
  }
  EXPECT_EQ(total, all.rows.size());
  const auto merged = merge_sweeps(dirs, t / "merged", false);
  EXPECT_EQ(rows_without_time(merged), rows_without_time(all.rows));
  EXPECT_EQ(slurp(t / "merged/sweep.csv"), sweep_csv(merged));
  EXPECT_TRUE(fs::exists(t / "merged/sweep.png"));
  // Merging a folder twice takes its rows once; a folder of other options is refused.
  EXPECT_EQ(merge_sweep_rows({dirs[0], dirs[0], dirs[1], dirs[2]}).size(), all.rows.size());
  c.shard = {};
  c.runs[0].embed.weights = WeightType::Uniform;
  fs::create_directories(t / "uniform");
  run_sweep(c, t / "uniform");
  EXPECT_NE(message_of<InputError>([&] { merge_sweep_rows({t / "all", t / "uniform"}); }).find("different mesh contents or options"),
            std::string::npos);
  EXPECT_NE(message_of<InputError>([&] { merge_sweep_rows({t / "data"}); }).find("holds no sweep"), std::string::npos);
  EXPECT_NE(message_of<InputError>([&] { merge_sweeps({t / "all"}, t / "all", false); }).find("one of the folders"),
            std::string::npos);
}

TEST(SweepKind, UnknownKeysAndBadValuesNameTheKey) {
  ExperimentSource src;
  src.file = "s.json";
  auto msg = [&](const json& j) { return message_of<ConfigError>([&] { parse_experiment(j, src); }); };
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"jobz", 2}}).find("jobz: unknown key"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"runs", {{{"name", "a"}, {"bogus", 1}}}}}).find("runs[0].bogus"),
            std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"marks", {1, 2, 3}}}).find("marks"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"shard", "3/2"}}).find("shard"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"jobs", 0}}).find("jobs"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", 3}}).find("inputs"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"group", "nope"}}).find("group"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}, {"inputs", "d"}, {"outputs", {{"pngg", true}}}}).find("outputs.pngg"), std::string::npos);
  EXPECT_NE(msg({{"kind", "sweep"}}).find("inputs"), std::string::npos);
}

TEST(SweepKind, ResolvedConfigParsesBackToItself) {
  ExperimentSource src;
  src.file = "s.json";
  const json j = {{"kind", "sweep"},  {"name", "ds"}, {"inputs", {"a", "b/*.obj"}}, {"jobs", 3}, {"shard", "2/5"},
                  {"weights", "mvc"}, {"runs", {{{"name", "auto"}}, {{"name", "p4"}, {"group", "442"}}}}};
  const auto e = parse_experiment(j, src);
  const json r = e->resolved_json();
  EXPECT_EQ(r.at("runs")[0].at("group"), "auto");
  EXPECT_EQ(r.at("runs")[1].at("group"), "442");
  EXPECT_EQ(r.at("runs")[1].at("weights"), "mvc");  // top-level run keys are defaults
  EXPECT_EQ(r.at("shard"), "2/5");
  EXPECT_EQ(parse_experiment(r, src)->resolved_json(), r);
  const auto single = parse_experiment({{"kind", "sweep"}, {"inputs", "a"}, {"group", "*442"}}, src);
  EXPECT_EQ(single->resolved_json().at("runs")[0].at("name"), "*442");
}

TEST(SweepKind, RunsThroughTheExperimentLayerInPlaceAndRefusesForeignFolders) {
  TempDir t("sweep_kind");
  make_dataset(t / "data");
  write_file(t / "s.json", json({{"kind", "sweep"}, {"inputs", "data"}, {"max_meshes", 2}}).dump());
  RunExperimentOptions o;
  o.progress = false;
  auto e = load_experiment(t / "s.json");
  ExperimentSummary s = run_experiment(*e, t / "out", o);
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].status, "incomplete");
  EXPECT_EQ(s.exit_code(), 0);
  for (const char* f : {"sweep.csv", "sweep.rows.jsonl", "summary.json", "sweep.png", "config.resolved.json", "meta.json",
                        ".orbifold-manifest.json"})
    EXPECT_TRUE(fs::exists(t / ("out/" + std::string(f)))) << f;
  EXPECT_FALSE(fs::exists(t / "out.partial-" + std::to_string(::getpid())));
  // Resumed through the same layer (no staging folder: the journal stays).
  e = load_experiment(t / "s.json", {"max_meshes=0"});
  s = run_experiment(*e, t / "out", o);
  EXPECT_EQ(s.runs[0].status, "ok");
  EXPECT_EQ(json::parse(slurp(t / "out/meta.json")).at("sweep").at("already_done"), 2);
  EXPECT_EQ(read_sweep_journal(t / "out/sweep.rows.jsonl").size(), 7u);
  // A folder of other files, or another kind's output, is refused and left alone.
  write_file(t / "foreign/mine.txt", "keep");
  EXPECT_NE(message_of<InputError>([&] { run_experiment(*e, t / "foreign", o); }).find("holds no orbifold output"),
            std::string::npos);
  EXPECT_EQ(fs::directory_iterator(t / "foreign") == fs::directory_iterator(), false);
  EXPECT_FALSE(fs::exists(t / "foreign/sweep.csv"));
  // With force, beside the foreign files; a foreign file under one of our names stops it first.
  write_file(t / "clash/sweep.csv", "theirs");
  o.force = true;
  EXPECT_NE(message_of<IOError>([&] { run_experiment(*e, t / "clash", o); }).find("did not write"), std::string::npos);
  EXPECT_EQ(slurp(t / "clash/sweep.csv"), "theirs");
  run_experiment(*e, t / "foreign", o);
  EXPECT_EQ(slurp(t / "foreign/mine.txt"), "keep");
  EXPECT_TRUE(fs::exists(t / "foreign/sweep.csv"));
}

TEST(SweepRun, KeepOutputsWritesOneFolderPerMeshAndRun) {
  TempDir t("sweep_keep");
  fs::create_directories(t / "data");
  write_mesh(t / "data/s.obj", make_icosphere(1));
  write_file(t / "data/bad.obj", "v 0 0 0\n");
  fs::create_directories(t / "out");
  SweepConfig c = auto_sweep(t / "data");
  c.keep_outputs = true;
  c.outputs.png = c.outputs.svg = false;
  run_sweep(c, t / "out");
  int with_embedding = 0, with_error = 0;
  for (const auto& d : fs::directory_iterator(t / "out/meshes")) {
    const json s = json::parse(slurp((d.path() / "auto/summary.json").string()));
    if (fs::exists(d.path() / "auto/embedding.obj")) ++with_embedding;
    if (s.value("status", "") == "error") ++with_error;
  }
  EXPECT_EQ(with_embedding, 1);
  EXPECT_EQ(with_error, 1);
}

/// Runs the CLI (arguments quoted); returns the exit code, stdout+stderr in *out.
int cli(const std::vector<std::string>& args, const TempDir& t, std::string* out) {
  std::string cmd = std::string("'") + ORB_CLI + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > '" + (t / "cli.txt") + "' 2>&1";
  const int st = std::system(cmd.c_str());
  *out = slurp(t / "cli.txt");
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

TEST(SweepCli, ShardsMergeAndExitCodes) {
  TempDir t("sweep_cli");
  make_dataset(t / "data");
  std::string out;
  ASSERT_EQ(cli({"sweep", t / "data", "--group", "auto", "--jobs", "2", "--out", t / "all"}, t, &out), 0) << out;
  EXPECT_NE(out.find("7 meshes listed, 7 in shard 1/1 (0 already done, 7 run now), 7 rows: 5 ok"), std::string::npos) << out;
  for (const char* k : {"1", "2"})
    ASSERT_EQ(cli({"sweep", t / "data", "--shard", std::string(k) + "/2", "--out", t / ("s" + std::string(k))}, t, &out), 0)
        << out;
  ASSERT_EQ(cli({"sweep-merge", t / "s1", t / "s2", "--out", t / "merged"}, t, &out), 0) << out;
  EXPECT_EQ(rows_without_time(merge_sweep_rows({t / "merged"})), rows_without_time(merge_sweep_rows({t / "all"})));
  ASSERT_EQ(cli({"sweep", t / "data", "--out", t / "all"}, t, &out), 0) << out;
  EXPECT_NE(out.find("(7 already done, 0 run now)"), std::string::npos) << out;
  // Bad values exit 2 before any folder is made; a mistyped option exits 1.
  EXPECT_EQ(cli({"sweep", t / "data", "--shard", "3/2", "--out", t / "x"}, t, &out), 2);
  EXPECT_NE(out.find("--shard 3/2"), std::string::npos) << out;
  EXPECT_EQ(cli({"sweep", t / "nothing", "--out", t / "x"}, t, &out), 2);
  EXPECT_NE(out.find("no such file or folder"), std::string::npos) << out;
  EXPECT_EQ(cli({"sweep", t / "data", "--group", "p99", "--out", t / "x"}, t, &out), 2);
  EXPECT_FALSE(fs::exists(t / "x"));
  EXPECT_EQ(cli({"sweep", t / "data", "--jobz", "2", "--out", t / "x"}, t, &out), 1);
  EXPECT_EQ(cli({"sweep-merge", t / "data", "--out", t / "x"}, t, &out), 2);
  EXPECT_NE(out.find("holds no sweep"), std::string::npos) << out;
}

}  // namespace
}  // namespace orb
