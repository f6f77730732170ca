// The orbifold CLI on bad input: every BAD mesh of shared/meshes, malformed files written here,
// and bad marks / options. Each must exit with the README's code, print one line on stderr that
// starts with "orbifold: " and names the problem, and leave no output folder behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "orbifold/core/generators.h"
#include <nlohmann/json.hpp>

#include "orbifold/core/io.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A scratch folder per test, removed at the end.
class Scratch {
public:
  Scratch() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("orb_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path operator/(const std::string& name) const { return dir_ / name; }
  const fs::path& path() const { return dir_; }
  /// Runs the CLI with the arguments (each quoted); a run longer than two minutes counts as a hang.
  CliRun run(const std::vector<std::string>& args) const {
    std::string cmd;
    if (fs::exists("/usr/bin/timeout")) cmd = "/usr/bin/timeout 120 ";
    cmd += quote(ORB_CLI);
    for (const auto& a : args) cmd += " " + quote(a);
    const fs::path o = dir_ / "stdout.txt", e = dir_ / "stderr.txt";
    cmd += " > " + quote(o.string()) + " 2> " + quote(e.string());
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.out = slurp(o);
    r.err = slurp(e);
    fs::remove(o);
    fs::remove(e);
    EXPECT_NE(r.rc, 124) << "the CLI hung (killed after 120 s): " << cmd;
    return r;
  }

private:
  fs::path dir_;
};

std::string write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string l;
  while (std::getline(ss, l)) v.push_back(l);
  return v;
}

/// stderr is exactly one line, starting with "orbifold: ".
void expect_one_error_line(const CliRun& r) {
  const auto l = lines_of(r.err);
  EXPECT_EQ(l.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_EQ(r.err.rfind("orbifold: ", 0), 0u) << "stderr:\n" << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

/// Nothing under the output name: neither the folder nor a staging folder beside it.
void expect_no_output(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out)) << out;
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    const std::string n = e.path().filename().string();
    EXPECT_NE(n.rfind(out.filename().string() + ".partial-", 0), 0u) << "left behind: " << e.path();
    EXPECT_NE(n.rfind(out.filename().string() + ".old-", 0), 0u) << "left behind: " << e.path();
  }
}

int as_int(const std::map<std::string, std::string>& row, const std::string& col) {
  const std::string& v = row.at(col);
  try {
    return std::stoi(v);
  } catch (...) {
    return 0;  // "NA"
  }
}

/// What the report must say about a mesh, from the MANIFEST's independent statistics: defects
/// (the report's problems) and topology (what a sphere group cannot take).
struct Expected {
  std::vector<std::string> defects, topology;
};
Expected expected_from_manifest(const std::map<std::string, std::string>& row) {
  Expected e;
  if (row.at("edge_manifold") == "no") {
    const int n = as_int(row, "nonmanifold_edges");
    e.defects.push_back((n > 0 ? std::to_string(n) + " " : std::string()) + "non-manifold edge");
  }
  if (row.at("vertex_manifold") == "no") e.defects.push_back("non-manifold vert");  // pinched vertices
  if (as_int(row, "components") > 1) e.defects.push_back(row.at("components") + " components");
  if (as_int(row, "non_tri_faces") > 0) e.defects.push_back(row.at("non_tri_faces") + " non-triangle face");
  if (as_int(row, "unref_vertices") > 0) e.defects.push_back(row.at("unref_vertices") + " unreferenced vert");
  if (as_int(row, "dup_faces") > 0) e.defects.push_back(row.at("dup_faces") + " duplicate face");
  if (as_int(row, "degenerate_faces") > 0) e.defects.push_back(row.at("degenerate_faces") + " degenerate face");
  if (as_int(row, "boundary_loops") > 0) e.topology.push_back("boundary");
  if (row.at("orientable") == "no" && row.at("edge_manifold") == "yes") e.topology.push_back("non-orientable");
  return e;
}

void expect_names(const std::string& msg, const std::vector<std::string>& words) {
  for (const auto& w : words) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not named in: " << msg;
}

/// A clean sphere mesh file for the option tests.
std::string sphere_file(const Scratch& s) {
  const std::string p = (s / "ico.obj").string();
  orb::write_mesh(p, orb::make_icosphere(2));
  return p;
}

}  // namespace

// ------------------------------------------------------------------------ shared BAD meshes

