#pragma once
// The generic orbifold-Tutte solver (Aigerman & Lipman 2015, eqs. 7-9, generalized to all 17
// wallpaper groups). It consumes a WallpaperGroup's data only: cones/corners are pinned to the
// tile (eq. 8), twin seam copies are tied by the side isometry (9b), and the convex-combination
// equation holds on the glued mesh at every non-pinned vertex (7, 9a); mirror vertices stay on
// their line and are harmonic w.r.t. their reflected star. Twin and pinned variables are
// eliminated, so for symmetric weights the matrix is the SPD glued Laplacian.
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include "orbifold/core/amg.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/report.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/system_spectrum.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/embeddings/orbifold_cut.h"
#include "orbifold/embeddings/parameterization.h"
#include "orbifold/embeddings/shape_fix.h"

namespace orb {

/// The most a tile shape may stretch the tile (ratio of the singular values of tile_shape). The
/// seam check resolves positions to 1e-9 of the tile size and a tile stretched by s carries
/// rounding of about eps sqrt(s) of it, so s must stay far below (1e-9 / eps)^2 ~ 2e13.
constexpr double kMaxTileAspect = 1e8;
/// tile_shape's check: finite, determinant in (1e-12, 1e12), stretch at most kMaxTileAspect; else
/// false with the reason in *why.
bool tile_shape_valid(const Eigen::Matrix2d& D, std::string* why);

struct EmbedOptions {
  WeightType weights = WeightType::Cotan;
  /// Default from the README table "Negative cotan weights": keep (with flip_fallback) has the
  /// lowest distortion among the ways to get no flipped face on any shared mesh.
  NegativeWeightPolicy negative_weights = NegativeWeightPolicy::Keep;
  /// A policy that can flip (can_flip(): keep) re-solves with kFlipFreePolicy (positive weights)
  /// when the result has a flipped face or its system cannot be solved; EmbedResult says so.
  bool flip_fallback = true;
  LinearSolver solver = LinearSolver::Auto;
  bool shape_fix = true;        ///< affine (o, 2222) / diagonal (1-modulus groups) LSCM fix
  ShapeFixWeights shape_fix_weights = ShapeFixWeights::Area;  ///< face weights of the fix's LSCM energy
  double max_residual = 1e-8;   ///< relative harmonic residual above which the result is not usable
  double cg_tolerance = 1e-12;  ///< relative residual target of the iterative paths (cg, amg)
  /// Solver auto: symmetric systems with at least this many unknowns use CG with the AMG
  /// preconditioner (falling back to CHOLMOD if it does not converge); smaller ones CHOLMOD.
  /// 0 = never AMG. (A complex system counts its complex unknowns.) 130000 from the measured
  /// crossover on real meshes and icospheres (bench/README.md "Solver crossover").
  int amg_min_unknowns = 130000;
  AmgOptions amg;               ///< multigrid settings of the amg path
  /// Split interior edges joining two boundary vertices first (they would lie on a mirror line
  /// and flatten their faces). Adds vertices at the end; mark ids stay valid.
  bool split_boundary_chords = true;
  /// Split the system into x and y systems when no entry couples them (diagonal groups), with
  /// one factor for both when they are equal (o, 2222). Same result as the coupled solve.
  bool decouple = true;
  Ordering ordering = Ordering::Auto;  ///< fill-reducing ordering of the Cholesky paths
  /// Refuse (SolverError, with the estimate) a factorization predicted after the symbolic
  /// analysis to need more than this many MB; 0 = no limit.
  double memory_budget_mb = 0;
  unsigned cut_seed = 0;        ///< != 0: a different (perturbed shortest-path) cut through the same marks
  /// Also estimate the extreme eigenvalues of the glued system solved (core/system_spectrum.h;
  /// symmetric systems only): EmbedResult::conditioning, summary.json "conditioning". Costs
  /// Lanczos products and solves on the factor (README "Conditioning estimate").
  bool conditioning = false;
  /// Tile shape for groups with moduli: the reference tile is mapped by this linear map (det > 0;
  /// it must commute with the group's point group: any map for o and 2222, diag(s1, s2) for the
  /// rectangular groups, a similarity otherwise). The shape fix, if on, is applied after it.
  Eigen::Matrix2d tile_shape = Eigen::Matrix2d::Identity();
  bool valid(std::string* why) const;
  /// The linear-solver settings of these options, for a system that is (not) symmetric.
  LinearSystemSolverOptions linear_solver_options(bool symmetric) const;
};

/// The status of an embedding (the status of every parameterization method).
using EmbedStatus = MapStatus;
const std::vector<EmbedStatus>& all_embed_statuses();

/// The options as JSON: every key of run_option_table() (option_table.h) with its value.
nlohmann::json to_json(const EmbedOptions& o);

/// The orbifold-Tutte result: the common ParameterizationResult (method "orbifold-tutte"; uv is
/// #Vc by 2, one UV per cut vertex, uv_faces = cut.cut.F: corner (f,k) has uv(cut.cut.F(f,k));
/// harmonic_residual = residuals.harmonic) plus the cut, the tile and the orbifold's residuals.
struct EmbedResult : ParameterizationResult {
  std::string group_conway, group_iuc;  ///< the group embedded into
  int group_paper_type = 0;
  OrbifoldCut cut;                ///< cut mesh, seams, mirrors, tile used
  Eigen::Matrix2d shape_map = Eigen::Matrix2d::Identity();  ///< linear map applied by the shape fix
  Tile tile;                      ///< tile of the result (the matched tile mapped by shape_map)
  Residuals residuals;
  ShapeFix shape_fix_kind = ShapeFix::None;  ///< the group's shape fix
  bool shape_fix_applied = false; ///< the fix ran: options.shape_fix, the group has one, and not solve_with_shape
  /// Normalized LSCM energy (shape_fix_weights) before / after the shape fix; equal (the result's
  /// energy) when no fix was applied.
  double lscm_before = 0, lscm_after = 0;
  WeightStats weight_stats;       ///< of the weights actually used (policy: the one applied)
  /// Why the requested negative-weight policy was replaced by kFlipFreePolicy ("" = it was not).
  std::string weight_fallback;
  /// Non-symmetric (mean-value) weights were replaced by (w_ij + w_ji)/2: groups with pinned
  /// translations (o, **, xx, *x) have no non-degenerate harmonic map for non-symmetric weights.
  bool weights_symmetrized = false;
  int added_vertices = 0;         ///< vertices added by split_boundary_chords
  TriMesh refined_mesh;           ///< the mesh actually embedded, if vertices were added (else empty)
  /// The mesh the result refers to: the refined mesh if any vertices were added, else `input`.
  const TriMesh& mesh(const TriMesh& input) const { return added_vertices > 0 ? refined_mesh : input; }
  double predicted_factor_mb = 0; ///< factor memory predicted by the symbolic analysis
  SystemSpectrum conditioning;    ///< options.conditioning: extreme eigenvalues of the system solved
  std::vector<int> marks;         ///< the marks embedded, in the group's mark order (given or suggested)
  std::string brief_report() const override;
  /// The summary.json record: the common keys plus group, tile, roles, weights, residuals of every
  /// equation family, shape fix, seams.
  nlohmann::json to_json() const override;
};

/// Called once the cut is made, before the weights, the assembly and the solve, so that work
/// needing only the mesh and the cut (e.g. the 3D render's raster) can start on another thread.
/// `mesh`: the mesh the result will refer to (EmbedResult::mesh(input): the input itself, or the
/// refined mesh in the input's units), valid during the call only; `cut`: equal to the result's
/// cut. Called once per embed() / OrbifoldSolver (not again when a fall-back rebuilds the system:
/// its mesh and cut are the same). Runs on the calling thread: it should return quickly.
using CutReadyHook = std::function<void(const TriMesh& mesh, const OrbifoldCut& cut)>;

/// One-off embedding. mesh: as read (its topology must be the group's); marks: vertex ids in the
/// group's mark order (e.g. 442: order-4, order-4, order-2 cone). Throws MeshError / InputError /
/// SolverError; a solved-but-suspicious result comes back with status != Ok and a message.
/// on_cut (may be empty): see CutReadyHook.
EmbedResult embed(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                  const EmbedOptions& options = {}, const CutReadyHook& on_cut = nullptr);

/// In place of marks (pass kSuggestedMarks): the marks suggest_marks(mesh, group) chooses (auto_marks.h), chosen after the
/// solver's own topology check so the mesh is checked once; EmbedResult::marks has them.
struct SuggestedMarks {
  struct Tag {};
  constexpr explicit SuggestedMarks(Tag) {}  // no default: embed(m, g, {}) still means "no marks"
};
inline constexpr SuggestedMarks kSuggestedMarks{SuggestedMarks::Tag{}};
/// embed() with suggested marks: the same result as embed(mesh, group, suggest_marks(mesh, group),
/// options) after check_topology(mesh, group). Throws as embed() does.
EmbedResult embed(const TriMesh& mesh, const WallpaperGroup& group, SuggestedMarks,
                  const EmbedOptions& options = {}, const CutReadyHook& on_cut = nullptr);

/// Factors once, re-solves: new tiles of the same group shape (e.g. other moduli) reuse the
/// factorization, since only right-hand sides change.
class OrbifoldSolver {
public:
  OrbifoldSolver(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                 const EmbedOptions& options = {}, const CutReadyHook& on_cut = nullptr);
  /// The marks chosen by suggest_marks(mesh, group) once the mesh is checked (SuggestedMarks).
  OrbifoldSolver(const TriMesh& mesh, const WallpaperGroup& group, SuggestedMarks,
                 const EmbedOptions& options = {}, const CutReadyHook& on_cut = nullptr);
  ~OrbifoldSolver();
  OrbifoldSolver(OrbifoldSolver&&) noexcept;
  /// Solves with the matched tile.
  EmbedResult solve();
  /// Solves with the matched tile mapped by the linear map D (must commute with the point group,
  /// e.g. diag(s1,s2) for rectangular groups); reuses the factorization.
  EmbedResult solve_with_shape(const Eigen::Matrix2d& D);
  /// solve(), freeing the factorization as soon as it is no longer needed and handing the cut
  /// over to the result (lower peak memory; what embed() does). Later solves then throw
  /// InputError, and cut() is empty (the result has it).
  EmbedResult solve_once();
  const OrbifoldCut& cut() const;
  const StageTimes& setup_times() const;
private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Checks the mesh (report) against the group's topology; throws MeshError naming both.
/// Returns the report.
MeshReport check_topology(const TriMesh& mesh, const WallpaperGroup& group);
/// The same check; also sets *topology (if given) to EdgeTopology(mesh) from the report's edge
/// sort when the mesh is edge-manifold without repeated face vertices (always when it passes).
MeshReport check_topology(const TriMesh& mesh, const WallpaperGroup& group, EdgeTopology* topology);

}  // namespace orb
