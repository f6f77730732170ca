// Numerical hazards, one test each, on small meshes built here: zero-area faces, NaN/Inf
// coordinates, negative cotan weights under every policy, cones next to each other, a residual
// bound nothing can meet, extreme coordinate scales, and the factor-size prediction.
#include <gtest/gtest.h>
#include "test_support.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/report.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

using namespace orb;

namespace {

#define EXPECT_CONTAINS(haystack, needle)                                                            \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                                  \
      << "text: \"" << (haystack) << "\"\n does not contain: \"" << (needle) << "\""

using test::message_of;

/// A mesh with one vertex moved (see push_towards_opposite_side).
struct Needle {
  TriMesh mesh;
  int face = -1, moved = -1;
};

/// Moves corner 2 of face f to t * (midpoint of the opposite side) + (1-t) * itself: t = 1 puts
/// it on the side (zero area), t close to 1 gives an angle close to 180 degrees (negative cotan).
Needle push_towards_opposite_side(const TriMesh& m, int f, double t) {
  Needle n{m, f, m.F(f, 2)};
  const Eigen::RowVector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  n.mesh.V.row(n.moved) = t * (0.5 * (a + b)) + (1 - t) * c;
  return n;
}

const WallpaperGroup& p4() { return find_group("442"); }

/// Marks for 442 far from vertex v (the automatic ones, checked).
std::vector<int> marks_away_from(const TriMesh& m, int v) {
  std::vector<int> marks = suggest_marks(m, p4());
  for (int x : marks) EXPECT_NE(x, v) << "test setup: a cone on the modified vertex";
  return marks;
}

}  // namespace

// ---------------------------------------------------------------------------- zero-area faces

TEST(Hazards, NeedleTriangleIsADegenerateFaceNamedByIndex) {
  const TriMesh ico = make_icosphere(2);
  const int f = 37;
  const Needle n = push_towards_opposite_side(ico, f, 1.0);  // three distinct, collinear corners
  const MeshReport r = make_report(n.mesh);
  ASSERT_GE(r.degenerate_faces, 1);
  const std::string msg = message_of<MeshError>([&] { embed(n.mesh, p4(), {0, 1, 2}); });
  EXPECT_CONTAINS(msg, "degenerate face");
  EXPECT_CONTAINS(msg, "first: " + std::to_string(f));
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(Hazards, CollapsedEdgeIsADegenerateFaceNamedByIndex) {
  TriMesh m = make_icosphere(2);
  const int f = 11;
  m.V.row(m.F(f, 1)) = m.V.row(m.F(f, 0));  // faces f and its neighbour across the edge collapse
  const MeshReport r = make_report(m);
  ASSERT_EQ(r.degenerate_faces, 2);
  const std::string msg = message_of<MeshError>([&] { embed(m, p4(), {50, 100, 150}); });
  EXPECT_CONTAINS(msg, "2 degenerate faces");
  EXPECT_CONTAINS(msg, std::to_string(f));
  // Even with the report bypassed the weights refuse it, naming the face (not a silent NaN).
  const EdgeTopology topo(m);
  const std::string w = message_of<MeshError>([&] { compute_face_weights(m, topo, WeightType::Cotan); });
  EXPECT_CONTAINS(w, "not finite");
  EXPECT_CONTAINS(w, "face ");
  const std::string mv = message_of<MeshError>([&] { compute_face_weights(m, topo, WeightType::MeanValue); });
  EXPECT_CONTAINS(mv, "not finite");
}

TEST(Hazards, FaceWithARepeatedVertexIsDegenerate) {
  TriMesh m = make_icosphere(1);
  m.F(5, 2) = m.F(5, 0);
  const std::string msg = message_of<Error>([&] { embed(m, p4(), {0, 1, 2}); });
  EXPECT_FALSE(msg.empty());
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

// --------------------------------------------------------------------------- NaN / Inf coordinates

TEST(Hazards, NonFiniteCoordinatesAreNamed) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(bad);
    TriMesh m = make_icosphere(2);
    m.V(17, 1) = bad;
    const std::string msg = message_of<MeshError>([&] { embed(m, p4(), {0, 1, 2}); });
    EXPECT_CONTAINS(msg, "NaN/Inf");
    EXPECT_CONTAINS(msg, "first: 17");
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    // The automatic marks do not run on it either.
    EXPECT_THROW(check_topology(m, p4()), MeshError);
  }
}

