// Scoring UV layouts (`orbifold measure`, kind "measure"): our own embedding.obj reproduces the
// distortion block of embed's summary.json, an affine image of a planar mesh has K = s_max/s_min
// on every face, and each kind of bad input is refused naming what was found.
#include <gtest/gtest.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <Eigen/SVD>
#include "orbifold/analysis/layout_measure.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/uv_obj.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/measure_outputs.h"
#include "orbifold/experiments/outputs.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;
using orb::test::run_cli;
using orb::test::shell_quote;

namespace {

json read_json(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return json::parse(in);
}

void write_text(const std::string& p, const std::string& s) { std::ofstream(p) << s; }

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no exception)";
}

/// An embedding of a small mesh written by embed's own writer; returns its summary.json.
json embed_into(const TriMesh& m, const std::string& group, const std::string& dir) {
  const WallpaperGroup& g = find_group(group);
  const EmbedOptions eo;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), eo);
  EXPECT_TRUE(r.usable()) << r.message;
  EXPECT_EQ(r.flipped_faces, 0);
  write_embedding_outputs(dir, m, g, r, eo, OutputOptions{});
  return read_json(dir + "/summary.json");
}

}  // namespace

TEST(MeasureLayout, OwnEmbeddingReproducesEmbedsDistortionBlock) {
  const test::TempDir t("orb_measure");
  for (const std::string group : {"442", "2222", "333"}) {
    const TriMesh m = make_icosphere(2);
    const json es = embed_into(m, group, t / group);
    const double mean = es.at("distortion").at("area_weighted_mean"), mx = es.at("distortion").at("max");
    ASSERT_GT(mx, 1.0) << group;  // cones distort: the comparison is not between trivial numbers
    const UvObj layout = read_uv_obj(t / group + "/embedding.obj");
    ASSERT_EQ(layout.Fuv.rows(), m.F.rows());
    // Against the mesh (its faces, the OBJ's corners checked against it) and against the OBJ alone.
    for (const TriMesh* mesh : std::vector<const TriMesh*>{&m, nullptr}) {
      const LayoutMeasurement lm = measure_uv_layout(mesh, layout);
      const json d = lm.distortion_json();
      EXPECT_NEAR(d.at("area_weighted_mean").get<double>(), mean, 1e-9) << group;
      EXPECT_NEAR(d.at("max").get<double>(), mx, 1e-9) << group;
      EXPECT_EQ(lm.flipped_faces, 0);
      EXPECT_LE(d.at("median").get<double>(), d.at("p95").get<double>());
    }
  }
  // The CLI writes the same block under the same keys.
  std::string err;
  ASSERT_EQ(run_cli("measure " + shell_quote(t / "mesh.obj") + " " + shell_quote(t / "442/embedding.obj") + " --out " +
                        shell_quote(t / "m"),
                    t / "err", &err),
            2)
      << "mesh.obj does not exist yet: " << err;
  write_mesh(t / "mesh.obj", make_icosphere(2));
  ASSERT_EQ(run_cli("measure " + shell_quote(t / "mesh.obj") + " " + shell_quote(t / "442/embedding.obj") + " --out " +
                        shell_quote(t / "m"),
                    t / "err", &err),
            0)
      << err;
  const json ms = read_json(t / "m/summary.json"), es = read_json(t / "442/summary.json");
  for (const auto& [key, value] : es.at("distortion").items()) {
    ASSERT_TRUE(ms.at("distortion").contains(key)) << key;
    EXPECT_NEAR(ms.at("distortion").at(key).get<double>(), value.get<double>(), 1e-9) << key;
  }
  EXPECT_EQ(ms.at("geometry_from"), "mesh");
  EXPECT_EQ(ms.at("faces"), es.at("faces"));
  // faces.csv: a header naming every measure and one row per face whose K column averages to the mean.
  std::ifstream csv(t / "m/faces.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "face,area_3d,conformal,area_log,dirichlet,lscm,symmetric_dirichlet");
  double wk = 0, w = 0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string f, a, k;
    std::getline(ss, f, ',');
    std::getline(ss, a, ',');
    std::getline(ss, k, ',');
    wk += std::stod(a) * std::stod(k);
    w += std::stod(a);
    ++rows;
  }
  EXPECT_EQ(rows, es.at("faces").get<int>());
  EXPECT_NEAR(wk / w, es.at("distortion").at("area_weighted_mean").get<double>(), 1e-9);
  EXPECT_TRUE(fs::exists(t / "m/layout.png"));
  // The histogram holds every face once and the whole 3D area.
  std::ifstream hist(t / "m/conformal_histogram.csv");
  std::getline(hist, line);
  EXPECT_EQ(line, "k_lo,k_hi,faces,area_fraction");
  double hist_faces = 0, hist_area = 0, last_hi = 1.0;
  while (std::getline(hist, line)) {
    std::stringstream ss(line);
    std::string lo, hi, n, a;
    std::getline(ss, lo, ',');
    std::getline(ss, hi, ',');
    std::getline(ss, n, ',');
    std::getline(ss, a, ',');
    EXPECT_NEAR(std::stod(lo), last_hi, 1e-8);
    last_hi = std::stod(hi);
    hist_faces += std::stod(n);
    hist_area += std::stod(a);
  }
  EXPECT_EQ(hist_faces, rows);
  EXPECT_NEAR(hist_area, 1.0, 1e-6);
  EXPECT_GE(last_hi, es.at("distortion").at("max").get<double>());
}

