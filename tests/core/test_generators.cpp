// Tests for the procedural mesh generators. The topology checks are done here with a small,
// self-contained kit (independent of the mesh report) so the generators can be trusted on their own.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/report.h"

namespace {

using orb::TriMesh;

constexpr double kPi = 3.14159265358979323846;

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    p[a] = b;
    return true;
  }
};

/// What the generators promise, measured directly from V and F.
struct Topo {
  int V = 0, E = 0, F = 0;
  int unreferenced = 0;
  int components = 0;
  int boundary_edges = 0, boundary_loops = 0;
  int overfull_edges = 0;       // edges in more than two faces
  int repeated_index_faces = 0;  // a face naming a vertex twice
  int zero_area_faces = 0;       // area below 1e-9 of the mean area
  int duplicate_faces = 0;       // two faces on the same three vertices
  int bad_links = 0;             // vertex whose link is not one cycle or one path
  bool oriented = true;          // each interior edge used once in each direction
  bool orientable = true;        // BFS could flip faces into a consistent orientation
  double min_area = 0, mean_area = 0;
  double signed_volume = 0;
  int chi() const { return V - E + F; }
  bool simplicial_manifold() const {
    return overfull_edges == 0 && repeated_index_faces == 0 && duplicate_faces == 0 &&
           bad_links == 0 && unreferenced == 0;
  }
};

Topo analyse(const TriMesh& m) {
  Topo t;
  t.F = m.num_faces();
  const int nv = m.num_vertices();
  std::vector<char> used(nv, 0);
  for (int f = 0; f < t.F; ++f)
    for (int k = 0; k < 3; ++k) used[m.F(f, k)] = 1;
  for (int v = 0; v < nv; ++v) (used[v] ? t.V : t.unreferenced)++;

  // Faces: repeated indices, duplicates, area, volume.
  std::set<std::array<int, 3>> seen;
  double area_sum = 0;
  t.min_area = 1e300;
  std::vector<double> area(t.F);
  for (int f = 0; f < t.F; ++f) {
    std::array<int, 3> s = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    if (s[0] == s[1] || s[1] == s[2] || s[0] == s[2]) ++t.repeated_index_faces;
    std::sort(s.begin(), s.end());
    if (!seen.insert(s).second) ++t.duplicate_faces;
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    area[f] = 0.5 * (b - a).cross(c - a).norm();
    area_sum += area[f];
    t.min_area = std::min(t.min_area, area[f]);
    t.signed_volume += a.dot(b.cross(c)) / 6.0;
  }
  t.mean_area = t.F ? area_sum / t.F : 0;
  for (int f = 0; f < t.F; ++f)
    if (!(area[f] > 1e-9 * t.mean_area)) ++t.zero_area_faces;

  // Edges: (min, max) -> list of (face, +1 if the face runs min->max).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
  for (int f = 0; f < t.F; ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = m.F(f, k), v = m.F(f, (k + 1) % 3);
      if (u == v) continue;
      edges[{std::min(u, v), std::max(u, v)}].push_back({f, u < v ? 1 : -1});
    }
  t.E = static_cast<int>(edges.size());
  UnionFind boundary(nv), comp(nv);
  std::vector<int> boundary_vertices;
  std::vector<std::vector<std::pair<int, int>>> face_adj(t.F);  // (other face, required relation)
  for (const auto& e : edges) {
    comp.unite(e.first.first, e.first.second);
    const auto& fs = e.second;
    if (fs.size() > 2) ++t.overfull_edges;
    if (fs.size() == 1) {
      ++t.boundary_edges;
      boundary.unite(e.first.first, e.first.second);
      boundary_vertices.push_back(e.first.first);
      boundary_vertices.push_back(e.first.second);
    }
    if (fs.size() == 2) {
      // Consistent iff the two faces run the edge in opposite directions; flipping one face
      // changes that, so the relation "same / opposite flip" is what BFS propagates.
      const bool consistent = fs[0].second != fs[1].second;
      if (!consistent) t.oriented = false;
      face_adj[fs[0].first].push_back({fs[1].first, consistent ? 0 : 1});
      face_adj[fs[1].first].push_back({fs[0].first, consistent ? 0 : 1});
    }
  }
  std::sort(boundary_vertices.begin(), boundary_vertices.end());
  boundary_vertices.erase(std::unique(boundary_vertices.begin(), boundary_vertices.end()),
                          boundary_vertices.end());
  std::set<int> loops, comps;
  for (int v : boundary_vertices) loops.insert(boundary.find(v));
  for (int v = 0; v < nv; ++v)
    if (used[v]) comps.insert(comp.find(v));
  t.boundary_loops = static_cast<int>(loops.size());
  t.components = static_cast<int>(comps.size());

  // Orientability: BFS over faces assigning flip bits.
  std::vector<int> flip(t.F, -1);
  for (int s = 0; s < t.F; ++s) {
    if (flip[s] >= 0) continue;
    flip[s] = 0;
    std::vector<int> stack = {s};
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (const auto& g : face_adj[f]) {
        const int want = flip[f] ^ g.second;
        if (flip[g.first] < 0) {
          flip[g.first] = want;
          stack.push_back(g.first);
        } else if (flip[g.first] != want) {
          t.orientable = false;
        }
      }
    }
  }

  // Links: for each vertex the opposite edges of its faces must form one cycle or one path.
  std::vector<std::vector<std::pair<int, int>>> link(nv);
  for (int f = 0; f < t.F; ++f)
    for (int k = 0; k < 3; ++k) link[m.F(f, k)].push_back({m.F(f, (k + 1) % 3), m.F(f, (k + 2) % 3)});
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    std::map<int, int> degree, index;
    for (const auto& e : link[v]) {
      ++degree[e.first];
      ++degree[e.second];
    }
    for (const auto& d : degree) index[d.first] = static_cast<int>(index.size());
    UnionFind uf(static_cast<int>(index.size()));
    int pieces = static_cast<int>(index.size()), ends = 0;
    bool ok = true;
    std::set<std::pair<int, int>> link_edges;
    for (const auto& e : link[v]) {
      if (e.first == v || e.second == v || e.first == e.second) ok = false;
      if (!link_edges.insert({std::min(e.first, e.second), std::max(e.first, e.second)}).second) ok = false;
      if (uf.unite(index[e.first], index[e.second])) --pieces;
    }
    for (const auto& d : degree) {
      if (d.second > 2) ok = false;
      if (d.second == 1) ++ends;
    }
    if (!ok || pieces != 1 || !(ends == 0 || ends == 2)) ++t.bad_links;
  }
  return t;
}