// ------------------------------------------------------------------------- negative cotan weights

namespace {
/// An icosphere with one vertex pushed almost onto the opposite side of one of its faces: that
/// face gets an angle close to 180 degrees and the opposite edge a negative cotan weight.
struct ObtuseCase {
  TriMesh mesh;
  std::vector<int> marks;
};
ObtuseCase obtuse_sphere(double t) {
  const TriMesh ico = make_icosphere(3, 0.0, 1);
  const Needle n = push_towards_opposite_side(ico, 200, t);
  ObtuseCase c{n.mesh, {}};
  c.marks = marks_away_from(c.mesh, n.moved);
  return c;
}
}  // namespace

TEST(Hazards, NegativeCotanWeightsAreKeptByDefaultAndEveryPositivePolicyIsBijective) {
  const ObtuseCase c = obtuse_sphere(0.97);
  ASSERT_TRUE(make_report(c.mesh).clean());
  EmbedOptions o;
  // The README table's choice: keep, re-solved with positive weights if anything flips.
  ASSERT_EQ(o.negative_weights, NegativeWeightPolicy::Keep);
  ASSERT_TRUE(o.flip_fallback);
  const EmbedResult r = embed(c.mesh, p4(), c.marks, o);
  EXPECT_GT(r.weight_stats.negative_edges, 0);
  EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_EQ(r.weight_fallback.empty(), r.weight_stats.policy == NegativeWeightPolicy::Keep);
  // Every positive policy gives a bijective map here too.
  for (NegativeWeightPolicy p : all_negative_policies()) {
    if (can_flip(p) || p == NegativeWeightPolicy::Clamp) continue;
    o.negative_weights = p;
    const EmbedResult q = embed(c.mesh, p4(), c.marks, o);
    EXPECT_EQ(q.status, EmbedStatus::Ok) << to_string(p) << ": " << q.message;
    EXPECT_EQ(q.flipped_faces, 0) << to_string(p);
    EXPECT_TRUE(q.weight_fallback.empty()) << to_string(p);
    EXPECT_EQ(q.weight_stats.policy, p);
  }
}

// A policy that can flip re-solves with positive weights when the check finds a flip, and says so.
TEST(Hazards, KeptWeightsThatFlipFallBackToPositiveWeights) {
  TriMesh stretched = make_icosphere(3);
  stretched.V.col(0) *= 20.0;
  const std::vector<int> marks = suggest_marks(stretched, p4());
  EmbedOptions raw;
  raw.flip_fallback = false;
  const EmbedResult kept = embed(stretched, p4(), marks, raw);
  ASSERT_GT(kept.flipped_faces, 0) << "the case must flip with kept weights";
  EXPECT_TRUE(kept.weight_fallback.empty());
  const EmbedResult r = embed(stretched, p4(), marks);
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
  EXPECT_EQ(r.weight_stats.policy, kFlipFreePolicy);
  EXPECT_TRUE(r.weight_stats.fell_back_to_mvc);
  EXPECT_CONTAINS(r.weight_fallback, std::to_string(kept.flipped_faces) + " flipped faces");
  // The fall-back is the kFlipFreePolicy solve itself.
  EmbedOptions mvc;
  mvc.negative_weights = kFlipFreePolicy;
  const EmbedResult direct = embed(stretched, p4(), marks, mvc);
  ASSERT_EQ(direct.uv.rows(), r.uv.rows());
  EXPECT_LT((direct.uv - r.uv).cwiseAbs().maxCoeff(), 1e-12);
  // Later solves of the same solver keep the fall-back.
  OrbifoldSolver s(stretched, p4(), marks);
  EXPECT_FALSE(s.solve().weight_fallback.empty());
  const EmbedResult again = s.solve_with_shape(2.0 * Eigen::Matrix2d::Identity());
  EXPECT_EQ(again.weight_stats.policy, kFlipFreePolicy);
  EXPECT_FALSE(again.weight_fallback.empty());
}