TEST(MeasureLayout, AffineImageOfPlanarMeshHasKEqualToSingularValueRatio) {
  const test::TempDir t("orb_measure");
  Eigen::Matrix2d M;
  M << 2.0, 0.7, -0.3, 0.9;  // det > 0
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(M);
  const double K = svd.singularValues()[0] / svd.singularValues()[1];
  TriMesh d = make_disk(4, 0.2, 0.0, 3);
  d.V.col(2).setZero();
  const RowMat2d uv = (d.V.leftCols(2) * M.transpose()).eval();
  // Through the file: the OBJ's own positions, and the same with the mesh given.
  write_obj(t / "layout.obj", d, &uv, &d.F);
  const UvObj layout = read_uv_obj(t / "layout.obj");
  for (const TriMesh* mesh : std::vector<const TriMesh*>{&d, nullptr}) {
    const LayoutMeasurement lm = measure_uv_layout(mesh, layout);
    for (int f = 0; f < d.F.rows(); ++f) EXPECT_NEAR(lm.faces.of("conformal")[f], K, 1e-12 * K) << f;
    EXPECT_NEAR(lm.distortion_json().at("max").get<double>(), K, 1e-12 * K);
    EXPECT_NEAR(lm.distortion_json().at("area_weighted_mean").get<double>(), K, 1e-12 * K);
    // An affine map scales every area by det M: the normalized log area ratio vanishes.
    EXPECT_LT(lm.faces.of("area_log").cwiseAbs().maxCoeff(), 1e-12);
  }
  // A reflection flips every face; the faces are counted and K is unchanged.
  const RowMat2d mirrored = (uv * Eigen::Vector2d(-1, 1).asDiagonal()).eval();
  const LayoutMeasurement flipped = measure_layout(d.V, d.F, mirrored, d.F);
  EXPECT_EQ(flipped.flipped_faces, d.F.rows());
  EXPECT_EQ(measure_status(flipped), "flipped-faces");
}