/// Clean simplicial manifold, one component, no zero-area faces.
void expect_clean(const Topo& t, const std::string& what) {
  EXPECT_TRUE(t.simplicial_manifold()) << what << ": overfull edges " << t.overfull_edges
                                       << ", repeated " << t.repeated_index_faces << ", duplicate faces "
                                       << t.duplicate_faces << ", bad links " << t.bad_links
                                       << ", unreferenced " << t.unreferenced;
  EXPECT_EQ(t.components, 1) << what;
  EXPECT_EQ(t.zero_area_faces, 0) << what << " (min area " << t.min_area << ", mean " << t.mean_area << ")";
  EXPECT_TRUE(std::isfinite(t.signed_volume)) << what;
}

bool same_mesh(const TriMesh& a, const TriMesh& b) {
  return a.V.rows() == b.V.rows() && a.F.rows() == b.F.rows() && a.V == b.V && a.F == b.F;
}

/// Every face's normal points away from the origin (star-shaped closed surfaces).
int inward_faces(const TriMesh& m) {
  int bad = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    if ((b - a).cross(c - a).dot(a + b + c) <= 0) ++bad;
  }
  return bad;
}

/// Faces with non-positive signed area in the xy plane.
int clockwise_faces_xy(const TriMesh& m) {
  int bad = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    if ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() <= 0) ++bad;
  }
  return bad;
}

