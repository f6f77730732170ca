// The solver's public parts (frames, glued assembly, linear-system solver, measurement, shape fix)
// reproduce the solver when put together by hand, for every group; each part checked on its own.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/glued_system.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/embeddings/shape_fix.h"
#include "test_support.h"

using namespace orb;

namespace {

/// The mesh as the solver sees it (centred, unit bounding-box diagonal): the same weights.
TriMesh normalized(TriMesh m) {
  const Eigen::RowVector3d c = m.V.colwise().mean();
  const double d = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  m.V = ((m.V.rowwise() - c) / d).eval();
  return m;
}

TEST(SolverParts, HandAssembledSystemGivesTheSolversMapForEveryGroup) {
  int forms[3] = {0, 0, 0};
  for (const WallpaperGroup& g : builtin_groups()) {
    const TriMesh m0 = test::mesh_of(g.topology, 4);
    const auto marks = suggest_marks(m0, g);
    EmbedOptions eo;
    eo.split_boundary_chords = false;  // keep the vertex set, so the cut below is the solver's
    OrbifoldSolver solver(m0, g, marks, eo);
    const EmbedResult ref = solver.solve_with_shape(Eigen::Matrix2d::Identity());  // no shape fix
    ASSERT_TRUE(ref.usable()) << g.conway << ": " << ref.message;
    const TriMesh m = normalized(m0);
    const EdgeTopology topo(m);
    const OrbifoldCut& oc = solver.cut();
    const FaceWeights W = compute_face_weights(m, topo, eo.weights, eo.negative_weights);
    const std::vector<int> corners = cut_corner_copies(oc.cut, m);
    const ConstraintFrames fr = orbifold_frames(oc, m.num_vertices(), Eigen::Matrix2d::Identity());
    const CopyMaps copies = orbifold_copy_maps(oc, fr, Eigen::Matrix2d::Identity());
    EXPECT_EQ(fr.n, ref.unknowns) << g.conway;
    // Every form the frames allow solves to the same map; the whole form always applies.
    const GluedEquations eq{topo, W, corners};
    const Eigen::VectorXd rhs = assemble_glued_rhs(eq, fr, copies);
    std::vector<LinearSystem::Form> try_forms = {LinearSystem::Form::Whole};
    const LinearSystem::Form chosen = choose_glued_form(fr, copies, true, true);
    if (chosen != LinearSystem::Form::Whole) try_forms.push_back(chosen);
    for (LinearSystem::Form f : try_forms) {
      ++forms[static_cast<int>(f)];
      LinearSystem sys = assemble_glued_matrix(eq, fr, copies, f);
      const LinearSystem kept = sys;
      LinearSystemSolverOptions so;
      so.kind = LinearSolver::Cholmod;
      LinearSystemSolver ls;
      ls.setup(std::move(sys), so);
      const Eigen::VectorXd z = ls.solve(rhs);
      EXPECT_LT((kept.multiply(z) - rhs).norm(), 1e-10 * std::max(1.0, rhs.norm())) << g.conway;
      const RowMat2d uv = reconstruct_copies(fr, copies, z);
      ASSERT_EQ(uv.rows(), ref.uv.rows());
      EXPECT_LT((uv - ref.uv).cwiseAbs().maxCoeff(), 1e-9) << g.conway << " form " << to_string(f);
      // The measurement of the hand-made map gives the solver's residuals.
      const Residuals res = orbifold_residuals(oc, eq, fr, uv, mapped_tile(oc.tile, Eigen::Matrix2d::Identity()),
                                               Eigen::Matrix2d::Identity());
      EXPECT_LT(res.harmonic, 1e-10) << g.conway;
      EXPECT_LT(res.twin, 1e-10) << g.conway;
      EXPECT_LT(res.area, 1e-9) << g.conway;
      // Warm start: the unknowns read back from the positions are z.
      std::vector<Eigen::Vector2d> u(m.num_vertices(), Eigen::Vector2d::Zero());
      for (int v = 0; v < m.num_vertices(); ++v)
        if (oc.reference_copy[v] >= 0) u[v] = uv.row(oc.reference_copy[v]).transpose();
      EXPECT_LT((unknowns_from_positions(fr, u) - z).cwiseAbs().maxCoeff(), 1e-12) << g.conway;
    }
  }
  EXPECT_EQ(forms[0], static_cast<int>(builtin_groups().size()));
  EXPECT_GE(forms[1], 9);  // the diagonal groups split
  EXPECT_EQ(forms[2], 3);  // 333, 442, 632 are rotation groups
}

TEST(SolverParts, FramesPinConesAndKeepMirrorVerticesOnTheirLine) {
  const WallpaperGroup& g = find_group("*442");
  const TriMesh m = test::mesh_of(SurfaceType::Disk, 1);
  const EdgeTopology topo(m);
  const OrbifoldCut oc = make_orbifold_cut(m, topo, g, suggest_marks(m, g));
  const ConstraintFrames fr = orbifold_frames(oc, m.num_vertices(), Eigen::Matrix2d::Identity());
  const CopyMaps cm = orbifold_copy_maps(oc, fr, Eigen::Matrix2d::Identity());
  int sliding = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (oc.kind[v] == VertexKind::Fixed) EXPECT_EQ(fr.k[v], 0);
    if (oc.kind[v] == VertexKind::Free) EXPECT_EQ(fr.k[v], 2);
    if (oc.kind[v] == VertexKind::Sliding) { EXPECT_EQ(fr.k[v], 1); ++sliding; }
  }
  EXPECT_GT(sliding, 0);
  // Any value of a sliding vertex's unknown keeps its copies on their mirror line.
  for (const MirrorSide& ms : oc.mirrors)
    for (int c : ms.vertices) {
      const int v = oc.cut.orig[c];
      if (fr.k[v] != 1) continue;
      const Eigen::Vector2d nrm(-ms.dir.normalized().y(), ms.dir.normalized().x());
      for (double t : {-0.7, 0.0, 1.3}) {
        const Eigen::Vector2d u = cm.B[c].col(0) * t + cm.b[c];
        EXPECT_NEAR(nrm.dot(u - ms.point), 0.0, 1e-12);
      }
    }
  // Fixed copies sit on their tile vertex whatever z is.
  for (int c = 0; c < oc.cut.num_vertices(); ++c)
    if (oc.kind[oc.cut.orig[c]] == VertexKind::Fixed) {
      EXPECT_EQ(cm.B[c].norm(), 0.0);
      EXPECT_LT((cm.b[c] - oc.tile.vertices[oc.tile_vertex[c]].pos).norm(), 1e-15);
    }
}

