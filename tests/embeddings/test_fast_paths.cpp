// Fast paths give the straightforward path's result (to 1e-9), for every group.
#include <gtest/gtest.h>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "test_support.h"

using namespace orb;

namespace {

TriMesh mesh_of(SurfaceType t) { return test::mesh_of(t, 2); }

// What the table says about a group's system (read off its side maps, not its name).
bool every_side_map_diagonal(const WallpaperGroup& g) {  // x and y decouple
  for (const Tile& t : g.tiles)
    for (const TileSide& s : t.sides)
      if (std::abs(s.g.A(0, 1)) > 1e-12 || std::abs(s.g.A(1, 0)) > 1e-12) return false;
  return true;
}
bool every_side_map_plus_minus_identity(const WallpaperGroup& g) {  // x and y systems are equal
  for (const Tile& t : g.tiles)
    for (const TileSide& s : t.sides)
      if ((s.g.A - Eigen::Matrix2d::Identity()).norm() > 1e-12 && (s.g.A + Eigen::Matrix2d::Identity()).norm() > 1e-12)
        return false;
  return true;
}
bool rotations_only_not_diagonal(const WallpaperGroup& g) {  // one complex unknown per vertex
  for (const Tile& t : g.tiles)
    for (const TileSide& s : t.sides)
      if (s.kind != SideKind::Paired || s.g.det() < 0) return false;
  return !every_side_map_diagonal(g);
}

TEST(FastPaths, DecoupledAndAlternativeSolversMatchTheCoupledCholesky) {
  int decoupled = 0, shared_factor = 0, want_decoupled = 0, want_shared = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    want_decoupled += every_side_map_diagonal(g);
    want_shared += every_side_map_diagonal(g) && every_side_map_plus_minus_identity(g);
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    for (WeightType w : {WeightType::Cotan, WeightType::MeanValue}) {
      EmbedOptions ref;
      ref.weights = w;
      ref.decouple = false;
      ref.solver = w == WeightType::Cotan ? LinearSolver::EigenLDLT : LinearSolver::EigenLU;
      const EmbedResult a = embed(m, g, marks, ref);
      EmbedOptions fast;
      fast.weights = w;
      const EmbedResult b = embed(m, g, marks, fast);
      ASSERT_EQ(a.uv.rows(), b.uv.rows());
      EXPECT_LT((a.uv - b.uv).cwiseAbs().maxCoeff(), 1e-9) << g.conway << " " << to_string(w) << " " << b.solver;
      if (b.solver.find("decoupled") != std::string::npos) ++decoupled;
      if (b.solver.find("one factor") != std::string::npos) ++shared_factor;
    }
  }
  // Groups whose side maps are all diagonal decouple (o 2222 ** xx *x *2222 22* 22x 2*22), those
  // with maps +-I only share one factor (o, 2222); both weight types.
  EXPECT_GE(want_decoupled, 1);
  EXPECT_GE(decoupled, 2 * want_decoupled);
  EXPECT_GE(shared_factor, 2 * want_shared);
}

TEST(FastPaths, EveryOrderingGivesTheSameEmbedding) {
  const TriMesh m = make_bumpy_blob(3, 0.3, 6);
  for (const char* gn : {"442", "2222"}) {
    const WallpaperGroup& g = find_group(gn);
    const auto marks = suggest_marks(m, g);
    EmbedOptions ref;
    ref.ordering = Ordering::CholmodDefault;
    const EmbedResult a = embed(m, g, marks, ref);
    for (Ordering o : {Ordering::AMD, Ordering::METIS, Ordering::Auto}) {
      EmbedOptions opt;
      opt.ordering = o;
      EXPECT_LT((embed(m, g, marks, opt).uv - a.uv).cwiseAbs().maxCoeff(), 1e-10) << gn << " " << to_string(o);
    }
  }
}

TEST(FastPaths, IterativeSolverMeetsItsTarget) {
  const TriMesh m = make_bumpy_blob(3, 0.3, 4);
  const WallpaperGroup& g = find_group("442");
  const auto marks = suggest_marks(m, g);
  const EmbedResult a = embed(m, g, marks);
  EmbedOptions cg;
  cg.solver = LinearSolver::ConjugateGradient;
  const EmbedResult b = embed(m, g, marks, cg);
  EXPECT_LT((a.uv - b.uv).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(b.status, EmbedStatus::Ok) << b.message;
}

TEST(FastPaths, MultigridMatchesTheDirectSolveForEveryGroup) {
  int complex_paths = 0, levels_seen = 0, want_complex = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    want_complex += rotations_only_not_diagonal(g);
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    EmbedOptions ref;
    ref.decouple = false;
    ref.solver = LinearSolver::EigenLDLT;
    const EmbedResult a = embed(m, g, marks, ref);
    EmbedOptions amg;
    amg.solver = LinearSolver::AmgCG;
    amg.amg.coarse_size = 20;  // several levels on test-sized meshes
    amg.cg_tolerance = 1e-13;
    const EmbedResult b = embed(m, g, marks, amg);
    ASSERT_EQ(a.uv.rows(), b.uv.rows());
    EXPECT_LT((a.uv - b.uv).cwiseAbs().maxCoeff(), 1e-9) << g.conway << " " << b.solver;
    EXPECT_EQ(b.status, EmbedStatus::Ok) << g.conway << ": " << b.message;
    EXPECT_GT(b.solver_iterations, 0) << g.conway;
    EXPECT_LE(b.solver_residual, 1e-12) << g.conway;
    EXPECT_NE(b.solver.find("SA-AMG"), std::string::npos) << b.solver;
    if (b.solver.find("complex Hermitian") != std::string::npos) ++complex_paths;
    if (b.solver.find("SA-AMG 1 levels") == std::string::npos) ++levels_seen;
    test::expect_orbifold_invariants(m, g, b, WeightType::Cotan);
  }
  // Rotation groups with a non-diagonal rotation (333, 442, 632) have one complex unknown per vertex.
  EXPECT_GE(want_complex, 1);
  EXPECT_EQ(complex_paths, want_complex);
  EXPECT_GE(levels_seen, static_cast<int>(builtin_groups().size()) - 2);
}

