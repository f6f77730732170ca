// What write_embedding_outputs promises: exact positions and UVs in embedding.obj, the cut
// vertex -> mesh vertex table, SVG only within its face budget, the tile shape in summary.json.
#include <gtest/gtest.h>
#include <unistd.h>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/outputs.h"
#include "test_data.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

double num(const std::string& t) {
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == t.data() + t.size()) << t;
  return v;
}

struct Obj {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::array<int, 6>> f;  // v and vt index of each corner, 0-based
};
Obj read_obj_text(const fs::path& p) {
  Obj o;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string tag, a, b, c;
    ss >> tag;
    if (tag == "v") {
      ss >> a >> b >> c;
      o.v.emplace_back(num(a), num(b), num(c));
    } else if (tag == "vt") {
      ss >> a >> b;
      o.vt.emplace_back(num(a), num(b));
    } else if (tag == "f") {
      std::array<int, 6> face{};
      for (int k = 0; k < 3; ++k) {
        ss >> a;
        const auto slash = a.find('/');
        face[k] = std::stoi(a.substr(0, slash)) - 1;
        face[3 + k] = std::stoi(a.substr(slash + 1)) - 1;
      }
      o.f.push_back(face);
    }
  }
  return o;
}

TEST(EmbeddingOutputs, ObjIsExactAndNamesTheMeshVertexOfEveryCutVertex) {
  // A one-layer annulus: every interior edge joins two boundary vertices, so the mirror group
  // splits them (added vertices); the input positions are arbitrary doubles.
  TriMesh m = make_annulus(24, 1, 0.5, 1.0, 0.2, 7);
  for (int i = 0; i < m.num_vertices(); ++i) m.V.row(i) *= 1.0 / 3.0 + 1e-3 * i;
  const WallpaperGroup& g = find_group("**");
  EmbedOptions eo;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), eo);
  ASSERT_GT(r.added_vertices, 0);
  const test::TempDir d("orb_out", false);
  OutputOptions oo;
  oo.png = oo.svg = false;
  write_embedding_outputs(d.path().string(), m, g, r, eo, oo);
  const Obj o = read_obj_text(d.path() / "embedding.obj");
  const int nc = r.cut.cut.num_vertices();
  ASSERT_EQ(static_cast<int>(o.v.size()), nc);
  ASSERT_EQ(static_cast<int>(o.vt.size()), nc);
  ASSERT_EQ(static_cast<Eigen::Index>(o.f.size()), r.cut.cut.F.rows());
  const TriMesh& refined = r.mesh(m);
  for (int c = 0; c < nc; ++c) {
    const int v = r.cut.cut.orig[c];
    // Exact (==, not near): input vertices carry the input's own doubles.
    const Eigen::Vector3d want = v < m.num_vertices() ? Eigen::Vector3d(m.V.row(v)) : Eigen::Vector3d(refined.V.row(v));
    EXPECT_EQ(o.v[c], want) << "cut vertex " << c;
    EXPECT_EQ(o.vt[c], Eigen::Vector2d(r.uv.row(c))) << "cut vertex " << c;
  }
  for (size_t f = 0; f < o.f.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(o.f[f][k], r.cut.cut.F(f, k));
      EXPECT_EQ(o.f[f][3 + k], r.cut.cut.F(f, k)) << "vt indexes the cut vertex, like v";
    }
  std::ifstream csv(d.path() / "cut_vertices.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "cut_vertex,mesh_vertex,added");
  int rows = 0, added = 0;
  std::set<int> added_ids;
  while (std::getline(csv, line)) {
    int c = 0, v = 0, a = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%d", &c, &v, &a), 3) << line;
    EXPECT_EQ(c, rows);
    EXPECT_EQ(v, r.cut.cut.orig[c]);
    EXPECT_EQ(a, v >= m.num_vertices() ? 1 : 0);
    if (a) added_ids.insert(v);
    ++rows;
  }
  EXPECT_EQ(rows, nc);
  EXPECT_EQ(static_cast<int>(added_ids.size()), r.added_vertices);
}

