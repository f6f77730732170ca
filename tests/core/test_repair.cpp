// Mesh repairs: each repair on small meshes built here (exact counts, exact log lines, nothing
// changed silently), the unsafe cases left alone, and the BAD meshes of shared/meshes that the
// repairs can fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/repair.h"
#include "orbifold/core/report.h"
#include "test_data.h"

namespace {

using orb::PolyMesh;
using orb::RepairLog;
using orb::RepairOptions;

#define EXPECT_CONTAINS(haystack, needle)                                                            \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                                  \
      << "text: \"" << (haystack) << "\"\n does not contain: \"" << (needle) << "\""

PolyMesh poly(const orb::TriMesh& t) {
  PolyMesh p;
  p.V = t.V;
  p.face_start.clear();
  for (int f = 0; f <= t.num_faces(); ++f) p.face_start.push_back(3 * f);
  p.face_index.assign(t.F.data(), t.F.data() + t.F.size());
  p.source = "generated:test";
  return p;
}

/// Appends mesh b to a (vertices shifted).
PolyMesh join(const PolyMesh& a, const PolyMesh& b) {
  PolyMesh r = a;
  const int nv = static_cast<int>(a.V.rows());
  r.V.conservativeResize(nv + b.V.rows(), 3);
  r.V.bottomRows(b.V.rows()) = b.V;
  for (int f = 0; f < b.num_faces(); ++f) {
    for (int c = b.face_start[static_cast<size_t>(f)]; c < b.face_start[static_cast<size_t>(f) + 1]; ++c)
      r.face_index.push_back(b.face_index[static_cast<size_t>(c)] + nv);
    r.face_start.push_back(static_cast<int>(r.face_index.size()));
  }
  return r;
}

PolyMesh translated(PolyMesh p, double dx) {
  p.V.col(0).array() += dx;
  return p;
}

/// Every face as its list of corner positions: what a repair that only renumbers must keep.
std::multiset<std::vector<std::array<double, 3>>> geometry(const PolyMesh& p) {
  std::multiset<std::vector<std::array<double, 3>>> s;
  for (int f = 0; f < p.num_faces(); ++f) {
    std::vector<std::array<double, 3>> face;
    for (int c = p.face_start[static_cast<size_t>(f)]; c < p.face_start[static_cast<size_t>(f) + 1]; ++c) {
      const int v = p.face_index[static_cast<size_t>(c)];
      face.push_back({p.V(v, 0), p.V(v, 1), p.V(v, 2)});
    }
    s.insert(face);
  }
  return s;
}

/// Each face as its own three vertices: a triangle soup of the same surface.
PolyMesh unwelded(const orb::TriMesh& t) {
  PolyMesh p;
  p.V.resize(3 * t.num_faces(), 3);
  p.face_start.clear();
  p.face_start.push_back(0);
  for (int f = 0; f < t.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      p.V.row(3 * f + k) = t.V.row(t.F(f, k));
      p.face_index.push_back(3 * f + k);
    }
    p.face_start.push_back(3 * (f + 1));
  }
  return p;
}

RepairOptions only(bool drop, bool weld, bool tri, bool orient, bool largest) {
  RepairOptions o;
  o.drop_unreferenced = drop;
  o.weld_duplicates = weld;
  o.triangulate = tri;
  o.orient = orient;
  o.largest_component = largest;
  return o;
}

}  // namespace

TEST(Repair, OptionsAreValidated) {
  std::string why;
  EXPECT_TRUE(RepairOptions{}.valid(&why)) << why;
  EXPECT_FALSE(RepairOptions{}.largest_component) << "changing the topology must be asked for";
  const RepairOptions none = only(false, false, false, false, false);
  EXPECT_FALSE(none.valid(&why));
  EXPECT_CONTAINS(why, "no repair");
  EXPECT_THROW(orb::repair(poly(orb::make_icosphere(1)), none), orb::InputError);
}