template <class F>
void expect_input_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected orb::InputError mentioning '" << needle << "'";
  } catch (const orb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------

// The kit itself must catch what it is meant to catch.
TEST(GeneratorsTestKit, CatchesBrokenMeshes) {
  auto mesh = [](std::vector<std::array<double, 3>> v, std::vector<std::array<int, 3>> f) {
    TriMesh m;
    m.V.resize(static_cast<int>(v.size()), 3);
    m.F.resize(static_cast<int>(f.size()), 3);
    for (std::size_t i = 0; i < v.size(); ++i) m.V.row(i) << v[i][0], v[i][1], v[i][2];
    for (std::size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
    return m;
  };
  const std::vector<std::array<double, 3>> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 1, 1}};
  const std::vector<std::array<double, 3>> pts4(pts.begin(), pts.begin() + 4);
  const Topo ok = analyse(mesh(pts4, {{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(ok.simplicial_manifold());
  EXPECT_TRUE(ok.oriented);
  EXPECT_EQ(ok.boundary_loops, 1);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 2}, {0, 2, 3}})).unreferenced, 2);
  const Topo flipped = analyse(mesh(pts4, {{0, 1, 2}, {0, 3, 2}}));
  EXPECT_FALSE(flipped.oriented);
  EXPECT_TRUE(flipped.orientable);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 2}, {2, 1, 0}})).duplicate_faces, 1);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 2}, {0, 1, 3}, {0, 1, 5}})).overfull_edges, 1);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 2}, {0, 3, 4}})).bad_links, 1);  // bow tie at vertex 0
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 1}})).repeated_index_faces, 1);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 3}})).zero_area_faces, 1);
  EXPECT_EQ(analyse(mesh(pts, {{0, 1, 2}, {3, 4, 5}})).components, 2);
}

TEST(Generators, IcosphereCountsTopologyOrientation) {
  for (int s = 0; s <= 5; ++s) {
    const TriMesh m = orb::make_icosphere(s);
    const long long p = 1LL << (2 * s);
    EXPECT_EQ(m.num_vertices(), 10 * p + 2);
    EXPECT_EQ(m.num_faces(), 20 * p);
    const Topo t = analyse(m);
    const std::string what = "icosphere " + std::to_string(s);
    expect_clean(t, what);
    EXPECT_EQ(t.E, 30 * p);
    EXPECT_EQ(t.chi(), 2);
    EXPECT_EQ(t.boundary_edges, 0);
    EXPECT_TRUE(t.oriented);
    EXPECT_TRUE(t.orientable);
    EXPECT_GT(t.signed_volume, 0) << what;
    EXPECT_EQ(inward_faces(m), 0) << what;
    for (int v = 0; v < m.num_vertices(); ++v) ASSERT_NEAR(m.V.row(v).norm(), 1.0, 1e-12);
    if (s >= 4) {
      EXPECT_NEAR(t.signed_volume, 4.0 / 3.0 * kPi, 0.01);
    }
  }
}

TEST(Generators, IcosphereLargeLevelCounts) {
  const TriMesh m = orb::make_icosphere(8);
  EXPECT_EQ(m.num_vertices(), 655362);
  EXPECT_EQ(m.num_faces(), 1310720);
  EXPECT_EQ(inward_faces(m), 0);
  for (int v = 0; v < m.num_vertices(); ++v) ASSERT_NEAR(m.V.row(v).norm(), 1.0, 1e-12);
  EXPECT_GE(m.F.minCoeff(), 0);
  EXPECT_LT(m.F.maxCoeff(), m.num_vertices());
}