TEST(CliBadMeshes, EveryBadSharedMeshIsRefusedWithItsProblemNamed) {
  if (!orb::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  const Scratch s;
  int bad = 0;
  for (const auto& row : orb::test::manifest()) {
    if (row.at("note").rfind("BAD", 0) != 0) continue;
    ++bad;
    const std::string file = row.at("file");
    SCOPED_TRACE(file + " (" + row.at("note") + ")");
    const std::string path = orb::test::shared_dir() + "/meshes/" + file;
    const Expected e = expected_from_manifest(row);
    ASSERT_FALSE(e.defects.empty() && e.topology.empty()) << "a BAD mesh with no bad column";

    const CliRun info = s.run({"info", path});
    if (e.defects.empty()) {
      EXPECT_EQ(info.rc, 0) << "no defect in the manifest columns: the report should be clean";
    } else {
      EXPECT_EQ(info.rc, 2) << info.err;
      expect_one_error_line(info);
      expect_names(info.err, e.defects);
      EXPECT_NE(info.err.find(file), std::string::npos) << "the message names the file: " << info.err;
    }

    const fs::path out = s / ("out_" + file);
    const CliRun emb = s.run({"embed", path, "--group", "442", "--out", out.string()});
    EXPECT_EQ(emb.rc, 2) << emb.err;
    expect_one_error_line(emb);
    if (!e.defects.empty()) {
      expect_names(emb.err, e.defects);
    } else {
      expect_names(emb.err, {"442", "sphere"});
      expect_names(emb.err, e.topology);
    }
    expect_no_output(out);
  }
  EXPECT_GT(bad, 0) << "MANIFEST.tsv lists no BAD mesh";
}

// ------------------------------------------------------------------- malformed files, written here

TEST(CliBadMeshes, MalformedFilesNameFileAndLineOrOffset) {
  const Scratch s;
  std::mt19937 rng(12345);
  std::string garbage;
  for (int i = 0; i < 64; ++i) garbage += static_cast<char>(rng() & 0xff);
  const std::string ply_head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  struct Case {
    std::string name, bytes;
    std::string what;  // also in the message (empty: nothing more)
  };
  const std::vector<Case> cases = {
      {"truncated_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2", ":6:"},
      {"truncated_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1", ":3:"},
      {"index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", ":4:"},
      {"negative_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n", ":4:"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan"},
      {"inf.obj", "v 0 0 0\nv 1 1e999 0\nv 0 1 0\nf 1 2 3\n", ":2:"},
      {"binary.obj", std::string("v 0 0 0\n\0\1\2garbage", 18), ":2:"},
      {"absurd_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "2000000000"},
      {"index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", ":6:"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", ":4:"},
      {"truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n", ""},
      {"garbage.ply", ply_head + garbage, "byte offset"},
      {"truncated.ply", ply_head + std::string(20, '\0'), ""},
      {"truncated_faces.ply", ply_head + std::string(36, '\0') + "\3", "byte offset"},
      {"absurd_counts.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\1\2",
       "1000000000"},
      {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "end_header"},
      {"index_out_of_range.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
       ":13:"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(s / c.name, c.bytes);
    // file:line or file: byte offset N
    std::string escaped;
    for (char ch : c.name) escaped += ch == '.' ? std::string("\\.") : std::string(1, ch);
    const std::regex where(escaped + "(:[0-9]+:|: byte offset [0-9]+)");
    const CliRun info = s.run({"info", path});
    EXPECT_EQ(info.rc, 2) << info.err;
    expect_one_error_line(info);
    EXPECT_TRUE(std::regex_search(info.err, where)) << "no file:line or byte offset in: " << info.err;
    if (!c.what.empty()) expect_names(info.err, {c.what});
    const fs::path out = s / ("out_" + c.name);
    const CliRun emb = s.run({"embed", path, "--group", "442", "--out", out.string()});
    EXPECT_EQ(emb.rc, 2) << emb.err;
    expect_one_error_line(emb);
    EXPECT_TRUE(std::regex_search(emb.err, where)) << "no file:line or byte offset in: " << emb.err;
    expect_no_output(out);
  }
  // Missing and empty files name the file.
  for (const std::string name : {"missing.obj", "empty.obj", "unknown.xyz"}) {
    SCOPED_TRACE(name);
    if (name != "missing.obj") write_file(s / name, "");
    const CliRun r = s.run({"info", (s / name).string()});
    EXPECT_EQ(r.rc, 2) << r.err;
    expect_one_error_line(r);
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
}

// ---------------------------------------------------------------------- marks and option values

TEST(CliBadMeshes, BadMarksTopologyAndOptionValuesExitWith2) {
  const Scratch s;
  const std::string ico = sphere_file(s);
  const std::string torus = (s / "torus.obj").string();
  orb::write_mesh(torus, orb::make_torus(16, 8));
  struct Case {
    std::string name;
    std::vector<std::string> args;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"too few cones", {ico, "--cones", "1,2"}, {"needs 3", "got 2"}},
      {"too many cones", {ico, "--cones", "1,2,3,4"}, {"needs 3", "got 4"}},
      {"repeated cone", {ico, "--cones", "1,2,1"}, {"vertex 1", "twice"}},
      {"cone out of range", {ico, "--cones", "1,2,100000"}, {"100000", "out of range"}},
      {"negative cone", {ico, "--cones", "-1,2,3"}, {"-1", "out of range"}},
      {"cone not a number", {ico, "--cones", "1,x,3"}, {"'x'", "vertex id"}},
      {"empty cone", {ico, "--cones", "1,,3"}, {"vertex id"}},
      {"torus for 442", {torus, "--cones", "1,2,3"}, {"442", "sphere", "torus"}},
      {"torus for 442, auto cones", {torus}, {"442", "sphere", "torus"}},
      {"bad weights", {ico, "--weights", "cotangentz"}, {"cotangentz", "cotan"}},
      {"bad negative policy", {ico, "--negative-weights", "drop"}, {"drop", "clamp"}},
      {"bad solver", {ico, "--solver", "magic"}, {"magic", "cholmod"}},
      {"mvc with cholmod", {ico, "--weights", "mvc", "--solver", "cholmod"}, {"symmetric"}},
      {"mvc with amg", {ico, "--weights", "mvc", "--solver", "amg"}, {"symmetric"}},
      {"cg tolerance of 2", {ico, "--cg-tolerance", "2"}, {"cg_tolerance"}},
      {"negative amg threshold", {ico, "--amg-min-unknowns", "-3"}, {"amg_min_unknowns"}},
      {"bad width", {ico, "--width", "-5"}, {"width"}},
      {"missing group file", {ico, "--group-file", (s / "none.json").string()}, {"none.json"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path out = s / "out";
    std::vector<std::string> args = {"embed"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    if (c.name != "missing group file") args.insert(args.end(), {"--group", "442"});
    args.insert(args.end(), {"--out", out.string()});
    const CliRun r = s.run(args);
    EXPECT_EQ(r.rc, 2) << r.err;
    expect_one_error_line(r);
    expect_names(r.err, c.words);
    expect_no_output(out);
  }
  // Unknown group names are bad input too (the group table lists the valid names).
  const CliRun g = s.run({"embed", ico, "--group", "p5", "--out", (s / "out").string()});
  EXPECT_EQ(g.rc, 2);
  expect_one_error_line(g);
  expect_names(g.err, {"p5", "442"});
}

TEST(CliBadMeshes, CommandLinesCli11CannotParseExitWith1) {
  // README: 1 = bad command line (unknown option, missing argument, a value of the wrong type).
  const Scratch s;
  const std::string ico = sphere_file(s);
  const fs::path out = s / "out";
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"frobnicate"},
      {"info"},
      {"embed", ico},                                                       // no --out
      {"embed", ico, "--out", out.string(), "--bogus"},
      {"embed", ico, "--out", out.string(), "--width", "abc"},             // not an integer
      {"embed", ico, "--out", out.string(), "--keep-largest-component"},   // needs --repair
      {"info", ico, "--keep-largest-component"},
  };
  for (const auto& args : cases) {
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    SCOPED_TRACE(joined);
    const CliRun r = s.run(args);
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_FALSE(r.err.empty());
    expect_no_output(out);
  }
}

// ------------------------------------------------------------------------------ nothing half-written

TEST(CliBadMeshes, AFailedRunLeavesAnExistingOutputFolderAlone) {
  const Scratch s;
  const std::string ico = sphere_file(s);
  const fs::path out = s / "out";
  fs::create_directories(out);
  write_file(out / "marker.txt", "previous run");
  const CliRun r = s.run({"embed", ico, "--group", "442", "--cones", "1,2,1", "--out", out.string()});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(slurp(out / "marker.txt"), "previous run");
  for (const auto& e : fs::directory_iterator(s.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

// ----------------------------------------------------------------------------------- --repair

TEST(CliBadMeshes, RepairIsOnRequestAndEveryActionIsPrinted) {
  const Scratch s;
  // A triangle soup of a sphere (every face with its own corners) plus one unreferenced vertex.
  const orb::TriMesh ico = orb::make_icosphere(2);
  std::string obj = "v 9 9 9\n";
  for (int f = 0; f < ico.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      obj += "v " + std::to_string(ico.V(ico.F(f, k), 0)) + " " + std::to_string(ico.V(ico.F(f, k), 1)) + " " +
             std::to_string(ico.V(ico.F(f, k), 2)) + "\n";
  for (int f = 0; f < ico.num_faces(); ++f)
    obj += "f " + std::to_string(3 * f + 2) + " " + std::to_string(3 * f + 3) + " " + std::to_string(3 * f + 4) + "\n";
  const std::string soup = write_file(s / "soup.obj", obj);

  const CliRun plain = s.run({"info", soup});
  EXPECT_EQ(plain.rc, 2);
  expect_one_error_line(plain);
  expect_names(plain.err, {"components", "unreferenced", "--repair"});

  const CliRun fixed = s.run({"info", soup, "--repair"});
  EXPECT_EQ(fixed.rc, 0) << fixed.err;
  expect_names(fixed.err, {"orbifold: repair: welded", "orbifold: repair: dropped 1 unreferenced vertex"});
  for (const auto& l : lines_of(fixed.err)) EXPECT_EQ(l.rfind("orbifold: repair: ", 0), 0u) << l;
  expect_names(fixed.out, {"clean", "sphere"});

  const CliRun js = s.run({"info", soup, "--repair", "--json"});
  EXPECT_EQ(js.rc, 0) << js.err;
  const auto j = nlohmann::json::parse(js.out);
  EXPECT_TRUE(j.at("clean").get<bool>());
  ASSERT_EQ(j.at("repairs").size(), 2u);
  EXPECT_NE(j.at("repairs")[0].get<std::string>().find("welded"), std::string::npos);

  const fs::path out = s / "out";
  const CliRun no = s.run({"embed", soup, "--group", "442", "--out", out.string()});
  EXPECT_EQ(no.rc, 2) << "never repaired silently";
  expect_one_error_line(no);
  expect_no_output(out);
  const CliRun yes = s.run({"embed", soup, "--group", "442", "--repair", "--out", out.string()});
  EXPECT_EQ(yes.rc, 0) << yes.err;
  expect_names(yes.err, {"orbifold: repair: welded", "unreferenced"});
  EXPECT_TRUE(fs::exists(out / "summary.json"));

  // Cones are ids of the file's vertices: renumbered for the repaired mesh, and said so.
  ASSERT_NE(ico.F(0, 0), ico.F(100, 0));
  ASSERT_NE(ico.F(0, 0), ico.F(200, 0));
  ASSERT_NE(ico.F(100, 0), ico.F(200, 0));
  const std::string cones = std::to_string(1 + 3 * 0) + "," + std::to_string(1 + 3 * 100) + "," + std::to_string(1 + 3 * 200);
  const fs::path out2 = s / "out2";
  const CliRun ren = s.run({"embed", soup, "--group", "442", "--repair", "--cones", cones, "--out", out2.string()});
  EXPECT_EQ(ren.rc, 0) << ren.err;
  expect_names(ren.err, {"orbifold: repair: marked vertices renumbered: 1 -> "});
  const auto summary = nlohmann::json::parse(slurp(out2 / "summary.json"));
  const auto used = summary.at("marks").get<std::vector<int>>();
  ASSERT_EQ(used.size(), 3u);
  for (int m : used) EXPECT_TRUE(m >= 0 && m < ico.num_vertices()) << "ids of the repaired mesh: " << m;
  EXPECT_NE(used[1], 1 + 3 * 100);
  EXPECT_FALSE(summary.at("repairs").empty());
  const CliRun gone = s.run({"embed", soup, "--group", "442", "--repair", "--cones", "0,4,7", "--out", out2.string() + "x"});
  EXPECT_EQ(gone.rc, 2);
  expect_names(gone.err, {"marked vertex 0", "removed by --repair"});
  expect_no_output(out2.string() + "x");

  // Nothing to repair is said too.
  const CliRun clean = s.run({"info", sphere_file(s), "--repair"});
  EXPECT_EQ(clean.rc, 0);
  EXPECT_EQ(clean.err, "orbifold: repair: nothing to repair\n");
}

TEST(CliBadMeshes, RepairFixesTheSharedMeshesItCan) {
  if (!orb::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  const Scratch s;
  const std::string dir = orb::test::shared_dir() + "/meshes/";
  struct Case {
    std::string file;
    std::vector<std::string> extra;
    std::string action;
  };
  const std::vector<Case> cases = {{"fish_quad.obj", {}, "triangulated 7104 polygons"},
                                   {"stanford-bunny.obj", {}, "dropped 1113 unreferenced vertices"},
                                   {"suzanne.obj", {"--keep-largest-component"}, "kept the largest of 3 components"},
                                   {"moebius.obj", {}, "non-orientable"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    std::vector<std::string> args = {"info", dir + c.file, "--repair"};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const CliRun r = s.run(args);
    EXPECT_EQ(r.rc, 0) << r.err;
    expect_names(r.err, {c.action});
  }
  // fish_quad is a sphere once triangulated: it embeds.
  const fs::path out = s / "fish";
  const CliRun e = s.run({"embed", dir + "fish_quad.obj", "--group", "442", "--repair", "--out", out.string()});
  EXPECT_EQ(e.rc, 0) << e.err;
  EXPECT_TRUE(fs::exists(out / "embedding.obj"));
}
