// CETM as a parameterization method: convergence to the group's cone angles, discrete conformal
// equivalence of the layout (one scale factor per vertex), layout lengths equal to the new metric,
// seams under the group isometry, cones on their tile points; Newton and Ceres agree.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include "orbifold/analysis/cetm.h"
#include "orbifold/analysis/cetm_energy.h"
#include "orbifold/analysis/comparison_methods.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/frames.h"
#include "mesh_fixtures.h"

using namespace orb;
using orb::test::mesh_of;

namespace {

constexpr double kPi = 3.14159265358979323846;

double tile_diam(const Tile& t) {
  double d = 0;
  for (const auto& a : t.vertices)
    for (const auto& b : t.vertices) d = std::max(d, (a.pos - b.pos).norm());
  return d;
}

/// Angle at corner k of the laid-out face f (from the UVs alone).
double uv_angle(const CetmResult& r, int f, int k) {
  const Eigen::Vector2d a = r.uv.row(r.uv_faces(f, k)), b = r.uv.row(r.uv_faces(f, (k + 1) % 3)),
                        c = r.uv.row(r.uv_faces(f, (k + 2) % 3));
  const Eigen::Vector2d x = b - a, y = c - a;
  return std::atan2(std::abs(x.x() * y.y() - x.y() * y.x()), x.dot(y));
}

/// Every check of a converged CETM result on mesh (the mesh it was computed on).
void expect_cetm_invariants(const TriMesh& mesh, const WallpaperGroup& g, const CetmResult& r) {
  ASSERT_EQ(r.status, MapStatus::Ok) << r.message;
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.max_angle_error, 1e-10);
  EXPECT_TRUE(r.violated_faces.empty());
  EXPECT_EQ(r.flipped_faces, 0);
  // Angle sums of the new metric, recomputed from u: the targets to 1e-10.
  const CetmProblem p = cetm_problem(mesh, r.target);
  EXPECT_LE((cetm_angle_sums(p, r.u) - r.target).cwiseAbs().maxCoeff(), 1e-10);
  // The targets are the group's: 2pi/k at the cones, pi/k at the corners.
  for (const auto& [name, v] : r.cut.role_vertex) {
    const Role& role = g.role(name);
    if (role.kind == RoleKind::Cone) EXPECT_NEAR(r.target[v], 2 * kPi / role.order, 1e-15) << name;
    if (role.kind == RoleKind::Corner) EXPECT_NEAR(r.target[v], kPi / role.order, 1e-15) << name;
  }
  // Angle sums of the layout itself (from the UVs only), per mesh vertex.
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) theta[r.cut.cut.orig[r.uv_faces(f, k)]] += uv_angle(r, f, k);
  EXPECT_LE((theta - r.target).cwiseAbs().maxCoeff(), 1e-8);

  // Discrete conformal equivalence: in face ijk with length ratios r_e = |uv edge| / |3D edge|,
  // log r_ij + log r_ik - log r_jk is the log scale factor of vertex i (plus one global constant):
  // every corner of a vertex, over all its faces and copies, must give the same value.
  std::vector<double> first(mesh.num_vertices(), std::nan(""));
  double worst_equiv = 0, worst_len = 0, global = std::nan("");
  for (int f = 0; f < mesh.num_faces(); ++f) {
    double lr[3];  // side opposite corner k
    int vid[3];
    for (int k = 0; k < 3; ++k) {
      const int a = r.uv_faces(f, (k + 1) % 3), b = r.uv_faces(f, (k + 2) % 3);
      const double luv = (r.uv.row(a) - r.uv.row(b)).norm();
      const double l3 = (mesh.V.row(r.cut.cut.orig[a]) - mesh.V.row(r.cut.cut.orig[b])).norm();
      lr[k] = std::log(luv / l3);
      vid[k] = r.cut.cut.orig[r.uv_faces(f, k)];
    }
    for (int k = 0; k < 3; ++k) {
      const double s = lr[(k + 1) % 3] + lr[(k + 2) % 3] - lr[k];  // = u_i + const at corner k
      if (std::isnan(first[vid[k]])) first[vid[k]] = s;
      worst_equiv = std::max(worst_equiv, std::abs(s - first[vid[k]]));
      // Layout lengths = the new metric e^{(u_i + u_j)/2} l_ij times one global scale.
      const double c = lr[k] - 0.5 * (r.u[vid[(k + 1) % 3]] + r.u[vid[(k + 2) % 3]]);
      if (std::isnan(global)) global = c;
      worst_len = std::max(worst_len, std::abs(c - global));
    }
  }
  EXPECT_LT(worst_equiv, 1e-8) << "per-triangle length ratios give no single scale factor per vertex";
  EXPECT_LT(worst_len, 1e-8) << "layout lengths are not the new metric";

  // Seams agree under the group isometry of the table's tile mapped by the shape map; the tile
  // vertices' copies sit on their (mapped) tile points.
  const Tile t = mapped_tile(g.tiles.at(r.cut.tile_index), r.shape_map);
  const double diam = tile_diam(t);
  int pairs = 0;
  for (const SeamPair& sp : r.cut.seams)
    for (size_t i = 0; i < sp.a.size(); ++i, ++pairs) {
      const Eigen::Vector2d ua = r.uv.row(sp.a[i]), ub = r.uv.row(sp.b[i]);
      EXPECT_LT((ub - t.sides.at(sp.side).g(ua)).norm(), 1e-8 * diam) << "seam vertex " << r.cut.cut.orig[sp.a[i]];
    }
  for (int c = 0; c < r.cut.cut.num_vertices(); ++c)
    if (r.cut.tile_vertex[c] >= 0)
      EXPECT_LT((Eigen::Vector2d(r.uv.row(c)) - t.vertices[r.cut.tile_vertex[c]].pos).norm(), 1e-8 * diam);
  for (const MirrorSide& ms : r.cut.mirrors) {
    const Eigen::Vector2d pt = r.shape_map * ms.point, d = (r.shape_map * ms.dir).normalized();
    for (int c : ms.vertices) {
      const Eigen::Vector2d w = Eigen::Vector2d(r.uv.row(c)) - pt;
      EXPECT_LT(std::abs(d.x() * w.y() - d.y() * w.x()), 1e-8 * diam);
    }
  }
  if (g.topology != SurfaceType::Disk) EXPECT_GT(pairs, 0);
  if (g.moduli == 0) EXPECT_LT((r.shape_map - Eigen::Matrix2d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(r.shape_map.determinant(), 1, 1e-12);
}

}  // namespace