TEST(SolverParts, PinnedFramesAndIdentityCopies) {
  std::vector<char> pinned = {1, 0, 1};
  RowMat2d pos(3, 2);
  pos << 1, 2, 0, 0, 3, 4;
  const ConstraintFrames fr = pinned_frames(pinned, pos);
  EXPECT_EQ(fr.n, 2);
  EXPECT_EQ(fr.k, (std::vector<int>{0, 2, 0}));
  EXPECT_EQ(fr.axis, (std::vector<int>{0, 1}));
  const CopyMaps cm = identity_copy_maps(fr);
  const RowMat2d uv = reconstruct_copies(fr, cm, Eigen::Vector2d(5, 6));
  EXPECT_EQ(uv.row(0), Eigen::RowVector2d(1, 2));
  EXPECT_EQ(uv.row(1), Eigen::RowVector2d(5, 6));
  EXPECT_EQ(uv.row(2), Eigen::RowVector2d(3, 4));
  EXPECT_THROW(pinned_frames(pinned, RowMat2d::Zero(2, 2)), InputError);
}

TEST(SolverParts, FaceOrientationCountsFlipsAndDegenerateFaces) {
  RowMat2d uv(5, 2);
  uv << 0, 0, 1, 0, 0, 1, 2, 0, 1, 1e-20;
  RowMat3i F(4, 3);
  F << 0, 1, 2,   // CCW, area 0.5
      0, 2, 1,    // CW: flipped
      0, 1, 3,    // collinear: degenerate
      0, 2, 2;    // repeated vertex: degenerate
  const FaceOrientation o = face_orientation(F, uv, 1.0);
  EXPECT_EQ(o.flipped, 1);
  EXPECT_EQ(o.degenerate, 2);
  EXPECT_NEAR(o.total_area, 0.0, 1e-15);
}