TEST(Repair, CleanMeshIsUnchangedAndTheLogSaysSo) {
  const PolyMesh p = poly(orb::make_icosphere(2));
  RepairLog log;
  RepairOptions all;
  all.largest_component = true;
  const PolyMesh r = orb::repair(p, all, &log);
  EXPECT_TRUE(log.actions.empty());
  EXPECT_FALSE(log.changed());
  EXPECT_EQ(log.text(), "nothing to repair\n");
  EXPECT_EQ(r.V, p.V);
  EXPECT_EQ(r.face_start, p.face_start);
  EXPECT_EQ(r.face_index, p.face_index);
  EXPECT_EQ(r.source, p.source);
}

TEST(Repair, BadIndexArraysAreErrorsNotCrashes) {
  PolyMesh p = poly(orb::make_icosphere(0));
  p.face_index[5] = 1000;
  try {
    orb::repair(p);
    ADD_FAILURE() << "no exception";
  } catch (const orb::MeshError& e) {
    EXPECT_CONTAINS(e.what(), "face 1");
    EXPECT_CONTAINS(e.what(), "1000");
  }
  PolyMesh q = poly(orb::make_icosphere(0));
  q.face_start.back() += 7;
  EXPECT_THROW(orb::repair(q), orb::MeshError);
  PolyMesh e;
  e.face_start.clear();
  EXPECT_THROW(orb::repair(e), orb::MeshError);
}

TEST(Repair, DropsUnreferencedVertices) {
  const orb::TriMesh ico = orb::make_icosphere(1);
  PolyMesh p = poly(ico);
  // Three extra vertices: at the front, in the middle, at the end (ids shift).
  const int nv = ico.num_vertices();
  p.V.resize(nv + 3, 3);
  p.V.row(0) << 9, 9, 9;
  p.V.middleRows(1, 20) = ico.V.topRows(20);
  p.V.row(21) << 8, 8, 8;
  p.V.middleRows(22, nv - 20) = ico.V.bottomRows(nv - 20);
  p.V.row(nv + 2) << 7, 7, 7;
  for (int& v : p.face_index) v = v < 20 ? v + 1 : v + 2;
  ASSERT_EQ(orb::make_report(p).unreferenced_vertices, 3);
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  EXPECT_EQ(log.dropped_unreferenced, 3);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "dropped 3 unreferenced vertices");
  EXPECT_EQ(r.V, ico.V) << "survivors keep their relative order";
  ASSERT_EQ(log.vertex_map.size(), static_cast<size_t>(nv + 3));
  EXPECT_EQ(log.vertex_map[0], -1);
  EXPECT_EQ(log.vertex_map[1], 0);
  EXPECT_EQ(log.vertex_map[21], -1);
  EXPECT_EQ(log.vertex_map[22], 20);
  EXPECT_EQ(log.vertex_map[static_cast<size_t>(nv + 2)], -1);
  EXPECT_EQ(r.face_index, std::vector<int>(ico.F.data(), ico.F.data() + ico.F.size()));
  EXPECT_TRUE(orb::make_report(r).clean());
  // Not asked: kept.
  RepairLog log2;
  const PolyMesh k = orb::repair(p, only(false, true, true, true, false), &log2);
  EXPECT_EQ(k.V.rows(), p.V.rows());
  EXPECT_TRUE(log2.actions.empty());
}

TEST(Repair, WeldsATriangleSoupBackIntoTheSurface) {
  const orb::TriMesh ico = orb::make_icosphere(2);
  const PolyMesh soup = unwelded(ico);
  const orb::MeshReport before = orb::make_report(soup);
  ASSERT_EQ(before.components, ico.num_faces());
  ASSERT_EQ(before.duplicate_vertices, 3 * ico.num_faces() - ico.num_vertices());
  RepairLog log;
  const PolyMesh r = orb::repair(soup, {}, &log);
  EXPECT_EQ(log.welded_vertices, before.duplicate_vertices);
  EXPECT_EQ(log.unwelded_duplicates, 0);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "welded " + std::to_string(before.duplicate_vertices) + " duplicate vertices (at " +
                                std::to_string(ico.num_vertices()) + " positions)");
  EXPECT_EQ(r.V.rows(), ico.num_vertices());
  EXPECT_EQ(geometry(r), geometry(soup)) << "welding renumbers, it does not move anything";
  ASSERT_EQ(log.vertex_map.size(), static_cast<size_t>(soup.V.rows()));
  for (int v = 0; v < soup.V.rows(); ++v) {
    const int w = log.vertex_map[static_cast<size_t>(v)];
    ASSERT_GE(w, 0);
    EXPECT_EQ(r.V.row(w), soup.V.row(v)) << "vertex " << v;
  }
  const orb::MeshReport after = orb::make_report(r);
  EXPECT_TRUE(after.clean()) << after.text();
  EXPECT_EQ(after.surface, orb::SurfaceType::Sphere);
  // Not asked: nothing welded (the soup's vertices are all referenced).
  RepairLog log2;
  const PolyMesh k = orb::repair(soup, only(true, false, true, true, false), &log2);
  EXPECT_EQ(k.V.rows(), soup.V.rows());
  EXPECT_EQ(log2.welded_vertices, 0);
}

