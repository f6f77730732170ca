// Fixed-boundary Tutte: the second method built from the solver's parts.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <set>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/tutte_fixed_boundary.h"
#include "test_support.h"

using namespace orb;

namespace {

/// Interior vertices of a disk (not on a boundary edge), from the mesh alone.
std::vector<char> on_boundary(const TriMesh& m) {
  const EdgeTopology topo(m);
  std::vector<char> b(m.num_vertices(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e)) b[topo.edge_v[e][0]] = b[topo.edge_v[e][1]] = 1;
  return b;
}

TEST(TutteFixedBoundary, BoundaryShapeTableNamesEveryShape) {
  for (BoundaryShape b : all_boundary_shapes()) EXPECT_EQ(boundary_shape_from_string(to_string(b)), b);
  EXPECT_EQ(all_boundary_shapes().size(), 2u);
  EXPECT_NE(test::message_of<InputError>([] { boundary_shape_from_string("oval"); }).find("circle, square"),
            std::string::npos);
}

TEST(TutteFixedBoundary, BijectiveOnGeneratedDisksWithUniformAndMeanValueWeights) {
  for (std::uint64_t seed : {1, 2, 3})
    for (WeightType w : {WeightType::Uniform, WeightType::MeanValue}) {
      const TriMesh m = test::mesh_of(SurfaceType::Disk, seed);  // noisy bumpy disk
      TutteOptions o;
      o.weights = w;
      const ParameterizationResult r = tutte_fixed_boundary(m, o);
      ASSERT_TRUE(r.usable()) << r.message;
      EXPECT_EQ(r.flipped_faces, 0);
      EXPECT_EQ(r.degenerate_faces, 0);
      EXPECT_LT(r.harmonic_residual, 1e-12);
      EXPECT_EQ(r.method, "tutte-fixed-boundary");
      EXPECT_EQ(r.options["weights"], to_string(w));
      // Boundary vertices on the unit circle; interior strictly inside.
      const auto bnd = on_boundary(m);
      for (int v = 0; v < m.num_vertices(); ++v) {
        const double rad = Eigen::Vector2d(r.uv.row(v)).norm();
        if (bnd[v]) EXPECT_NEAR(rad, 1.0, 1e-14);
        else EXPECT_LT(rad, 1.0);
      }
      // Total signed area = the area of the inscribed boundary polygon (bijective: no overlap).
      double area = 0;
      for (int f = 0; f < m.num_faces(); ++f) {
        const Eigen::Vector2d a = r.uv.row(m.F(f, 0)), b = r.uv.row(m.F(f, 1)), c = r.uv.row(m.F(f, 2));
        area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      }
      const std::vector<int> loop = disk_boundary_loop(m);
      double poly = 0;
      for (size_t i = 0; i < loop.size(); ++i) {
        const Eigen::Vector2d a = r.uv.row(loop[i]), b = r.uv.row(loop[(i + 1) % loop.size()]);
        poly += 0.5 * (a.x() * b.y() - a.y() * b.x());
      }
      EXPECT_NEAR(area, poly, 1e-12);
      EXPECT_GT(poly, 3.0);  // CCW, close to pi
    }
}

TEST(TutteFixedBoundary, PlanarDiskWithUniformWeightsSatisfiesTheConvexCombinationEquations) {
  const TriMesh m = make_disk(12, 0.2, 0.0, 7);  // planar, noisy
  TutteOptions o;
  o.weights = WeightType::Uniform;
  const ParameterizationResult r = tutte_fixed_boundary(m, o);
  ASSERT_TRUE(r.usable()) << r.message;
  // Every interior vertex is the plain average of its neighbours (checked from the mesh alone).
  const EdgeTopology topo(m);
  const auto bnd = on_boundary(m);
  double worst = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (bnd[v]) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int deg = 0;
    for (int i = topo.vert_edge_start[v]; i < topo.vert_edge_start[v + 1]; ++i) {
      const int e = topo.vert_edge[i];
      const int u = topo.edge_v[e][0] == v ? topo.edge_v[e][1] : topo.edge_v[e][0];
      sum += Eigen::Vector2d(r.uv.row(u));
      ++deg;
    }
    worst = std::max(worst, (Eigen::Vector2d(r.uv.row(v)) - sum / deg).norm());
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(r.flipped_faces, 0);
}

TEST(TutteFixedBoundary, SquareBoundaryByArcLength) {
  const TriMesh m = make_disk(8, 0.0, 0.0, 1);  // boundary: 48 equally spaced vertices
  TutteOptions o;
  o.boundary = BoundaryShape::Square;
  const ParameterizationResult r = tutte_fixed_boundary(m, o);
  ASSERT_TRUE(r.usable()) << r.message;
  const std::vector<int> loop = disk_boundary_loop(m);
  ASSERT_EQ(loop.size(), 48u);
  for (size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector2d p = r.uv.row(loop[i]);
    EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 1.0, 1e-14);  // on the square
    const Eigen::Vector2d q = r.uv.row(loop[(i + 1) % loop.size()]);
    EXPECT_NEAR((q - p).lpNorm<1>(), 8.0 / 48, 1e-12);  // equal steps along the perimeter
  }
}