TEST(FastPaths, AutoPicksMultigridAboveTheThresholdAndFallsBackWhenItFails) {
  for (const char* gn : {"442", "2222", "*442"}) {
    const WallpaperGroup& g = find_group(gn);
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    const EmbedResult direct = embed(m, g, marks);
    EXPECT_EQ(direct.solver.find("AMG"), std::string::npos) << "small systems stay direct: " << direct.solver;
    EXPECT_EQ(direct.solver_iterations, 0);
    EmbedOptions low;
    low.amg_min_unknowns = 1;
    low.amg.coarse_size = 20;
    low.cg_tolerance = 1e-13;
    const EmbedResult a = embed(m, g, marks, low);
    EXPECT_NE(a.solver.find("SA-AMG"), std::string::npos) << a.solver;
    EXPECT_LT((a.uv - direct.uv).cwiseAbs().maxCoeff(), 1e-9) << gn;
    // An unreachable target: CG gives up and auto falls back to CHOLMOD, with the same result.
    low.cg_tolerance = 1e-30;
    const EmbedResult b = embed(m, g, marks, low);
    EXPECT_NE(b.solver.find("fell back to CHOLMOD"), std::string::npos) << b.solver;
    EXPECT_EQ(b.status, EmbedStatus::Ok) << b.message;
    EXPECT_LT((b.uv - direct.uv).cwiseAbs().maxCoeff(), 1e-10) << gn;
    // A loose target that CG meets but the result does not (harmonic residual above max_residual):
    // auto re-solves with CHOLMOD and keeps that result.
    low.cg_tolerance = 1e-4;
    const EmbedResult c = embed(m, g, marks, low);
    EXPECT_NE(c.solver.find("the AMG-CG result had"), std::string::npos) << c.solver;
    EXPECT_EQ(c.status, EmbedStatus::Ok) << c.message;
    EXPECT_LT((c.uv - direct.uv).cwiseAbs().maxCoeff(), 1e-10) << gn;
    low.cg_tolerance = 1e-30;
    // Asked for explicitly, the same failure is an error, not a silent switch.
    EmbedOptions forced = low;
    forced.solver = LinearSolver::AmgCG;
    EXPECT_THROW(embed(m, g, marks, forced), SolverError) << gn;
  }
}

TEST(FastPaths, MultigridReSolveWithANewShapeStartsFromTheMappedSolution) {
  struct Case { const char* group; Eigen::Matrix2d D; };
  Eigen::Matrix2d sim, gen, diag;
  sim << 1.5, -0.5, 0.5, 1.5;   // commutes with quarter turns
  gen << 1.2, 0.4, -0.1, 0.9;   // any map, for 2222
  diag << 1.5, 0, 0, 0.75;      // rectangular groups
  for (const Case& c : {Case{"442", sim}, Case{"2222", gen}, Case{"*2222", diag}}) {
    const WallpaperGroup& g = find_group(c.group);
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    EmbedOptions amg;
    amg.solver = LinearSolver::AmgCG;
    amg.amg.coarse_size = 20;
    amg.cg_tolerance = 1e-13;
    OrbifoldSolver s(m, g, marks, amg);
    const EmbedResult first = s.solve();
    const EmbedResult again = s.solve_with_shape(c.D);
    EmbedOptions direct;
    direct.solver = LinearSolver::EigenLDLT;
    direct.decouple = false;
    const EmbedResult ref = OrbifoldSolver(m, g, marks, direct).solve_with_shape(c.D);
    EXPECT_LT((again.uv - ref.uv).cwiseAbs().maxCoeff(), 1e-9) << c.group;
    EXPECT_EQ(again.status, EmbedStatus::Ok) << again.message;
    EXPECT_GT(first.solver_iterations, 5) << c.group;
    EXPECT_LE(again.solver_iterations, 3) << c.group << ": the warm start is the solution up to rounding";
    EXPECT_LE(again.solver_residual, 1e-12) << c.group;
  }
}

}  // namespace

namespace {
TEST(MemoryBudget, FactorizationOverTheBudgetIsRefusedWithTheEstimate) {
  const TriMesh m = make_icosphere(4, 0.1, 3);
  const WallpaperGroup& g = find_group("442");
  const auto marks = suggest_marks(m, g);
  const EmbedResult ok = embed(m, g, marks);
  EXPECT_GT(ok.predicted_factor_mb, 0.0);
  EmbedOptions tight;
  tight.memory_budget_mb = ok.predicted_factor_mb / 2;
  try {
    embed(m, g, marks, tight);
    ADD_FAILURE() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("memory budget"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("MB"), std::string::npos);
  }
  EmbedOptions loose;
  loose.memory_budget_mb = ok.predicted_factor_mb * 2;
  EXPECT_EQ(embed(m, g, marks, loose).status, EmbedStatus::Ok);
}
}  // namespace