TEST(Repair, WeldJoinsACrackAlongASeam) {
  // A disk cut along a radius-like seam: the faces on one side use copies of the seam vertices.
  const orb::TriMesh d = orb::make_disk(5);
  PolyMesh p = poly(d);
  const int nv = d.num_vertices();
  std::vector<int> copy(static_cast<size_t>(nv), -1);
  int added = 0;
  for (int f = 0; f < d.num_faces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += d.V.row(d.F(f, k)).transpose() / 3;
    if (!(c.y() > 0)) continue;  // upper half uses copies of every vertex with y == 0
    for (int k = 0; k < 3; ++k) {
      const int v = d.F(f, k);
      if (std::abs(d.V(v, 1)) > 1e-12) continue;
      if (copy[static_cast<size_t>(v)] < 0) {
        copy[static_cast<size_t>(v)] = nv + added++;
        p.V.conservativeResize(nv + added, 3);
        p.V.row(nv + added - 1) = d.V.row(v);
      }
      p.face_index[static_cast<size_t>(3 * f + k)] = copy[static_cast<size_t>(v)];
    }
  }
  ASSERT_GT(added, 2);
  const orb::MeshReport before = orb::make_report(p);
  ASSERT_FALSE(before.clean()) << "the crack must split the disk";
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  EXPECT_EQ(log.welded_vertices, added);
  const orb::MeshReport after = orb::make_report(r);
  EXPECT_TRUE(after.clean()) << after.text();
  EXPECT_EQ(after.surface, orb::SurfaceType::Disk);
  EXPECT_EQ(r.V.rows(), nv);
}

TEST(Repair, WeldLeavesPinchesApart) {
  // Two icosahedra touching at one point through two distinct vertices (the second is the first
  // reflected through its vertex 0): welding them would pinch the surface there.
  const PolyMesh a = poly(orb::make_icosphere(0));
  PolyMesh b = a;
  b.V = -a.V;
  b.V.rowwise() += 2 * a.V.row(0);
  const PolyMesh two = join(a, b);
  const orb::MeshReport before = orb::make_report(two);
  ASSERT_EQ(before.duplicate_vertices, 1);
  ASSERT_EQ(before.components, 2);
  RepairLog log;
  const PolyMesh r = orb::repair(two, {}, &log);
  EXPECT_EQ(log.welded_vertices, 0);
  EXPECT_EQ(log.unwelded_duplicates, 1);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_CONTAINS(log.actions[0], "kept 1 duplicate vertex apart");
  EXPECT_CONTAINS(log.actions[0], "non-manifold");
  EXPECT_CONTAINS(log.actions[0], "0/" + std::to_string(a.V.rows()));
  const orb::MeshReport after = orb::make_report(r);
  EXPECT_TRUE(after.vertex_manifold);
  EXPECT_EQ(after.components, 2);
  EXPECT_EQ(r.V, two.V);
}

TEST(Repair, WeldLeavesZeroLengthEdgesAlone) {
  // A fan whose interior vertex has a coincident twin connected to it by an edge.
  PolyMesh p;
  p.V.resize(5, 3);
  p.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0;
  p.face_index = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  p.face_start = {0, 3, 6, 9};
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  EXPECT_EQ(log.welded_vertices, 0) << "welding 0 and 4 would give a face using a vertex twice";
  EXPECT_EQ(log.unwelded_duplicates, 1);
  EXPECT_EQ(r.face_index, p.face_index);
}