TEST(TutteFixedBoundary, SquareCornersAtGivenVerticesAndEachSideByArcLength) {
  const TriMesh m = make_disk(6, 0.25, 0.2, 3);  // noisy boundary: unequal edge lengths
  const std::vector<int> loop = disk_boundary_loop(m);
  const size_t n = loop.size();
  // Corners at uneven loop positions, starting away from the loop's first vertex.
  const std::vector<size_t> at = {3, 9, 20, n - 5};
  TutteOptions o;
  o.boundary = BoundaryShape::Square;
  for (size_t a : at) o.square_corners.push_back(loop[a]);
  const ParameterizationResult r = tutte_fixed_boundary(m, o);
  ASSERT_TRUE(r.usable()) << r.message;
  const Eigen::Vector2d corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_LT((Eigen::Vector2d(r.uv.row(loop[at[k]])) - corner[k]).norm(), 1e-14) << "corner " << k;
    // Between corner k and k+1: on side k, at the 3D arc-length fraction of that stretch.
    const size_t b = at[k], e = k + 1 < 4 ? at[k + 1] : at[0] + n;
    double total = 0;
    for (size_t i = b; i < e; ++i) total += (m.V.row(loop[(i + 1) % n]) - m.V.row(loop[i % n])).norm();
    double run = 0;
    for (size_t i = b; i < e; ++i) {
      const Eigen::Vector2d expect = corner[k] + (run / total) * (corner[(k + 1) % 4] - corner[k]);
      EXPECT_LT((Eigen::Vector2d(r.uv.row(loop[i % n])) - expect).norm(), 1e-12) << "side " << k << " vertex " << i;
      run += (m.V.row(loop[(i + 1) % n]) - m.V.row(loop[i % n])).norm();
    }
  }
  EXPECT_EQ(r.options["square_corners"].get<std::vector<int>>(), o.square_corners);
}

TEST(TutteFixedBoundary, SquareCornersOffTheBoundaryOrOutOfOrderAreNamed) {
  const TriMesh m = make_disk(5);
  const std::vector<int> loop = disk_boundary_loop(m);
  TutteOptions o;
  o.boundary = BoundaryShape::Square;
  o.square_corners = {loop[0], loop[10], loop[5], loop[15]};
  std::string msg = test::message_of<InputError>([&] { tutte_fixed_boundary(m, o); });
  EXPECT_NE(msg.find("not in the boundary loop's order"), std::string::npos) << msg;
  int interior = -1;
  for (int v = 0; v < m.num_vertices() && interior < 0; ++v)
    if (std::find(loop.begin(), loop.end(), v) == loop.end()) interior = v;
  o.square_corners = {loop[0], loop[5], loop[10], interior};
  msg = test::message_of<InputError>([&] { tutte_fixed_boundary(m, o); });
  EXPECT_NE(msg.find("is not a boundary vertex"), std::string::npos) << msg;
  std::string why;
  o.square_corners = {loop[0], loop[5], loop[10]};
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("expected 4"), std::string::npos) << why;
  o.square_corners = {loop[0], loop[5], loop[5], loop[10]};
  EXPECT_FALSE(o.valid(&why));
  o.square_corners = {loop[0], loop[5], loop[10], loop[15]};
  o.boundary = BoundaryShape::Circle;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("only used with the square"), std::string::npos) << why;
}

TEST(TutteFixedBoundary, WrongTopologyAndBadOptionsAreNamed) {
  const std::string msg = test::message_of<MeshError>([] { tutte_fixed_boundary(make_icosphere(1)); });
  EXPECT_NE(msg.find("needs a disk"), std::string::npos) << msg;
  TutteOptions o;
  o.solver = LinearSolver::Cholmod;  // mean-value weights are not symmetric
  EXPECT_THROW(tutte_fixed_boundary(make_disk(3), o), InputError);
  o = TutteOptions{};
  o.max_residual = -1;
  EXPECT_THROW(tutte_fixed_boundary(make_disk(3), o), InputError);
}

TEST(TutteFixedBoundary, EverySolverPathGivesTheSameMap) {
  const TriMesh m = test::mesh_of(SurfaceType::Disk, 5);
  TutteOptions o;
  o.weights = WeightType::Cotan;
  o.solver = LinearSolver::EigenLDLT;
  const ParameterizationResult ref = tutte_fixed_boundary(m, o);
  for (LinearSolver s : {LinearSolver::Cholmod, LinearSolver::AmgCG, LinearSolver::UmfpackLU}) {
    o.solver = s;
    const ParameterizationResult r = tutte_fixed_boundary(m, o);
    EXPECT_LT((r.uv - ref.uv).cwiseAbs().maxCoeff(), 1e-9) << r.solver;
    EXPECT_NE(r.solver.find("one factor for both"), std::string::npos) << r.solver;
  }
  EXPECT_NE(ref.brief_report().find("tutte-fixed-boundary: ok"), std::string::npos) << ref.brief_report();
  EXPECT_EQ(ref.to_json()["faces"].get<int>(), m.num_faces());
}

}  // namespace