TEST(SolverParts, ShapeFixUndoesAKnownAffineMap) {
  // Every face has the same Jacobian M: the affine fix must return L with L M a similarity.
  Eigen::Matrix2d M;
  M << 2.0, 0.7, 0.1, 0.6;
  const std::vector<Eigen::Matrix2d> J(10, M);
  const Eigen::VectorXd area = Eigen::VectorXd::Constant(10, 0.3);
  ShapeFixEnergy e;
  const Eigen::Matrix2d L = lscm_shape_map(J, area, ShapeFix::Affine, &e);
  EXPECT_NEAR(L.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(L(1, 0), 0.0, 1e-15);  // upper triangular, positive diagonal
  EXPECT_GT(L(0, 0), 0);
  EXPECT_GT(L(1, 1), 0);
  EXPECT_NEAR(conformal_distortion(L * M), 1.0, 1e-9);
  EXPECT_NEAR(e.after, 0.0, 1e-12);
  EXPECT_GT(e.before, 0.1);
  // Diagonal: J = diag(2, 0.5) is undone by diag(1/2, 2) (det 1).
  const std::vector<Eigen::Matrix2d> Jd(4, Eigen::Vector2d(2.0, 0.5).asDiagonal());
  const Eigen::Matrix2d Ld = lscm_shape_map(Jd, Eigen::VectorXd::Ones(4), ShapeFix::Diagonal, &e);
  EXPECT_NEAR(Ld(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(Ld(1, 1), 2.0, 1e-12);
  EXPECT_EQ(Ld(0, 1), 0.0);
  EXPECT_NEAR(e.after, 0.0, 1e-12);
  // None: the identity, energies equal.
  EXPECT_EQ(lscm_shape_map(J, area, ShapeFix::None, &e), Eigen::Matrix2d::Identity());
  EXPECT_EQ(e.before, e.after);
}

TEST(SolverParts, ResultJsonAndBriefReportCarryTheRun) {
  const WallpaperGroup& g = find_group("2222");
  const TriMesh m = test::mesh_of(SurfaceType::Sphere, 1);
  EmbedOptions o;
  o.weights = WeightType::Uniform;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), o);
  const nlohmann::json j = r.to_json();
  EXPECT_EQ(j["method"], "orbifold-tutte");
  EXPECT_EQ(j["options"]["weights"], "uniform");
  EXPECT_EQ(j["weights"], "uniform");
  EXPECT_EQ(j["status"], to_string(r.status));
  EXPECT_EQ(j["group"]["conway"], "2222");
  EXPECT_EQ(j["faces"].get<int>(), m.num_faces());
  EXPECT_DOUBLE_EQ(j["residuals"]["harmonic"].get<double>(), r.residuals.harmonic);
  EXPECT_DOUBLE_EQ(j["harmonic_residual"].get<double>(), r.residuals.harmonic);
  EXPECT_TRUE(j["shape_fix"]["applied"].get<bool>());
  EXPECT_EQ(j["timings_s"].size(), 10u);
  const std::string b = r.brief_report();
  EXPECT_NE(b.find("orbifold-tutte 2222 (p2): ok"), std::string::npos) << b;
  EXPECT_NE(b.find(std::to_string(m.num_faces()) + " faces"), std::string::npos) << b;
  // The base record through a base reference: the override runs.
  const ParameterizationResult& base = r;
  EXPECT_EQ(base.to_json(), j);
  EXPECT_EQ(r.uv_faces, r.cut.cut.F);
}

}  // namespace