TEST(Repair, TriangulatesPolygons) {
  PolyMesh cube;
  cube.V.resize(8, 3);
  cube.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  cube.face_index = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};
  cube.face_start = {0, 4, 8, 12, 16, 20, 24};
  ASSERT_EQ(orb::make_report(cube).non_triangle_faces, 6);
  RepairLog log;
  const PolyMesh r = orb::repair(cube, {}, &log);
  EXPECT_EQ(log.triangulated_faces, 6);
  EXPECT_EQ(log.added_triangles, 12);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "triangulated 6 polygons into 12 triangles");
  const orb::MeshReport rep = orb::make_report(r);
  EXPECT_TRUE(rep.clean()) << rep.text();
  EXPECT_EQ(rep.surface, orb::SurfaceType::Sphere);
  EXPECT_EQ(rep.faces, 12);
  EXPECT_NO_THROW(orb::to_trimesh(r));
  // Not asked: polygons stay.
  const PolyMesh k = orb::repair(cube, only(true, true, false, true, false));
  EXPECT_EQ(k.num_faces(), 6);
}

TEST(Repair, TriangulationAvoidsDiagonalsAlongExistingEdges) {
  // A quad (0,1,2,3) and a triangle (0,2,4) on the quad's diagonal 0-2: the fan from corner 0
  // would put a third face on edge 0-2; the fan from corner 1 (diagonal 1-3) does not.
  PolyMesh p;
  p.V.resize(6, 3);
  p.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0.5, 0.5, -1, 0.3;
  p.face_index = {0, 1, 2, 3, 0, 2, 4};
  p.face_start = {0, 4, 7};
  ASSERT_TRUE(orb::make_report(p).edge_manifold);
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  const orb::MeshReport rep = orb::make_report(r);
  EXPECT_TRUE(rep.edge_manifold) << "the split must not reuse edge 0-2: " << rep.text();
  EXPECT_EQ(rep.faces, 3);
  // Both diagonals are edges already (triangles 0,2,4 and 1,3,5): the log says so.
  PolyMesh q = p;
  q.face_index = {0, 1, 2, 3, 0, 2, 4, 1, 3, 5};
  q.face_start = {0, 4, 7, 10};
  RepairLog log2;
  orb::repair(q, {}, &log2);
  ASSERT_EQ(log2.actions.size(), 2u);
  EXPECT_CONTAINS(log2.actions[1], "1 polygon could only be split along an existing edge (first: face 0)");
}

TEST(Repair, TriangulationPrefersNonDegenerateTriangles) {
  // A quad with three collinear corners 0,1,2 (a triangle with a midpoint on one side): the fan
  // from corner 0 gives a flat triangle (0,1,2); from corner 1 it does not.
  PolyMesh p;
  p.V.resize(4, 3);
  p.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0;
  p.face_index = {0, 1, 2, 3};
  p.face_start = {0, 4};
  const PolyMesh r = orb::repair(p);
  const orb::MeshReport rep = orb::make_report(r);
  EXPECT_EQ(rep.degenerate_faces, 0) << rep.text();
  EXPECT_TRUE(rep.clean()) << rep.text();
}

TEST(Repair, OrientsAMisorientedMeshKeepingTheMajority) {
  const orb::TriMesh ico = orb::make_icosphere(2);
  PolyMesh p = poly(ico);
  int flipped = 0;
  for (int f = 0; f < p.num_faces(); f += 7) {
    std::swap(p.face_index[static_cast<size_t>(3 * f + 1)], p.face_index[static_cast<size_t>(3 * f + 2)]);
    ++flipped;
  }
  const orb::MeshReport before = orb::make_report(p);
  ASSERT_FALSE(before.oriented);
  ASSERT_TRUE(before.orientable);
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  EXPECT_EQ(log.flipped_faces, flipped);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "flipped " + std::to_string(flipped) + " faces to orient 1 face patch consistently");
  const orb::MeshReport after = orb::make_report(r);
  EXPECT_TRUE(after.oriented);
  EXPECT_TRUE(after.clean()) << after.text();
  // Majority kept: every face has its original orientation again (same cyclic order).
  for (int f = 0; f < ico.num_faces(); ++f) {
    const int* g = r.face_index.data() + 3 * f;
    bool same = false;
    for (int k = 0; k < 3; ++k)
      same = same || (g[0] == ico.F(f, k) && g[1] == ico.F(f, (k + 1) % 3) && g[2] == ico.F(f, (k + 2) % 3));
    EXPECT_TRUE(same) << "face " << f;
  }
  // Not asked: left as is.
  const PolyMesh k = orb::repair(p, only(true, true, true, false, false));
  EXPECT_EQ(k.face_index, p.face_index);
}