TEST(EmbeddingOutputs, SvgOnlyWithinTheFaceBudget) {
  OutputOptions oo;
  oo.svg_face_budget = 1000;
  std::string note;
  EXPECT_TRUE(svg_within_budget(1000, oo, &note));
  EXPECT_FALSE(svg_within_budget(1001, oo, &note));
  EXPECT_NE(note.find("1001"), std::string::npos);
  EXPECT_NE(note.find("svg_face_budget"), std::string::npos);

  const TriMesh m = make_icosphere(2);  // 320 faces
  const WallpaperGroup& g = find_group("442");
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{});
  const int nf = static_cast<int>(r.cut.cut.F.rows());
  for (int budget : {nf - 1, nf}) {
    const test::TempDir d("orb_out", false);
    oo.svg_face_budget = budget;
    oo.tiling = true;  // draws many copies: over the budget either way
    oo.image_width = 100;
    write_embedding_outputs(d.path().string(), m, g, r, EmbedOptions{}, oo);
    const json s = json::parse(std::ifstream(d.path() / "summary.json"));
    EXPECT_EQ(fs::exists(d.path() / "tile.svg"), budget >= nf) << budget;
    EXPECT_EQ(s["outputs"]["skipped"].contains("tile.svg"), budget < nf) << s["outputs"].dump();
    EXPECT_FALSE(fs::exists(d.path() / "tiling.svg"));
    EXPECT_TRUE(s["outputs"]["skipped"].contains("tiling.svg"));
    EXPECT_TRUE(fs::exists(d.path() / "tile.png"));
    EXPECT_TRUE(fs::exists(d.path() / "tiling.png"));
  }
}

TEST(EmbeddingOutputs, SummaryStatesTheTileShapeUsed) {
  const TriMesh m = make_icosphere(2);
  const WallpaperGroup& g = find_group("2222");
  for (bool fix : {false, true}) {
    EmbedOptions eo;
    eo.shape_fix = fix;
    eo.tile_shape << 1.0, 0.3, 0.0, 2.0;
    const EmbedResult r = embed(m, g, suggest_marks(m, g), eo);
    const test::TempDir d("orb_out", false);
    OutputOptions oo;
    oo.png = oo.svg = oo.obj = false;
    write_embedding_outputs(d.path().string(), m, g, r, eo, oo);
    const json s = json::parse(std::ifstream(d.path() / "summary.json"));
    const json& ts = s.at("tile_shape");
    EXPECT_EQ(ts.at("requested"), json({{1.0, 0.3}, {0.0, 2.0}}));
    Eigen::Matrix2d used, fixm;
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k) {
        used(i, k) = ts["used"][i][k];
        fixm(i, k) = ts["from_shape_fix"][i][k];
      }
    if (!fix) EXPECT_LT((used - eo.tile_shape).norm(), 1e-15);
    EXPECT_LT((fixm * eo.tile_shape - used).norm(), 1e-12);
    // The tile written in the summary is the reference tile under `used`.
    const json& tv = s.at("tile").at("vertices");
    ASSERT_EQ(tv.size(), r.cut.tile.vertices.size());
    for (size_t i = 0; i < tv.size(); ++i) {
      const Eigen::Vector2d p(tv[i]["pos"][0].get<double>(), tv[i]["pos"][1].get<double>());
      EXPECT_LT((p - used * r.cut.tile.vertices[i].pos).norm(), 1e-12) << i;
    }
  }
}

TEST(TestData, SharedDirFollowsTheEnvironmentVariable) {
  const char* old = std::getenv("ORB_SHARED_DIR");
  const std::string keep = old ? old : "";
  ::setenv("ORB_SHARED_DIR", "/some/where/else", 1);
  EXPECT_EQ(orb::test::shared_dir(), "/some/where/else");
  ::unsetenv("ORB_SHARED_DIR");
  EXPECT_EQ(orb::test::shared_dir(), std::string(ORB_SHARED_DIR));
  if (old) ::setenv("ORB_SHARED_DIR", keep.c_str(), 1);
}

}  // namespace