TEST(Cetm, MinimizerTableIsComplete) {
  ASSERT_EQ(all_cetm_minimizers().size(), 2u);
  for (CetmMinimizer m : all_cetm_minimizers()) EXPECT_EQ(cetm_minimizer_from_string(to_string(m)), m);
  EXPECT_THROW(cetm_minimizer_from_string("lbfgs"), InputError);
}

TEST(Cetm, OptionsValid) {
  EXPECT_TRUE(CetmOptions{}.valid(nullptr));
  std::vector<CetmOptions> bad(6);
  bad[0].angle_tolerance = 0;
  bad[1].max_iterations = 0;
  bad[2].armijo = 0.7;
  bad[3].max_halvings = 0;
  bad[4].max_layout_residual = -1;
  bad[5].memory_budget_mb = -2;
  for (const CetmOptions& o : bad) {
    std::string why;
    EXPECT_FALSE(o.valid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(cetm(make_bumpy_blob(2, 0.3, 1), find_group("442"), {0, 10, 20}, o), InputError);
  }
}

class CetmSphereGroups : public ::testing::TestWithParam<std::string> {};

TEST_P(CetmSphereGroups, ConvergesToTheConeAnglesAndLaysOutIntoTheTile) {
  const TriMesh mesh = mesh_of(SurfaceType::Sphere, 2);
  const WallpaperGroup& g = find_group(GetParam());
  const CetmResult r = cetm(mesh, g, suggest_marks(mesh, g));
  expect_cetm_invariants(mesh, g, r);
  EXPECT_GT(r.iterations, 1);
  EXPECT_EQ(r.error_history.size(), static_cast<size_t>(r.iterations) + 1);
  EXPECT_GE(r.distortion_mean, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Groups, CetmSphereGroups, ::testing::Values("442", "333", "632", "2222"));

TEST(Cetm, TorusGetsItsOwnLattice) {
  const TriMesh mesh = mesh_of(SurfaceType::Torus, 1);
  const WallpaperGroup& g = find_group("o");
  const CetmResult r = cetm(mesh, g, {});
  expect_cetm_invariants(mesh, g, r);
  // A torus of radii 1 and 0.4 is not conformally square: the metric's shape is not the identity.
  EXPECT_GT((r.shape_map - Eigen::Matrix2d::Identity()).norm(), 0.05);
}

TEST(Cetm, EveryGroupOnItsFixtureMesh) {
  int supported = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    SCOPED_TRACE(g.conway);
    std::string why;
    if (g.conway == "xx" || g.conway == "*x") {
      EXPECT_FALSE(cetm_supports(g, &why));
      EXPECT_NE(why.find("glide"), std::string::npos) << why;
      const TriMesh mesh = mesh_of(g.topology, 1);
      EXPECT_THROW(cetm(mesh, g, {}), InputError);
      continue;
    }
    EXPECT_TRUE(cetm_supports(g, &why)) << why;
    ++supported;
    const TriMesh mesh = mesh_of(g.topology, 1);
    const std::vector<int> marks = suggest_marks(mesh, g);
    const CetmResult r = cetm(mesh, g, marks);
    expect_cetm_invariants(r.mesh(mesh), g, r);
  }
  EXPECT_EQ(supported, 15);
}

TEST(Cetm, CeresReachesTheSameMetricAsNewton) {
  const TriMesh mesh = mesh_of(SurfaceType::Sphere, 3);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(mesh, g);
  CetmOptions o;
  o.minimizer = CetmMinimizer::Ceres;
  const CetmResult c = cetm(mesh, g, marks, o);
  expect_cetm_invariants(mesh, g, c);
  EXPECT_EQ(c.minimizer, "ceres");
  const CetmResult n = cetm(mesh, g, marks);
  EXPECT_LT((c.u - n.u).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((c.uv - n.uv).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Cetm, IterationLimitIsReportedNotOk) {
  const TriMesh mesh = mesh_of(SurfaceType::Sphere, 1);
  const WallpaperGroup& g = find_group("632");
  CetmOptions o;
  o.max_iterations = 1;
  const CetmResult r = cetm(mesh, g, suggest_marks(mesh, g), o);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, MapStatus::InaccurateSolve);
  EXPECT_NE(r.message.find("did not converge"), std::string::npos) << r.message;
  EXPECT_GT(r.max_angle_error, o.angle_tolerance);
}

TEST(Cetm, WrongTopologyAndBadMarksAreTyped) {
  EXPECT_THROW(cetm(mesh_of(SurfaceType::Torus, 1), find_group("442"), {0, 1, 2}), MeshError);
  const TriMesh s = mesh_of(SurfaceType::Sphere, 1);
  EXPECT_THROW(cetm(s, find_group("442"), {0, 1}), InputError);
  EXPECT_THROW(cetm(s, find_group("442"), {0, 5, 100000}), InputError);
}

TEST(Cetm, TriangleInequalityViolationsAreReportedWithTheirFaces) {
  // A coarse bumpy sphere with an order-6 cone where the converged metric has no triangle on one
  // face (the paper's sec. 3.2 failure case): the energy's extension still reaches its minimum.
  const TriMesh mesh = make_bumpy_blob(1, 0.5, 3);
  const WallpaperGroup& g = find_group("632");
  const CetmResult r = cetm(mesh, g, {2, 13, 35});
  ASSERT_FALSE(r.violated_faces.empty());
  EXPECT_EQ(r.status, MapStatus::FlippedFaces);
  EXPECT_FALSE(r.usable());
  EXPECT_NE(r.message.find("triangle inequality"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(std::to_string(r.violated_faces[0])), std::string::npos) << r.message;
  // Recomputed from u and the 3D lengths: exactly the listed faces break the triangle inequality.
  std::vector<int> broken;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    double l[3];
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, (k + 1) % 3), b = mesh.F(f, (k + 2) % 3);
      l[k] = (mesh.V.row(a) - mesh.V.row(b)).norm() * std::exp(0.5 * (r.u[a] + r.u[b]));
    }
    if (l[0] >= l[1] + l[2] || l[1] >= l[0] + l[2] || l[2] >= l[0] + l[1]) broken.push_back(f);
  }
  EXPECT_EQ(broken, r.violated_faces);
  // Laid out flat: zero-area, flipped, or positive below double precision (the exact census).
  EXPECT_GE(r.degenerate_faces + r.flipped_faces + r.collapsed_faces, 1);
  EXPECT_EQ(r.to_json()["cetm"]["violated_faces"].size(), r.violated_faces.size());
}

