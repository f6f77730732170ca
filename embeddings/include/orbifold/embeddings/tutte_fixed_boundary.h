#pragma once
// Fixed-boundary Tutte embedding (Tutte 1963, Floater 1997): a disk-topology mesh with its
// boundary loop pinned to a convex curve (circle or square) by arc length, every interior vertex
// the weighted average of its neighbours. Positive weights and a convex boundary give a bijective
// map. Built from the shared parts: frames (pinned_frames), glued assembly, the linear-system
// solver strategy and the measurements.
#include <string>
#include <vector>
#include "orbifold/core/amg.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/parameterization.h"
#include "orbifold/core/name_table.h"

namespace orb {

enum class BoundaryShape { Circle, Square };
const char* to_string(BoundaryShape b);  ///< "circle", "square"
BoundaryShape boundary_shape_from_string(const std::string& s);  ///< throws InputError listing the values
const std::vector<BoundaryShape>& all_boundary_shapes();
template <> const NameTable<BoundaryShape>& name_table<BoundaryShape>();  ///< core/name_table.h

struct TutteOptions {
  WeightType weights = WeightType::MeanValue;  ///< positive for any mesh: bijective on a convex boundary
  NegativeWeightPolicy negative_weights = NegativeWeightPolicy::Clamp;
  BoundaryShape boundary = BoundaryShape::Circle;  ///< unit circle, or the square [-1, 1]^2
  /// Square only: 4 boundary vertices (mesh ids, in the boundary loop's order) pinned to the
  /// corners (-1,-1), (1,-1), (1,1), (-1,1); the vertices between two corners go onto that side
  /// by arc length. Empty: the whole loop by arc length from its first vertex (corners wherever
  /// a quarter of the length falls).
  std::vector<int> square_corners;
  LinearSolver solver = LinearSolver::Auto;
  double cg_tolerance = 1e-12;
  int amg_min_unknowns = 8000;  ///< auto: AMG-CG from this many unknowns (symmetric weights only)
  AmgOptions amg;
  Ordering ordering = Ordering::Auto;
  double memory_budget_mb = 0;
  double max_residual = 1e-8;   ///< relative harmonic residual above which the result is not usable
  bool valid(std::string* why) const;
  /// The linear-solver settings of these options, for a system that is (not) symmetric.
  LinearSystemSolverOptions linear_solver_options(bool symmetric) const;
};

/// The options as JSON (key -> value, names as in to_string of each enum).
nlohmann::json to_json(const TutteOptions& o);

/// The boundary loop of a disk mesh, interior on the left (CCW for an upward-facing disk):
/// mesh vertex ids. Throws MeshError if the mesh is not one clean disk.
std::vector<int> disk_boundary_loop(const TriMesh& mesh);

/// Fixed-boundary Tutte map of a disk. Result: method "tutte-fixed-boundary", uv #V by 2 (the
/// mesh is not cut: uv_faces = mesh.F), harmonic_residual relative to the sum of weights times
/// the boundary's diameter. Throws MeshError (not a disk), InputError (bad options; square
/// corners that are not boundary vertices or not in the loop's order), SolverError.
ParameterizationResult tutte_fixed_boundary(const TriMesh& mesh, const TutteOptions& options = {});

}  // namespace orb