TEST(Generators, IcosphereNoiseIsRadialAndDeterministic) {
  const TriMesh a = orb::make_icosphere(3, 0.3, 7), b = orb::make_icosphere(3, 0.3, 7);
  const TriMesh c = orb::make_icosphere(3, 0.3, 8), clean = orb::make_icosphere(3);
  EXPECT_TRUE(same_mesh(a, b));
  EXPECT_FALSE(a.V == c.V);
  EXPECT_EQ(a.F, clean.F);
  EXPECT_TRUE(same_mesh(orb::make_icosphere(3, 0.0, 1), orb::make_icosphere(3, 0.0, 99)));
  // Mean edge length of level 3 is about 0.15: radii within 1 +- 0.3 * that, same directions.
  double lo = 10, hi = 0;
  for (int v = 0; v < a.num_vertices(); ++v) {
    const double r = a.V.row(v).norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    ASSERT_NEAR((a.V.row(v) / r - clean.V.row(v)).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(lo, 1 - 0.3 * 0.2);
  EXPECT_LT(hi, 1 + 0.3 * 0.2);
  EXPECT_LT(lo, 0.99);
  EXPECT_GT(hi, 1.01);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TriMesh n = orb::make_icosphere(0, 0.5, seed);  // coarsest mesh, largest noise
    const Topo t = analyse(n);
    expect_clean(t, "noisy icosahedron");
    EXPECT_EQ(inward_faces(n), 0);
    EXPECT_GT(t.signed_volume, 0);
  }
}

TEST(Generators, IcosphereNearPicksSmallestLevel) {
  EXPECT_EQ(orb::make_icosphere_near(1).num_vertices(), 12);
  EXPECT_EQ(orb::make_icosphere_near(12).num_vertices(), 12);
  EXPECT_EQ(orb::make_icosphere_near(13).num_vertices(), 42);
  EXPECT_EQ(orb::make_icosphere_near(642).num_vertices(), 642);
  EXPECT_EQ(orb::make_icosphere_near(643).num_vertices(), 2562);
  EXPECT_EQ(orb::make_icosphere_near(1000).num_vertices(), 2562);
  EXPECT_TRUE(same_mesh(orb::make_icosphere_near(100, 0.2, 5), orb::make_icosphere(2, 0.2, 5)));
}

TEST(Generators, BumpyBlob) {
  const TriMesh m = orb::make_bumpy_blob(4, 0.3, 3);
  EXPECT_EQ(m.num_vertices(), 2562);
  const Topo t = analyse(m);
  expect_clean(t, "bumpy blob");
  EXPECT_EQ(t.chi(), 2);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(inward_faces(m), 0);
  EXPECT_GT(t.signed_volume, 4.0 / 3.0 * kPi);
  double hi = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    ASSERT_GE(m.V.row(v).norm(), 1.0 - 1e-12);
    hi = std::max(hi, m.V.row(v).norm());
  }
  EXPECT_GT(hi, 1.1);  // there are bumps
  EXPECT_LT(hi, 1.0 + 0.3 * 5.0);
  EXPECT_TRUE(same_mesh(m, orb::make_bumpy_blob(4, 0.3, 3)));
  EXPECT_FALSE(m.V == orb::make_bumpy_blob(4, 0.3, 4).V);
  EXPECT_TRUE(same_mesh(orb::make_bumpy_blob(3, 0.0, 9), orb::make_icosphere(3)));
  EXPECT_EQ(inward_faces(orb::make_bumpy_blob(2, 2.0, 11)), 0);
}

TEST(Generators, Disk) {
  for (int rings = 1; rings <= 6; ++rings) {
    const TriMesh m = orb::make_disk(rings);
    const std::string what = "disk " + std::to_string(rings);
    EXPECT_EQ(m.num_vertices(), 1 + 3 * rings * (rings + 1)) << what;
    EXPECT_EQ(m.num_faces(), 6 * rings * rings) << what;
    const Topo t = analyse(m);
    expect_clean(t, what);
    EXPECT_EQ(t.chi(), 1) << what;
    EXPECT_EQ(t.boundary_loops, 1) << what;
    EXPECT_EQ(t.boundary_edges, 6 * rings) << what;
    EXPECT_TRUE(t.oriented) << what;
    EXPECT_EQ(clockwise_faces_xy(m), 0) << what;
    for (int v = 0; v < m.num_vertices(); ++v) ASSERT_EQ(m.V(v, 2), 0.0);
    // Ring i (1-based) holds 6i vertices at radius i / rings.
    for (int i = 1, v = 1; i <= rings; ++i)
      for (int k = 0; k < 6 * i; ++k, ++v) ASSERT_NEAR(m.V.row(v).norm(), double(i) / rings, 1e-12);
  }
  // Maximum noise never flips a triangle; boundary stays on the unit circle.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TriMesh m = orb::make_disk(8, 0.25, 0.0, seed);
    EXPECT_EQ(clockwise_faces_xy(m), 0) << "seed " << seed;
    for (int v = 1 + 3 * 7 * 8; v < m.num_vertices(); ++v) ASSERT_NEAR(m.V.row(v).norm(), 1.0, 1e-12);
    for (int v = 0; v < 1 + 3 * 7 * 8; ++v) ASSERT_LT(m.V.row(v).norm(), 1.0);
  }
  const TriMesh b = orb::make_disk(5, 0.1, 0.5, 2);
  for (int v = 0; v < b.num_vertices(); ++v) {
    const double r2 = b.V(v, 0) * b.V(v, 0) + b.V(v, 1) * b.V(v, 1);
    ASSERT_NEAR(b.V(v, 2), 0.5 * (1 - r2), 1e-12);
  }
  EXPECT_NEAR(b.V(0, 2), 0.5, 0.5 * 0.05);
  expect_clean(analyse(b), "bumped disk");
  EXPECT_TRUE(same_mesh(b, orb::make_disk(5, 0.1, 0.5, 2)));
  EXPECT_FALSE(b.V == orb::make_disk(5, 0.1, 0.5, 3).V);
  EXPECT_TRUE(same_mesh(orb::make_disk(5, 0, 0, 2), orb::make_disk(5, 0, 0, 3)));
}