TEST(Hazards, NegativeCotanWeightsKeptAreReportedWhenTheyFlip) {
  // One obtuse pair (the needle above) and a sphere stretched 20:1 (obtuse triangles everywhere).
  // Whatever the kept weights do, the result says so: usable, or not Ok naming the negative weights.
  TriMesh stretched = make_icosphere(3);
  stretched.V.col(0) *= 20.0;
  struct KeepCase {
    const char* name;
    TriMesh mesh;
    bool must_flip;
  };
  const std::vector<KeepCase> cases = {{"needle", obtuse_sphere(0.999).mesh, false}, {"stretched", stretched, true}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(make_report(c.mesh).clean());
    EmbedOptions o;
    o.negative_weights = NegativeWeightPolicy::Keep;
    o.flip_fallback = false;  // the kept weights' own result
    const std::vector<int> marks = suggest_marks(c.mesh, p4());
    EmbedResult r;
    try {
      r = embed(c.mesh, p4(), marks, o);
    } catch (const SolverError& e) {
      // Negative weights may make the system indefinite: a solver error naming it is sane too.
      EXPECT_CONTAINS(e.what(), "positive definite");
      EXPECT_FALSE(c.must_flip) << e.what();
      continue;
    }
    EXPECT_GT(r.weight_stats.negative_edges, 0);
    EXPECT_EQ(r.weight_stats.clamped_edges, 0) << "keep must not clamp";
    EXPECT_FALSE(r.weight_stats.fell_back_to_mvc);
    if (c.must_flip) {
      EXPECT_GT(r.flipped_faces, 0);
    }
    if (r.flipped_faces + r.degenerate_faces > 0) {
      EXPECT_EQ(r.status, EmbedStatus::FlippedFaces);
      EXPECT_CONTAINS(r.message, "negative cotan weights were kept");
    } else {
      EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
    }
    // The same mesh with the default policy is bijective.
    const EmbedResult dflt = embed(c.mesh, p4(), marks);
    EXPECT_EQ(dflt.status, EmbedStatus::Ok) << dflt.message;
    EXPECT_EQ(dflt.flipped_faces, 0);
    EXPECT_EQ(dflt.weight_stats.negative_edges, r.weight_stats.negative_edges);
  }
}

TEST(Hazards, NegativeCotanWeightsCanFallBackToMeanValue) {
  const ObtuseCase c = obtuse_sphere(0.999);
  EmbedOptions o;
  o.negative_weights = NegativeWeightPolicy::MeanValueFallback;
  const EmbedResult r = embed(c.mesh, p4(), c.marks, o);
  EXPECT_GT(r.weight_stats.negative_edges, 0);
  EXPECT_TRUE(r.weight_stats.fell_back_to_mvc);
  EXPECT_EQ(r.weight_stats.clamped_edges, 0);
  EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;  // mean-value weights are positive
  // A mesh without obtuse pairs never falls back.
  const EmbedResult plain = embed(make_icosphere(3), p4(), suggest_marks(make_icosphere(3), p4()), o);
  EXPECT_EQ(plain.weight_stats.negative_edges, 0);
  EXPECT_FALSE(plain.weight_stats.fell_back_to_mvc);
}

TEST(Hazards, NegativeWeightsOnADiskUnderEveryPolicy) {
  // The same hazard on a disk (mirror group *442): an interior vertex pushed towards an edge.
  const TriMesh d = make_disk(8);
  int f = -1;
  for (int g = 0; g < d.num_faces() && f < 0; ++g) {
    bool interior = true;
    for (int k = 0; k < 3; ++k) interior = interior && d.V.row(d.F(g, k)).norm() < 0.6;
    if (interior && d.V.row(d.F(g, 2)).norm() > 0.2) f = g;
  }
  ASSERT_GE(f, 0);
  const Needle n = push_towards_opposite_side(d, f, 0.995);
  const WallpaperGroup& g = find_group("*442");
  const std::vector<int> marks = suggest_marks(n.mesh, g);
  for (NegativeWeightPolicy p : all_negative_policies()) {
    SCOPED_TRACE(to_string(p));
    EmbedOptions o;
    o.negative_weights = p;
    o.flip_fallback = false;  // each policy's own result
    EmbedResult r;
    try {
      r = embed(n.mesh, g, marks, o);
    } catch (const SolverError& e) {
      EXPECT_EQ(p, NegativeWeightPolicy::Keep) << e.what();
      continue;
    }
    EXPECT_GT(r.weight_stats.negative_edges, 0);
    switch (p) {
      case NegativeWeightPolicy::Keep:
      case NegativeWeightPolicy::MeanValueFallback: EXPECT_EQ(r.weight_stats.clamped_edges, 0); break;
      case NegativeWeightPolicy::Clamp:
      case NegativeWeightPolicy::Floor: EXPECT_EQ(r.weight_stats.clamped_edges, r.weight_stats.negative_edges); break;
      // Entries of the cut mesh's Laplacian: negative glued edges and negative single sides.
      case NegativeWeightPolicy::Authors: EXPECT_GE(r.weight_stats.clamped_edges, r.weight_stats.negative_edges); break;
    }
    EXPECT_EQ(r.weight_stats.fell_back_to_mvc, p == NegativeWeightPolicy::MeanValueFallback);
    if (p != NegativeWeightPolicy::Keep) {
      EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
    }
    if (!r.usable()) {
      EXPECT_FALSE(r.message.empty());
    }
  }
}

