// Bad input gets one clear error naming what was found.
#include <gtest/gtest.h>
#include "test_support.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

using namespace orb;

namespace {

using test::message_of;

void expect_contains(const std::string& msg, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
}

TEST(BadInput, WrongTopologyNamesBothTopologies) {
  const TriMesh torus = make_torus(16, 8);
  expect_contains(message_of<MeshError>([&] { embed(torus, find_group("442"), {0, 5, 9}); }), {"442", "sphere", "torus"});
  const TriMesh disk = make_disk(6);
  expect_contains(message_of<MeshError>([&] { embed(disk, find_group("o"), {}); }), {"torus", "disk"});
  const TriMesh sphere = make_icosphere(2);
  expect_contains(message_of<MeshError>([&] { embed(sphere, find_group("*x"), {}); }), {"mobius", "sphere"});
  const TriMesh klein = make_klein_bottle(12, 8);
  expect_contains(message_of<MeshError>([&] { embed(klein, find_group("o"), {}); }), {"torus", "klein"});
}

TEST(BadInput, MarkListsAreChecked) {
  const TriMesh s = make_icosphere(2);
  const WallpaperGroup& g = find_group("442");
  expect_contains(message_of<InputError>([&] { embed(s, g, {1, 2}); }), {"needs 3", "got 2"});
  expect_contains(message_of<InputError>([&] { embed(s, g, {1, 2, 3, 4}); }), {"needs 3", "got 4"});
  expect_contains(message_of<InputError>([&] { embed(s, g, {1, 2, 1}); }), {"vertex 1", "twice"});
  expect_contains(message_of<InputError>([&] { embed(s, g, {1, 2, 100000}); }), {"100000", "out of range", "162"});
  expect_contains(message_of<InputError>([&] { embed(s, g, {-1, 2, 3}); }), {"-1", "out of range"});
  const TriMesh d = make_disk(6);
  // Vertex ids of the disk generator: the last ring is the boundary.
  const int boundary_vertex = d.num_vertices() - 1, interior = 0;
  expect_contains(message_of<InputError>([&] { embed(d, find_group("22*"), {boundary_vertex, interior}); }),
                  {"cone", "boundary"});
  expect_contains(message_of<InputError>([&] { embed(d, find_group("*442"), {interior, boundary_vertex, boundary_vertex - 5}); }),
                  {"corner", "interior"});
}

TEST(BadInput, NonManifoldAndMultiComponentMeshes) {
  TriMesh m = make_icosphere(1);
  // A third face on edge (F(0,0), F(0,1)) with a new vertex: a non-manifold edge.
  const int a = m.F(0, 0), b = m.F(0, 1), n = m.num_vertices();
  m.V.conservativeResize(n + 1, 3);
  m.V.row(n) << 3, 3, 3;
  m.F.conservativeResize(m.num_faces() + 1, 3);
  m.F.row(m.num_faces() - 1) << a, b, n;
  expect_contains(message_of<MeshError>([&] { embed(m, find_group("442"), {1, 2, 3}); }), {"non-manifold"});
  // Two spheres.
  TriMesh s = make_icosphere(1), two;
  two.V.resize(2 * s.num_vertices(), 3);
  two.V << s.V, (s.V.array() + 5.0).matrix();
  two.F.resize(2 * s.num_faces(), 3);
  two.F << s.F, (s.F.array() + s.num_vertices()).matrix();
  expect_contains(message_of<MeshError>([&] { embed(two, find_group("442"), {1, 2, 3}); }), {"2 components"});
}

TEST(BadInput, DegenerateAndNonFiniteGeometry) {
  TriMesh m = make_icosphere(2);
  m.V.row(5) << std::nan(""), 0, 0;
  EXPECT_THROW(embed(m, find_group("442"), {1, 2, 3}), Error);
  TriMesh z = make_icosphere(2);
  z.V.row(z.F(0, 1)) = z.V.row(z.F(0, 0));  // collapses face 0 (and its neighbours) to zero area
  expect_contains(message_of<MeshError>([&] { embed(z, find_group("442"), {100, 120, 140}); }), {"degenerate"});
}

TEST(BadInput, OptionsAreValidated) {
  EmbedOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << "defaults must be valid: " << why;
  o.weights = WeightType::MeanValue;
  o.solver = LinearSolver::Cholmod;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("symmetric"), std::string::npos);
  EXPECT_THROW(embed(make_icosphere(2), find_group("442"), {1, 2, 3}, o), InputError);
  EmbedOptions p;
  p.max_residual = -1;
  EXPECT_FALSE(p.valid(&why));
}

TEST(BadInput, EveryEnumTableRoundTrips) {
  for (WeightType w : all_weight_types()) EXPECT_EQ(weight_type_from_string(to_string(w)), w);
  for (NegativeWeightPolicy p : all_negative_policies()) EXPECT_EQ(negative_policy_from_string(to_string(p)), p);
  for (LinearSolver s : all_linear_solvers()) EXPECT_EQ(linear_solver_from_string(to_string(s)), s);
  for (Ordering o : all_orderings()) EXPECT_EQ(ordering_from_string(to_string(o)), o);
  std::set<std::string> names;
  for (EmbedStatus s : all_embed_statuses()) EXPECT_TRUE(names.insert(to_string(s)).second);
  for (VertexKind k : all_vertex_kinds()) EXPECT_TRUE(names.insert(to_string(k)).second);
  EXPECT_THROW(weight_type_from_string("cotangentz"), InputError);
  EXPECT_THROW(linear_solver_from_string("magic"), InputError);
}

}  // namespace