TEST(Generators, Torus) {
  for (int n = 3; n <= 6; ++n)
    for (int m = 3; m <= 6; ++m) {
      const TriMesh t3 = orb::make_torus(n, m);
      const std::string what = "torus " + std::to_string(n) + "x" + std::to_string(m);
      EXPECT_EQ(t3.num_vertices(), n * m);
      EXPECT_EQ(t3.num_faces(), 2 * n * m);
      const Topo t = analyse(t3);
      expect_clean(t, what);
      EXPECT_EQ(t.chi(), 0) << what;
      EXPECT_EQ(t.boundary_edges, 0) << what;
      EXPECT_TRUE(t.oriented) << what;
      EXPECT_GT(t.signed_volume, 0) << what;
    }
  const TriMesh fine = orb::make_torus(128, 64, 1.0, 0.4);
  EXPECT_NEAR(analyse(fine).signed_volume, 2 * kPi * kPi * 1.0 * 0.4 * 0.4, 0.01);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TriMesh n = orb::make_torus(12, 6, 2.0, 0.5, 0.25, seed);
    const Topo t = analyse(n);
    expect_clean(t, "noisy torus");
    EXPECT_TRUE(t.oriented);
    EXPECT_GT(t.signed_volume, 0);
  }
  EXPECT_TRUE(same_mesh(orb::make_torus(10, 5, 1, 0.3, 0.2, 4), orb::make_torus(10, 5, 1, 0.3, 0.2, 4)));
  EXPECT_FALSE(orb::make_torus(10, 5, 1, 0.3, 0.2, 4).V == orb::make_torus(10, 5, 1, 0.3, 0.2, 5).V);
}

TEST(Generators, Annulus) {
  for (int n = 3; n <= 6; ++n)
    for (int m = 1; m <= 3; ++m) {
      const TriMesh a = orb::make_annulus(n, m);
      const std::string what = "annulus " + std::to_string(n) + "x" + std::to_string(m);
      EXPECT_EQ(a.num_vertices(), n * (m + 1));
      EXPECT_EQ(a.num_faces(), 2 * n * m);
      const Topo t = analyse(a);
      expect_clean(t, what);
      EXPECT_EQ(t.chi(), 0) << what;
      EXPECT_EQ(t.boundary_loops, 2) << what;
      EXPECT_EQ(t.boundary_edges, 2 * n) << what;
      EXPECT_TRUE(t.oriented) << what;
      EXPECT_EQ(clockwise_faces_xy(a), 0) << what;
    }
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const TriMesh a = orb::make_annulus(24, 6, 0.3, 1.2, 0.25, seed);
    EXPECT_EQ(clockwise_faces_xy(a), 0);
    for (int v = 0; v < a.num_vertices(); ++v) {
      const double r = a.V.row(v).norm();
      ASSERT_GE(r, 0.3 - 1e-12);
      ASSERT_LE(r, 1.2 + 1e-12);
      if (v < 24) {
        ASSERT_NEAR(r, 0.3, 1e-12);
      }
      if (v >= 24 * 6) {
        ASSERT_NEAR(r, 1.2, 1e-12);
      }
    }
  }
  EXPECT_TRUE(same_mesh(orb::make_annulus(9, 3, 0.5, 1, 0.2, 1), orb::make_annulus(9, 3, 0.5, 1, 0.2, 1)));
  EXPECT_FALSE(orb::make_annulus(9, 3, 0.5, 1, 0.2, 1).V == orb::make_annulus(9, 3, 0.5, 1, 0.2, 2).V);
}