// -------------------------------------------------------------------------- cones next to each other

TEST(Hazards, ConesOnAnEdgeOrOneFaceGiveAUsableMapOrANamedError) {
  // Sphere groups: the cones are the corners of one face, or two ends of one edge.
  const TriMesh s3 = make_icosphere(3, 0.1, 3);
  const int f = 100;
  const int a = s3.F(f, 0), b = s3.F(f, 1), c = s3.F(f, 2), e = s3.F(f + 1, 0);
  // Disk groups: corners at consecutive boundary vertices, cones at adjacent interior vertices.
  const TriMesh d = make_disk(6);
  const int n = d.num_vertices();  // the last ring is the boundary
  struct ConeCase {
    const TriMesh* mesh;
    const char* group;
    std::vector<int> marks;
  };
  const std::vector<ConeCase> cases = {{&s3, "442", {a, b, c}},
                                       {&s3, "442", {b, c, a}},
                                       {&s3, "442", {a, b, 0 == a || 0 == b ? 5 : 0}},
                                       {&s3, "333", {a, b, c}},
                                       {&s3, "632", {c, a, b}},
                                       {&s3, "2222", {a, b, c, e == a || e == b || e == c ? 7 : e}},
                                       {&d, "*442", {n - 1, n - 2, n - 3}},
                                       {&d, "*2222", {n - 1, n - 2, n - 3, n - 4}},
                                       {&d, "22*", {0, 1}},
                                       {&d, "2*22", {0, n - 1, n - 2}}};
  for (const auto& cc : cases) {
    const std::vector<int>& marks = cc.marks;
    const TriMesh& m = *cc.mesh;
    const WallpaperGroup& g = find_group(cc.group);
    std::string ids;
    for (int x : marks) ids += std::to_string(x) + " ";
    SCOPED_TRACE(std::string(cc.group) + " marks " + ids);
    try {
      const EmbedResult r = embed(m, g, marks);
      // A usable result satisfies the pins; an unusable one says why.
      EXPECT_TRUE(r.uv.allFinite());
      if (r.usable()) {
        EXPECT_LT(r.residuals.fixed, 1e-9);
        EXPECT_EQ(r.flipped_faces, 0);
      } else {
        EXPECT_FALSE(r.message.empty());
      }
    } catch (const InputError& err) {
      const std::string msg = err.what();
      bool names_a_cone = false;
      for (int x : marks) names_a_cone = names_a_cone || msg.find(std::to_string(x)) != std::string::npos;
      EXPECT_TRUE(names_a_cone) << msg;
    } catch (const MeshError& err) {
      ADD_FAILURE() << "a clean mesh was rejected: " << err.what();
    }
  }
}

// ------------------------------------------------------------------------------ residual bound

TEST(Hazards, UnreachableResidualBoundIsAStatusNotAnException) {
  const TriMesh m = make_icosphere(3, 0.1, 5);
  EmbedOptions o;
  o.max_residual = 1e-300;
  std::string why;
  ASSERT_TRUE(o.valid(&why)) << why;
  EmbedResult r;
  ASSERT_NO_THROW(r = embed(m, p4(), suggest_marks(m, p4()), o));
  EXPECT_EQ(r.status, EmbedStatus::InaccurateSolve);
  EXPECT_FALSE(r.usable());
  EXPECT_CONTAINS(r.message, "residual");
  EXPECT_TRUE(r.uv.allFinite()) << "the (accurate) solution is still returned";
  // Non-positive or non-finite bounds are option errors.
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EmbedOptions q;
    q.max_residual = bad;
    EXPECT_FALSE(q.valid(&why)) << bad;
    EXPECT_THROW(embed(m, p4(), suggest_marks(m, p4()), q), InputError) << bad;
  }
}