// The layout's census is exact (core/orient2d.h, as embed's): a sliver one ulp off a line is
// counted by its exact sign (before: refused as a zero-area face, exit 2), and a face a few ulps
// wide is collapsed (before: status ok).
TEST(MeasureLayout, OrientationIsExactAndTinyFacesAreCollapsed) {
  RowMat3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1.5, 0;
  RowMat3i F3(3, 3);
  F3 << 0, 1, 2, 1, 3, 2, 1, 4, 3;
  const double u = std::ldexp(1.0, -52);
  RowMat2d uv(9, 2);
  uv << 0, 0, 1, 0, 0, 1,                          // face 0: well shaped
      1, 1, 1 + 8 * u, 1, 1, 1 + 8 * u,            // face 1: 8 ulps wide, positive
      std::nextafter(0.5, 1.0), 0.5, 12, 12, 24, 24;  // face 2: one ulp right of the diagonal: clockwise
  RowMat3i Fuv(3, 3);
  Fuv << 0, 1, 2, 3, 4, 5, 6, 7, 8;
  const LayoutMeasurement m = measure_layout(V, F3, uv, Fuv);
  EXPECT_EQ(m.flipped_faces, 1);
  EXPECT_EQ(m.collapsed_faces, 1);
  EXPECT_EQ(measure_status(m), "flipped-faces");
  const LayoutMeasurement two = measure_layout(V, RowMat3i(F3.topRows(2)), uv, RowMat3i(Fuv.topRows(2)));
  EXPECT_EQ(two.flipped_faces, 0);
  EXPECT_EQ(two.collapsed_faces, 1);
  EXPECT_EQ(measure_status(two), "collapsed-faces");
  // Mirrored: faces 0 and 1 are flipped; the sliver is now exactly positive but flat at double
  // precision: collapsed.
  const RowMat2d mirrored = (uv * Eigen::Vector2d(1, -1).asDiagonal()).eval();
  const LayoutMeasurement f = measure_layout(V, F3, mirrored, Fuv);
  EXPECT_EQ(f.flipped_faces, 2);
  EXPECT_EQ(f.collapsed_faces, 1);
}