TEST(Generators, MoebiusIsNonOrientable) {
  for (int n = 3; n <= 7; ++n)
    for (int m = 1; m <= 4; ++m) {
      const TriMesh b = orb::make_moebius(n, m);
      const std::string what = "moebius " + std::to_string(n) + "x" + std::to_string(m);
      EXPECT_EQ(b.num_vertices(), n * (m + 1));
      EXPECT_EQ(b.num_faces(), 2 * n * m);
      const Topo t = analyse(b);
      expect_clean(t, what);
      EXPECT_EQ(t.chi(), 0) << what;
      EXPECT_EQ(t.boundary_loops, 1) << what;
      EXPECT_EQ(t.boundary_edges, 2 * n) << what;
      EXPECT_FALSE(t.oriented) << what;
      EXPECT_FALSE(t.orientable) << what;
    }
  const TriMesh n1 = orb::make_moebius(20, 4, 0.25, 1);
  const Topo t = analyse(n1);
  expect_clean(t, "noisy moebius");
  EXPECT_FALSE(t.orientable);
  EXPECT_TRUE(same_mesh(n1, orb::make_moebius(20, 4, 0.25, 1)));
  EXPECT_FALSE(n1.V == orb::make_moebius(20, 4, 0.25, 2).V);
}

TEST(Generators, KleinBottleIsClosedNonOrientable) {
  for (int n = 3; n <= 7; ++n)
    for (int m = 3; m <= 8; ++m) {
      const TriMesh k = orb::make_klein_bottle(n, m);
      const std::string what = "klein " + std::to_string(n) + "x" + std::to_string(m);
      EXPECT_EQ(k.num_vertices(), n * m);
      EXPECT_EQ(k.num_faces(), 2 * n * m);
      const Topo t = analyse(k);
      expect_clean(t, what);
      EXPECT_EQ(t.chi(), 0) << what;
      EXPECT_EQ(t.boundary_edges, 0) << what;
      EXPECT_FALSE(t.oriented) << what;
      EXPECT_FALSE(t.orientable) << what;
      // No two vertices at the same place (the figure-8 self-intersection is avoided).
      std::set<std::array<double, 3>> pos;
      for (int v = 0; v < k.num_vertices(); ++v) pos.insert({k.V(v, 0), k.V(v, 1), k.V(v, 2)});
      EXPECT_EQ(static_cast<int>(pos.size()), k.num_vertices()) << what;
    }
  const TriMesh n1 = orb::make_klein_bottle(24, 12, 0.25, 3);
  const Topo t = analyse(n1);
  expect_clean(t, "noisy klein bottle");
  EXPECT_FALSE(t.orientable);
  EXPECT_TRUE(same_mesh(n1, orb::make_klein_bottle(24, 12, 0.25, 3)));
  EXPECT_FALSE(n1.V == orb::make_klein_bottle(24, 12, 0.25, 4).V);
}