// ------------------------------------------------------------------------------ coordinate scale

namespace {
void expect_scale_invariant(const std::vector<double>& scales) {
  const TriMesh base = make_icosphere(3, 0.1, 9);
  const std::vector<int> marks = suggest_marks(base, p4());
  const EmbedResult ref = embed(base, p4(), marks);
  ASSERT_TRUE(ref.usable()) << ref.message;
  for (double s : scales) {
    SCOPED_TRACE(s);
    TriMesh m = base;
    m.V *= s;
    try {
      const EmbedResult r = embed(m, p4(), marks);
      EXPECT_TRUE(r.usable()) << r.message;
      EXPECT_LT((r.uv - ref.uv).cwiseAbs().maxCoeff(), 1e-8);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
}
}  // namespace

TEST(Hazards, EmbeddingIsScaleInvariantOverAWideRange) { expect_scale_invariant({1e-60, 1e-20, 1e20, 1e60}); }

// Extreme units: cross products of such edges would underflow or overflow; the solver works in
// normalized coordinates, so the embedding is the same.
TEST(Hazards, EmbeddingIsScaleInvariantAtExtremeScales) { expect_scale_invariant({1e-100, 1e100, 1e-150, 1e150}); }

// ---------------------------------------------------------------------------- factor size

TEST(Hazards, FactorSizeIsPredictedAfterAnalysis) {
  // A glued-Laplacian-like SPD matrix: the cotan Laplacian of a sphere plus a small shift.
  const TriMesh m = make_icosphere(4);
  const int n = m.num_vertices();
  std::vector<Eigen::Triplet<double>> t;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      t.emplace_back(a, b, -1.0);
      t.emplace_back(b, a, -1.0);
      t.emplace_back(a, a, 1.0);
      t.emplace_back(b, b, 1.0);
    }
  for (int v = 0; v < n; ++v) t.emplace_back(v, v, 1e-3);
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  const double lower_nnz = 0.5 * (static_cast<double>(A.nonZeros()) + n);
  for (LinearSolver kind : all_linear_solvers()) {
    SCOPED_TRACE(to_string(kind));
    SparseSolve s(kind, true, 1e-10);
    EXPECT_EQ(s.predicted_factor_bytes(), 0.0) << "nothing is known before analyze()";
    s.analyze(A);
    const double b = s.predicted_factor_bytes();
    EXPECT_TRUE(std::isfinite(b));
    // At least the lower triangle's values; at most a dense factor.
    EXPECT_GE(b, lower_nnz * sizeof(double));
    EXPECT_LE(b, static_cast<double>(n) * n * sizeof(double) + 64.0 * n);
    s.factorize(A);
    EXPECT_EQ(s.predicted_factor_bytes(), b) << "factorize() does not change the prediction";
    const Eigen::VectorXd x = s.solve(Eigen::VectorXd::Ones(n));
    EXPECT_LT((A * x - Eigen::VectorXd::Ones(n)).norm(), 1e-6 * std::sqrt(static_cast<double>(n)));
  }
  // CHOLMOD's prediction grows with the problem like its fill, not like n^2.
  const TriMesh big = make_icosphere(6);
  const int nb = big.num_vertices();
  std::vector<Eigen::Triplet<double>> tb;
  for (int f = 0; f < big.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = big.F(f, k), c = big.F(f, (k + 1) % 3);
      tb.emplace_back(a, c, -1.0);
      tb.emplace_back(c, a, -1.0);
      tb.emplace_back(a, a, 1.0);
      tb.emplace_back(c, c, 1.0);
    }
  for (int v = 0; v < nb; ++v) tb.emplace_back(v, v, 1e-3);
  SpMat B(nb, nb);
  B.setFromTriplets(tb.begin(), tb.end());
  SparseSolve small_s(LinearSolver::Cholmod), big_s(LinearSolver::Cholmod);
  small_s.analyze(A);
  big_s.analyze(B);
  const double ratio = big_s.predicted_factor_bytes() / small_s.predicted_factor_bytes();
  const double nratio = static_cast<double>(nb) / n;
  EXPECT_GT(ratio, nratio * 0.5);
  EXPECT_LT(ratio, nratio * nratio * 0.25) << "far below dense growth";
}