TEST(Repair, OrientsEachComponentAndPolygonsToo) {
  PolyMesh cube;
  cube.V.resize(8, 3);
  cube.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  cube.face_index = {0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};  // first face reversed
  cube.face_start = {0, 4, 8, 12, 16, 20, 24};
  const PolyMesh two = join(cube, translated(poly(orb::make_icosphere(1)), 5.0));
  RepairLog log;
  const PolyMesh r = orb::repair(two, only(false, false, false, true, false), &log);
  EXPECT_EQ(log.flipped_faces, 1);
  EXPECT_TRUE(orb::make_report(r).oriented);
  EXPECT_EQ(r.num_faces(), two.num_faces());
}

TEST(Repair, NonOrientableSurfacesAreLeftAsTheyAre) {
  const PolyMesh m = poly(orb::make_moebius(12, 3));
  ASSERT_FALSE(orb::make_report(m).orientable);
  RepairLog log;
  const PolyMesh r = orb::repair(m, {}, &log);
  EXPECT_EQ(log.flipped_faces, 0);
  EXPECT_EQ(log.non_orientable_patches, 1);
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "left the orientation of 1 non-orientable face patch (" +
                                std::to_string(m.num_faces()) + " faces) as it was");
  EXPECT_EQ(r.face_index, m.face_index);
  EXPECT_TRUE(orb::make_report(r).clean());
}

TEST(Repair, KeepsTheLargestComponentOnlyWhenAsked) {
  const PolyMesh big = poly(orb::make_icosphere(2)), small = poly(orb::make_icosphere(1)), disk = poly(orb::make_disk(2));
  const PolyMesh three = join(join(translated(small, -4), big), translated(disk, 4));
  ASSERT_EQ(orb::make_report(three).components, 3);
  RepairLog log;
  const PolyMesh kept = orb::repair(three, {}, &log);
  EXPECT_EQ(orb::make_report(kept).components, 3) << "not asked: the topology stays";
  EXPECT_TRUE(log.actions.empty());
  RepairOptions o;
  o.largest_component = true;
  const PolyMesh r = orb::repair(three, o, &log);
  EXPECT_EQ(log.dropped_components, 2);
  EXPECT_EQ(log.dropped_faces, small.num_faces() + disk.num_faces());
  EXPECT_EQ(log.dropped_component_vertices, small.V.rows() + disk.V.rows());
  ASSERT_EQ(log.actions.size(), 1u);
  EXPECT_EQ(log.actions[0], "kept the largest of 3 components (" + std::to_string(big.num_faces()) + " of " +
                                std::to_string(three.num_faces()) + " faces): dropped " +
                                std::to_string(small.num_faces() + disk.num_faces()) + " faces and " +
                                std::to_string(small.V.rows() + disk.V.rows()) + " vertices");
  EXPECT_EQ(r.V, big.V);
  EXPECT_EQ(r.face_index, big.face_index);
  for (int v = 0; v < three.V.rows(); ++v) {
    const bool in_big = v >= small.V.rows() && v < small.V.rows() + big.V.rows();
    EXPECT_EQ(log.vertex_map[static_cast<size_t>(v)], in_big ? v - static_cast<int>(small.V.rows()) : -1) << v;
  }
  EXPECT_TRUE(orb::make_report(r).clean());
  // Ties: the component holding the lowest face index.
  const PolyMesh twins = join(small, translated(small, 3));
  const PolyMesh t = orb::repair(twins, o);
  EXPECT_EQ(t.V, small.V);
}