TEST(Generators, ProjectivePlaneIsClosedNonOrientableChiOne) {
  for (int rings = 2; rings <= 7; ++rings) {
    const TriMesh p = orb::make_projective_plane(rings);
    const std::string what = "projective plane " + std::to_string(rings);
    EXPECT_EQ(p.num_vertices(), 1 + 3 * rings * rings) << what;
    EXPECT_EQ(p.num_faces(), 6 * rings * rings) << what;
    const Topo t = analyse(p);
    expect_clean(t, what);
    EXPECT_EQ(t.E, 9 * rings * rings) << what;
    EXPECT_EQ(t.chi(), 1) << what;
    EXPECT_EQ(t.boundary_edges, 0) << what;
    EXPECT_FALSE(t.orientable) << what;
    // Boy's surface is an immersion: no face is much smaller than the average.
    EXPECT_GT(t.min_area, 1e-3 * t.mean_area) << what;
  }
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TriMesh p = orb::make_projective_plane(6, 0.25, seed);
    const Topo t = analyse(p);
    expect_clean(t, "noisy projective plane");
    EXPECT_EQ(t.chi(), 1);
    EXPECT_FALSE(t.orientable);
  }
  EXPECT_TRUE(same_mesh(orb::make_projective_plane(5, 0.2, 1), orb::make_projective_plane(5, 0.2, 1)));
  EXPECT_FALSE(orb::make_projective_plane(5, 0.2, 1).V == orb::make_projective_plane(5, 0.2, 2).V);
}

TEST(Generators, BadParametersThrow) {
  expect_input_error([] { orb::make_icosphere(-1); }, "subdivisions");
  expect_input_error([] { orb::make_icosphere(11); }, "[0, 10]");
  expect_input_error([] { orb::make_icosphere(2, -0.1); }, "noise");
  expect_input_error([] { orb::make_icosphere(2, NAN); }, "noise");
  expect_input_error([] { orb::make_icosphere_near(0); }, "target_vertices");
  expect_input_error([] { orb::make_bumpy_blob(2, -1.0); }, "amplitude");
  expect_input_error([] { orb::make_disk(0); }, "rings");
  expect_input_error([] { orb::make_disk(3, 0.3); }, "noise");
  expect_input_error([] { orb::make_disk(3, 0.1, INFINITY); }, "bump");
  expect_input_error([] { orb::make_torus(2, 5); }, "n");
  expect_input_error([] { orb::make_torus(5, 2); }, "m");
  expect_input_error([] { orb::make_torus(5, 5, 1.0, 1.0); }, "0 < r < R");
  expect_input_error([] { orb::make_torus(5, 5, 1.0, -0.1); }, "0 < r < R");
  expect_input_error([] { orb::make_torus(100000, 100000); }, "vertices");
  expect_input_error([] { orb::make_annulus(2, 3); }, "n");
  expect_input_error([] { orb::make_annulus(5, 0); }, "m");
  expect_input_error([] { orb::make_annulus(5, 2, 1.0, 0.5); }, "r0 < r1");
  expect_input_error([] { orb::make_annulus(5, 2, 0.0, 0.5); }, "r0 < r1");
  expect_input_error([] { orb::make_moebius(2, 2); }, "n");
  expect_input_error([] { orb::make_moebius(5, 0); }, "m");
  expect_input_error([] { orb::make_moebius(5, 2, 0.5); }, "noise");
  expect_input_error([] { orb::make_klein_bottle(2, 6); }, "n");
  expect_input_error([] { orb::make_klein_bottle(6, 2); }, "m");
  expect_input_error([] { orb::make_projective_plane(1); }, "rings");
  expect_input_error([] { orb::make_projective_plane(4, 1.0); }, "noise");
}

TEST(Generators, ByName) {
  const auto& names = orb::generator_names();
  EXPECT_EQ(names.size(), 9u);
  const std::map<std::string, int> chi = {{"icosphere", 2}, {"icosphere_near", 2}, {"bumpy_blob", 2},
                                          {"disk", 1},      {"torus", 0},          {"annulus", 0},
                                          {"moebius", 0},   {"klein_bottle", 0},   {"projective_plane", 1}};
  for (const auto& name : names) {
    ASSERT_TRUE(chi.count(name)) << name;
    EXPECT_FALSE(orb::generator_parameters(name).empty());
    const TriMesh m = orb::make_generated(name, {});
    const Topo t = analyse(m);
    expect_clean(t, name);
    EXPECT_EQ(t.chi(), chi.at(name)) << name;
  }
  EXPECT_TRUE(same_mesh(orb::make_generated("torus", {{"n", 9}, {"m", 5}, {"noise", 0.1}, {"seed", 3}}),
                        orb::make_torus(9, 5, 1.0, 0.4, 0.1, 3)));
  EXPECT_TRUE(same_mesh(orb::make_generated("disk", {{"rings", 4}, {"bump", 0.2}}), orb::make_disk(4, 0, 0.2)));
  expect_input_error([] { orb::make_generated("sphere", {}); }, "icosphere, icosphere_near");
  expect_input_error([] { orb::make_generated("torus", {{"radius", 1}}); }, "n, m, R, r, noise, seed");
  expect_input_error([] { orb::make_generated("torus", {{"n", 4.5}}); }, "'n' must be an integer");
  expect_input_error([] { orb::make_generated("disk", {{"seed", -1}}); }, "seed");
  expect_input_error([] { orb::make_generated("disk", {{"rings", 0}}); }, "rings");
  expect_input_error([] { orb::generator_parameters("cube"); }, "valid:");
}