TEST(SolverParts, SolveOnceIsTheSolveAndThenRefusesToSolveAgain) {
  // embed() = solve_once(): the factorization is freed right after the solve (before the
  // measures), which must not change the map; the solver then refuses further solves. Both the
  // direct path and auto's multigrid (which keeps only what a fall-back needs) are checked.
  for (const WallpaperGroup& g : builtin_groups()) {
    const TriMesh m = test::mesh_of(g.topology, 4);
    const auto marks = suggest_marks(m, g);
    for (int amg_min : {0, 50}) {
      EmbedOptions eo;
      eo.amg_min_unknowns = amg_min;
      const EmbedResult ref = OrbifoldSolver(m, g, marks, eo).solve();
      ASSERT_TRUE(ref.usable()) << g.conway << ": " << ref.message;
      const EmbedResult once = embed(m, g, marks, eo);
      EXPECT_EQ(once.solver, ref.solver) << g.conway;
      ASSERT_EQ(once.uv.rows(), ref.uv.rows()) << g.conway;
      EXPECT_EQ((once.uv - ref.uv).norm(), 0.0) << g.conway << " " << ref.solver;
      EXPECT_EQ(once.distortion, ref.distortion) << g.conway;
      // The cut is handed over to the result, the same cut.
      EXPECT_TRUE(once.cut.cut.F == ref.cut.cut.F && once.uv_faces == ref.uv_faces) << g.conway;
      EXPECT_EQ(once.cut.cut.orig, ref.cut.cut.orig) << g.conway;
      EXPECT_EQ(once.cut.mark_roles, ref.cut.mark_roles) << g.conway;
      OrbifoldSolver s(m, g, marks, eo);
      EXPECT_TRUE(s.solve_once().usable()) << g.conway;
      EXPECT_EQ(s.cut().cut.F.rows(), 0) << g.conway;
      EXPECT_THROW(s.solve_once(), InputError) << g.conway;
      EXPECT_THROW(s.solve(), InputError) << g.conway;
    }
  }
}

TEST(SolverParts, SuggestedMarksAreTheSuggestionAfterTheCheck) {
  // embed(m, g, kSuggestedMarks) chooses the cones inside the solver, after its own topology
  // check, so the mesh is checked once: the same marks and the same map as suggesting them first.
  for (const WallpaperGroup& g : builtin_groups()) {
    if (g.marks().empty()) continue;
    const TriMesh m = test::mesh_of(g.topology, 5);
    const std::vector<int> marks = suggest_marks(m, g);
    const EmbedResult given = embed(m, g, marks);
    const EmbedResult chosen = embed(m, g, kSuggestedMarks);
    ASSERT_TRUE(given.usable()) << g.conway << ": " << given.message;
    EXPECT_EQ(given.marks, marks) << g.conway;
    EXPECT_EQ(chosen.marks, marks) << g.conway;
    ASSERT_EQ(chosen.uv.rows(), given.uv.rows()) << g.conway;
    EXPECT_EQ((chosen.uv - given.uv).norm(), 0.0) << g.conway;
    EXPECT_EQ(chosen.uv_faces, given.uv_faces) << g.conway;
    // The map itself: seam twins under the isometry, cones on their tile points, harmonic, no flips.
    test::expect_orbifold_invariants(m, g, chosen, EmbedOptions{}.weights);
    // The solver object too, and the marks sit where the cut put its cone roles.
    OrbifoldSolver s(m, g, kSuggestedMarks, {});
    for (size_t k = 0; k < marks.size(); ++k)
      EXPECT_EQ(s.cut().role_vertex.at(s.cut().mark_roles[k]), marks[k]) << g.conway << " mark " << k;
  }
  // A mesh of the wrong topology is refused by the check, before any cone is chosen.
  const WallpaperGroup sphere_group = find_group("442");
  try {
    embed(test::mesh_of(SurfaceType::Torus, 1), sphere_group, kSuggestedMarks);
    ADD_FAILURE() << "a torus for 442 was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a sphere"), std::string::npos) << e.what();
  }
}