TEST(Repair, TriMeshOverload) {
  const orb::TriMesh ico = orb::make_icosphere(1);
  orb::TriMesh m = ico;
  m.V.conservativeResize(m.num_vertices() + 1, 3);
  m.V.row(m.num_vertices() - 1) << 3, 3, 3;
  std::swap(m.F(0, 1), m.F(0, 2));
  RepairLog log;
  const orb::TriMesh r = orb::repair(m, {}, &log);
  EXPECT_EQ(log.dropped_unreferenced, 1);
  EXPECT_EQ(log.flipped_faces, 1);
  EXPECT_EQ(r.V, ico.V);
  EXPECT_EQ(r.F, ico.F);
  EXPECT_TRUE(orb::make_report(r).clean());
}

TEST(Repair, NonFiniteAndDegenerateAreNotTouched) {
  PolyMesh p = poly(orb::make_icosphere(1));
  p.V(3, 0) = std::nan("");
  p.V.row(p.face_index[1]) = p.V.row(p.face_index[0]);  // face 0 and its neighbours collapse
  const orb::MeshReport before = orb::make_report(p);
  ASSERT_GT(before.degenerate_faces, 0);
  RepairLog log;
  const PolyMesh r = orb::repair(p, {}, &log);
  const orb::MeshReport rep = orb::make_report(r);
  EXPECT_EQ(rep.nonfinite_vertices, 1) << "NaN is never welded or dropped";
  EXPECT_EQ(rep.degenerate_faces, before.degenerate_faces) << "welding the collapsed edge would be unsafe";
  EXPECT_EQ(log.welded_vertices, 0);
  EXPECT_EQ(log.unwelded_duplicates, 1);
  EXPECT_EQ(r.num_faces(), p.num_faces());
  EXPECT_FALSE(rep.clean());
}

// ------------------------------------------------------------------------- shared BAD meshes

namespace {
struct SharedCase {
  std::string file;
  bool largest;
  bool expect_clean;
};
}  // namespace

TEST(RepairShared, BadMeshesThatRepairCanFix) {
  if (!orb::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (const auto& row : orb::test::manifest()) rows[row.at("file")] = row;
  const std::vector<SharedCase> cases = {
      {"stanford-bunny.obj", false, true},  // 1113 unreferenced vertices
      {"fish_quad.obj", false, true},       // all quads
      {"moebius.obj", false, true},         // quads; non-orientable stays
      {"suzanne.obj", true, true},          // quads, 3 components: the head is kept
      {"suzanne.obj", false, false},        // 3 components stay without the option
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file + (c.largest ? " --keep-largest-component" : ""));
    ASSERT_TRUE(rows.count(c.file)) << "not in MANIFEST.tsv";
    const auto& row = rows.at(c.file);
    ASSERT_EQ(row.at("note").rfind("BAD", 0), 0u);
    const PolyMesh p = orb::read_poly_mesh(orb::test::shared_dir() + "/meshes/" + c.file);
    ASSERT_FALSE(orb::make_report(p).clean());
    RepairOptions o;
    o.largest_component = c.largest;
    RepairLog log;
    const PolyMesh r = orb::repair(p, o, &log);
    const orb::MeshReport rep = orb::make_report(r);
    EXPECT_EQ(rep.clean(), c.expect_clean) << rep.text() << log.text();
    EXPECT_FALSE(log.actions.empty());
    // The counts match the manifest's independent statistics.
    EXPECT_EQ(log.dropped_unreferenced, std::stoi(row.at("unref_vertices")));
    if (!c.largest) {
      EXPECT_EQ(log.triangulated_faces, std::stoi(row.at("non_tri_faces")));
    }
    EXPECT_EQ(log.welded_vertices + log.unwelded_duplicates, std::stoi(row.at("dup_vertices")));
    if (c.largest) {
      EXPECT_EQ(log.dropped_components + 1, std::stoi(row.at("components")));
      EXPECT_EQ(rep.components, 1);
    }
    if (rep.clean()) {
      EXPECT_NO_THROW(orb::to_trimesh(r));
    }
  }
}