TEST(Cetm, OnTheOrbifoldEmbeddingsCutSharesItsCutDisk) {
  const TriMesh mesh = mesh_of(SurfaceType::Disk, 2);
  const WallpaperGroup& g = find_group("*442");
  const std::vector<int> marks = suggest_marks(mesh, g);
  const EmbedResult e = embed(mesh, g, marks);
  const CetmResult c = cetm_on_cut(e.mesh(mesh), g, e.cut);
  expect_cetm_invariants(e.mesh(mesh), g, c);
  EXPECT_EQ(c.uv_faces, e.uv_faces);
  EXPECT_EQ(c.uv.rows(), e.uv.rows());
  // The same answer as from the marks (which cut the same way).
  const CetmResult m = cetm(mesh, g, marks);
  EXPECT_LT((m.uv - c.uv).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(cetm_on_cut(make_disk(5, 0.1, 0.2, 1), g, e.cut), InputError);
}

TEST(Cetm, ComparisonMethodsMapTheOrbifoldCutDisk) {
  const TriMesh mesh = mesh_of(SurfaceType::Sphere, 4);
  const WallpaperGroup& g = find_group("2222");
  const std::vector<int> marks = suggest_marks(mesh, g);
  const EmbedOptions opt;
  const EmbedResult e = embed(mesh, g, marks, opt);
  const TriMesh disk = cut_disk_mesh(mesh, e);
  const MethodInput in{mesh, g, marks, opt, e, disk};
  for (const char* name : {"cetm", "cetm-ceres"}) {
    SCOPED_TRACE(name);
    const ComparisonMethod& m = find_comparison_method(name);
    const MethodResult run = m.run(in);
    const ParameterizationResult& r = *run;
    ASSERT_TRUE(r.usable()) << r.message;
    EXPECT_EQ(r.method, "cetm");
    // The result keeps its own type: the record has CETM's block, not only the common keys.
    const nlohmann::json rec = r.to_json();
    ASSERT_TRUE(rec.contains("cetm"));
    EXPECT_TRUE(rec["cetm"]["converged"].get<bool>());
    EXPECT_EQ(rec["cetm"]["minimizer"], std::string(name) == "cetm" ? "newton" : "ceres");
    EXPECT_EQ(r.uv_faces, e.uv_faces);
    EXPECT_LE(r.harmonic_residual, 1e-10);  // the max angle error
    // The outline is where the layout put the tile's vertices: the tile mapped by CETM's own shape.
    const std::vector<Eigen::Vector2d> o = m.outline(in, r);
    ASSERT_EQ(o.size(), e.tile.vertices.size());
    const CetmResult c = cetm_on_cut(mesh, g, e.cut, CetmOptions{});
    const Tile t = mapped_tile(g.tiles.at(e.cut.tile_index), c.shape_map);
    const std::vector<int> corners = tile_corner_vertices(e);
    for (size_t k = 0; k < o.size(); ++k)
      EXPECT_LT((o[k] - t.vertices[e.cut.tile_vertex[corners[k]]].pos).norm(), 1e-8) << k;
  }
}
