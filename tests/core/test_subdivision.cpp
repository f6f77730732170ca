// 1-to-4 subdivision: vertex ids are kept (marks stay valid), midpoint keeps the surface, Loop
// follows its masks and smooths (a sphere's vertices get closer to a sphere).
#include <gtest/gtest.h>
#include <cmath>
#include <Eigen/Geometry>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/report.h"
#include "orbifold/core/subdivision.h"

using namespace orb;

namespace {

double total_area(const TriMesh& m) {
  double a = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    a += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
  return a;
}

TEST(Subdivision, TableNamesEverySubdivision) {
  for (Subdivision s : all_subdivisions()) EXPECT_EQ(subdivision_from_string(to_string(s)), s);
  EXPECT_EQ(all_subdivisions().size(), 2u);
  try {
    subdivision_from_string("sqrt3");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("midpoint, loop"), std::string::npos) << e.what();
  }
}

TEST(Subdivision, MidpointKeepsVerticesAndTheSurface) {
  for (const TriMesh& m : {make_bumpy_blob(2, 0.3, 3), make_disk(5, 0.2, 0.3, 2)}) {
    const Subdivided s = subdivide(m, Subdivision::Midpoint);
    const int nv = m.num_vertices();
    ASSERT_EQ(s.mesh.num_faces(), 4 * m.num_faces());
    EXPECT_EQ(s.mesh.V.topRows(nv), m.V);  // ids and positions of the input's vertices kept
    ASSERT_EQ(static_cast<int>(s.edge_parents.size()), s.mesh.num_vertices() - nv);
    for (size_t i = 0; i < s.edge_parents.size(); ++i) {
      const auto [a, b] = s.edge_parents[i];
      EXPECT_LT((s.mesh.V.row(nv + static_cast<int>(i)) - 0.5 * (m.V.row(a) + m.V.row(b))).norm(), 1e-15);
    }
    // Each old face is tiled by its 4 children: same area per parent face (so the same surface).
    for (int f = 0; f < m.num_faces(); ++f) {
      TriMesh parent, kids;
      parent.V = m.V;
      parent.F = m.F.row(f);
      kids.V = s.mesh.V;
      kids.F = s.mesh.F.middleRows(4 * f, 4);
      EXPECT_NEAR(total_area(kids), total_area(parent), 1e-14 * (1 + total_area(parent)));
    }
    // Same topology, consistently oriented.
    const MeshReport a = make_report(m), b = make_report(s.mesh);
    EXPECT_EQ(a.surface, b.surface);
    EXPECT_EQ(a.euler_characteristic, b.euler_characteristic);
    EXPECT_TRUE(b.clean()) << b.text();
  }
}

TEST(Subdivision, LoopFollowsItsMasksAndSmoothsASphere) {
  const TriMesh ico = make_icosphere(1);  // on the unit sphere, valence 5 and 6
  const Subdivided s = subdivide(ico, Subdivision::Loop);
  const int nv = ico.num_vertices();
  const EdgeTopology t(ico);
  // Odd vertices: 3/8 (a + b) + 1/8 (c + d).
  for (int e = 0; e < t.num_edges(); ++e) {
    auto opp = [&](int f) {
      for (int k = 0; k < 3; ++k)
        if (ico.F(f, k) != t.edge_v[e][0] && ico.F(f, k) != t.edge_v[e][1]) return ico.F(f, k);
      return -1;
    };
    const Eigen::RowVector3d expect = 0.375 * (ico.V.row(t.edge_v[e][0]) + ico.V.row(t.edge_v[e][1])) +
                                      0.125 * (ico.V.row(opp(t.edge_face[e][0])) + ico.V.row(opp(t.edge_face[e][1])));
    EXPECT_LT((s.mesh.V.row(nv + e) - expect).norm(), 1e-15);
  }
  // Even vertices: Loop's beta(n) = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n.
  for (int v = 0; v < nv; ++v) {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    const int n = t.vert_edge_start[v + 1] - t.vert_edge_start[v];
    for (int i = t.vert_edge_start[v]; i < t.vert_edge_start[v + 1]; ++i) {
      const int e = t.vert_edge[i];
      sum += ico.V.row(t.edge_v[e][0] == v ? t.edge_v[e][1] : t.edge_v[e][0]);
    }
    const double c = 3.0 / 8 + std::cos(2 * M_PI / n) / 4, beta = (5.0 / 8 - c * c) / n;
    EXPECT_LT((s.mesh.V.row(v) - ((1 - n * beta) * ico.V.row(v) + beta * sum)).norm(), 1e-15);
  }
  // Smoothing: the spread of the radii shrinks (midpoints alone would increase it).
  auto spread = [](const TriMesh& m) {
    const Eigen::VectorXd r = m.V.rowwise().norm();
    return (r.maxCoeff() - r.minCoeff()) / r.mean();
  };
  const Subdivided twice = subdivide(s.mesh, Subdivision::Loop);
  EXPECT_LT(spread(twice.mesh), spread(subdivide(subdivide(ico, Subdivision::Midpoint).mesh, Subdivision::Midpoint).mesh));
}

TEST(Subdivision, LoopOnADiskMovesBoundaryVerticesAlongTheBoundaryOnly) {
  const TriMesh d = make_disk(4, 0.0, 0.0, 1);  // planar, boundary on a circle
  const Subdivided s = subdivide(d, Subdivision::Loop);
  const EdgeTopology t(d);
  for (int e = 0; e < t.num_edges(); ++e) {
    if (!t.is_boundary(e)) continue;
    const auto [a, b] = t.edge_v[e];
    EXPECT_LT((s.mesh.V.row(d.num_vertices() + e) - 0.5 * (d.V.row(a) + d.V.row(b))).norm(), 1e-15);
  }
  EXPECT_EQ(make_report(s.mesh).surface, SurfaceType::Disk);
  EXPECT_LT(s.mesh.V.col(2).cwiseAbs().maxCoeff(), 1e-15);  // a planar disk stays planar
}

}  // namespace