TEST(MeasureLayout, BadInputIsRefusedNamingWhatWasFound) {
  const test::TempDir t("orb_measure");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  write_text(t / "novt.obj", tri + "f 1 2 3\nf 2 4 3\n");
  EXPECT_NE(message_of([&] { read_uv_obj(t / "novt.obj"); }).find("no vt lines (4 v lines, 2 faces)"),
            std::string::npos);
  write_text(t / "corner.obj", tri + "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\nf 2//1 4//1 3//1\n");
  EXPECT_NE(message_of([&] { read_uv_obj(t / "corner.obj"); }).find("corner.obj:9: expected a corner with a texture index"),
            std::string::npos)
      << message_of([&] { read_uv_obj(t / "corner.obj"); });
  write_text(t / "nan.obj", tri + "vt 0 0\nvt nan 0\nvt 0 1\nf 1/1 2/2 3/3\n");
  EXPECT_NE(message_of([&] { read_uv_obj(t / "nan.obj"); }).find("nan.obj:6: expected a finite u coordinate, found 'nan'"),
            std::string::npos)
      << message_of([&] { read_uv_obj(t / "nan.obj"); });
  write_text(t / "range.obj", tri + "vt 0 0\nf 1/1 2/2 3/1\n");
  EXPECT_NE(message_of([&] { read_uv_obj(t / "range.obj"); }).find("expected a vt index in 1..1"), std::string::npos);
  write_text(t / "quad.obj", tri + "vt 0 0\nf 1/1 2/1 4/1 3/1\n");
  EXPECT_NE(message_of([&] { read_uv_obj(t / "quad.obj"); }).find("a face with 4 corners"), std::string::npos);

  // Face count mismatch: two faces in the layout, one in the mesh.
  write_text(t / "two.obj", tri + "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nf 1/1 2/2 3/3\nf 2/2 4/4 3/3\n");
  const UvObj two = read_uv_obj(t / "two.obj");
  TriMesh one;
  one.V = two.V;
  one.F = two.F.topRows(1);
  EXPECT_NE(message_of([&] { measure_uv_layout(&one, two); }).find("face count mismatch: the mesh has 1 faces"),
            std::string::npos);
  // The same faces in another order: the corners do not sit on the mesh's vertices.
  TriMesh swapped;
  swapped.V = two.V;
  swapped.F = two.F.colwise().reverse();
  EXPECT_NE(message_of([&] { measure_uv_layout(&swapped, two); }).find("face 0 corner 0"), std::string::npos);
  // NaN UVs given directly, and zero-area faces on either side.
  RowMat2d uv = two.uv;
  uv(2, 1) = std::nan("");
  EXPECT_NE(message_of([&] { measure_layout(two.V, two.F, uv, two.Fuv); }).find("UV 2 is not finite (0, nan)"),
            std::string::npos);
  uv = two.uv;
  uv.row(3) = uv.row(1);  // face 1 collapses onto the segment 2-3
  uv.row(3) = 0.5 * (uv.row(1) + uv.row(2));
  EXPECT_NE(message_of([&] { measure_layout(two.V, two.F, uv, two.Fuv); })
                .find("1 degenerate (zero-area) faces in the UV layout: 1"),
            std::string::npos);
  RowMat3d V = two.V;
  V.row(3) = 0.5 * (V.row(1) + V.row(2));
  EXPECT_NE(message_of([&] { measure_layout(V, two.F, two.uv, two.Fuv); })
                .find("1 degenerate (zero-area) faces in the 3D mesh: 1"),
            std::string::npos);

  // The CLI: exit 2, one line naming the problem, no output folder.
  std::string err;
  EXPECT_EQ(run_cli("measure " + shell_quote(t / "novt.obj") + " --out " + shell_quote(t / "o1"), t / "err", &err), 2);
  EXPECT_NE(err.find("orbifold: "), std::string::npos);
  EXPECT_NE(err.find("no vt lines"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(t / "o1"));
  write_obj(t / "one.obj", one);
  EXPECT_EQ(run_cli("measure " + shell_quote(t / "one.obj") + " " + shell_quote(t / "two.obj") + " --out " +
                        shell_quote(t / "o2"),
                    t / "err", &err),
            2);
  EXPECT_NE(err.find("face count mismatch"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(t / "o2"));
  EXPECT_EQ(run_cli("measure " + shell_quote(t / "nan.obj") + " --out " + shell_quote(t / "o3"), t / "err", &err), 2);
  EXPECT_NE(err.find("found 'nan'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(t / "o3"));
}

TEST(MeasureLayout, ExperimentKindMeasuresEachLayout) {
  const test::TempDir t("orb_measure");
  const TriMesh m = make_icosphere(2);
  write_mesh(t / "mesh.obj", m);
  const json es = embed_into(m, "442", t / "e");
  write_text(t / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const json j = {{"kind", "measure"},
                  {"mesh", {{"file", "mesh.obj"}}},
                  {"layouts", {{{"name", "ours"}, {"uv", "e/embedding.obj"}}, {{"name", "novt"}, {"uv", "bad.obj"}}}}};
  auto e = parse_experiment(j, {"m.json", t / ""});
  EXPECT_EQ(e->kind(), "measure");
  EXPECT_EQ(parse_experiment(e->resolved_json(), {"m.json", t / ""})->resolved_json(), e->resolved_json());
  const ExperimentSummary s = run_experiment(*e, t / "out", {false, false});
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].status, "ok");
  EXPECT_EQ(s.runs[1].exit_code, 2);
  const json ours = read_json(t / "out/ours/summary.json");
  EXPECT_NEAR(ours.at("distortion").at("area_weighted_mean").get<double>(),
              es.at("distortion").at("area_weighted_mean").get<double>(), 1e-9);
  EXPECT_NE(read_json(t / "out/novt/summary.json").at("message").get<std::string>().find("no vt lines"),
            std::string::npos);
  // Without layouts there is nothing to run.
  auto empty = parse_experiment({{"kind", "measure"}}, {"m.json", t / ""});
  EXPECT_THROW(run_experiment(*empty, t / "out2", {false, false}), ConfigError);
}