TEST(RepairShared, TeapotWeldsItsSeamsButStaysPinched) {
  // The Utah teapot's patches are separate vertex sets along their seams (403 duplicates). The
  // weld joins them; one point where three patches touch stays non-manifold whatever is welded
  // there, so those copies are kept apart and the report still names the pinch.
  if (!orb::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (const auto& row : orb::test::manifest()) rows[row.at("file")] = row;
  ASSERT_TRUE(rows.count("teapot.obj"));
  const PolyMesh p = orb::read_poly_mesh(orb::test::shared_dir() + "/meshes/teapot.obj");
  const orb::MeshReport before = orb::make_report(p);
  RepairLog log;
  RepairOptions o;
  o.largest_component = true;
  const PolyMesh r = orb::repair(p, o, &log);
  const orb::MeshReport after = orb::make_report(r);
  EXPECT_EQ(log.welded_vertices + log.unwelded_duplicates, std::stoi(rows.at("teapot.obj").at("dup_vertices")));
  EXPECT_GT(log.welded_vertices, 390);
  EXPECT_EQ(after.components, 1);
  EXPECT_TRUE(after.edge_manifold);
  EXPECT_LT(after.nonmanifold_vertices, before.nonmanifold_vertices);
  EXPECT_EQ(after.degenerate_faces + after.duplicate_faces + after.unreferenced_vertices, 0);
  EXPECT_EQ(after.clean(), after.nonmanifold_vertices == 0);
  EXPECT_EQ(geometry(r).size(), static_cast<size_t>(r.num_faces()));
}

TEST(Repair, RandomSoupsNeverCrashAndStayValid) {
  // Small random polygon soups on a coarse grid of positions (many coincident vertices), faces of
  // 0..5 corners with repeated indices, some NaN coordinates: repair never throws on a valid index
  // array, its output is a valid index array over input positions, and only asked-for changes happen.
  std::mt19937 rng(2024);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  for (int iter = 0; iter < 400; ++iter) {
    SCOPED_TRACE(iter);
    PolyMesh p;
    const int nv = 1 + pick(14), nf = pick(14);
    p.V.resize(nv, 3);
    for (int v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) p.V(v, k) = pick(3);
    if (pick(10) == 0) p.V(pick(nv), pick(3)) = std::nan("");
    for (int f = 0; f < nf; ++f) {
      const int n = pick(10) == 0 ? pick(3) : 3 + pick(3);
      for (int k = 0; k < n; ++k) p.face_index.push_back(pick(nv));
      p.face_start.push_back(static_cast<int>(p.face_index.size()));
    }
    for (bool largest : {false, true}) {
      RepairOptions o;
      o.largest_component = largest;
      RepairLog log;
      PolyMesh r;
      ASSERT_NO_THROW(r = orb::repair(p, o, &log));
      ASSERT_EQ(r.face_start.front(), 0);
      ASSERT_EQ(static_cast<size_t>(r.face_start.back()), r.face_index.size());
      for (int v : r.face_index) ASSERT_TRUE(v >= 0 && v < r.V.rows());
      ASSERT_NO_THROW(orb::make_report(r));
      // Every output vertex is an input position (NaN rows compare unequal: match them by NaN-ness).
      for (int v = 0; v < r.V.rows(); ++v) {
        bool found = false;
        for (int u = 0; u < nv && !found; ++u)
          found = (r.V.row(v) == p.V.row(u)) || (r.V.row(v).hasNaN() && p.V.row(u).hasNaN());
        ASSERT_TRUE(found) << "vertex " << v;
      }
      // Faces: polygons of n >= 3 corners become n - 2 triangles, the others stay; without
      // largest_component none is lost.
      int expected_faces = 0;
      for (int f = 0; f < p.num_faces(); ++f) expected_faces += p.face_size(f) >= 3 ? p.face_size(f) - 2 : 1;
      if (!largest) {
        EXPECT_EQ(r.num_faces(), expected_faces);
      } else {
        EXPECT_LE(r.num_faces(), expected_faces);
      }
      // Nothing logged as changed: the output is the input.
      if (!log.changed()) {
        ASSERT_EQ(r.V.rows(), p.V.rows());
        EXPECT_EQ(std::memcmp(r.V.data(), p.V.data(), sizeof(double) * static_cast<size_t>(p.V.size())), 0);
        EXPECT_EQ(r.face_index, p.face_index);
        EXPECT_EQ(r.face_start, p.face_start);
      }
    }
  }
}