// The project's mesh report must agree with the generators' promises.
TEST(GeneratorsReport, MatchesMeshReport) {
  using orb::SurfaceType;
  struct Case {
    std::string what;
    TriMesh mesh;
    SurfaceType surface;
    int chi, loops;
    bool orientable;
  };
  const std::vector<Case> cases = {
      {"icosphere", orb::make_icosphere(2, 0.2, 3), SurfaceType::Sphere, 2, 0, true},
      {"bumpy blob", orb::make_bumpy_blob(2), SurfaceType::Sphere, 2, 0, true},
      {"disk", orb::make_disk(4, 0.2, 0.3), SurfaceType::Disk, 1, 1, true},
      {"disk 1", orb::make_disk(1), SurfaceType::Disk, 1, 1, true},
      {"torus", orb::make_torus(8, 5, 1, 0.4, 0.2), SurfaceType::Torus, 0, 0, true},
      {"torus 3x3", orb::make_torus(3, 3), SurfaceType::Torus, 0, 0, true},
      {"annulus", orb::make_annulus(10, 3, 0.5, 1, 0.2), SurfaceType::Annulus, 0, 2, true},
      {"annulus 3x1", orb::make_annulus(3, 1), SurfaceType::Annulus, 0, 2, true},
      {"moebius", orb::make_moebius(12, 3, 0.2), SurfaceType::MobiusBand, 0, 1, false},
      {"moebius 3x1", orb::make_moebius(3, 1), SurfaceType::MobiusBand, 0, 1, false},
      {"klein bottle", orb::make_klein_bottle(12, 8, 0.2), SurfaceType::KleinBottle, 0, 0, false},
      {"klein bottle 3x3", orb::make_klein_bottle(3, 3), SurfaceType::KleinBottle, 0, 0, false},
      {"projective plane", orb::make_projective_plane(5, 0.2), SurfaceType::ProjectivePlane, 1, 0, false},
      {"projective plane 2", orb::make_projective_plane(2), SurfaceType::ProjectivePlane, 1, 0, false},
  };
  for (const auto& c : cases) {
    const orb::MeshReport r = orb::make_report(c.mesh);
    std::string problems;
    for (const auto& p : r.problems()) problems += p + "; ";
    EXPECT_TRUE(r.clean()) << c.what << ": " << problems;
    EXPECT_EQ(r.surface, c.surface) << c.what << ": " << r.topology_string();
    EXPECT_EQ(r.euler_characteristic, c.chi) << c.what;
    EXPECT_EQ(r.boundary_loops, c.loops) << c.what;
    EXPECT_EQ(r.orientable, c.orientable) << c.what;
    EXPECT_EQ(r.oriented, c.orientable) << c.what;
    EXPECT_EQ(r.components, 1) << c.what;
    EXPECT_EQ(r.degenerate_faces, 0) << c.what;
    EXPECT_EQ(r.duplicate_faces, 0) << c.what;
    EXPECT_EQ(r.duplicate_vertices, 0) << c.what;
    EXPECT_TRUE(r.edge_manifold && r.vertex_manifold) << c.what;
  }
  const orb::MeshReport m = orb::make_report(orb::make_moebius(10, 2));
  EXPECT_NE(m.topology_string().find("mobius"), std::string::npos) << m.topology_string();
  EXPECT_FALSE(m.orientable);
}

}  // namespace
