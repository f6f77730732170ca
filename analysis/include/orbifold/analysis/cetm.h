#pragma once
// CETM (Springborn, Schroeder & Pinkall 2008, "Conformal equivalence of triangle meshes") as a
// parameterization method beside orbifold Tutte: the flat metric conformally equivalent to the
// mesh (l~_ij = e^{(u_i + u_j)/2} l_ij) with the group's cone angles, laid out along the same cut
// as the orbifold embedding into the group's tile. Result: the common ParameterizationResult.
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/cetm_options.h"
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/orbifold_cut.h"
#include "orbifold/embeddings/parameterization.h"
#include "orbifold/groups/group.h"

namespace orb {

/// uv: #Vc by 2 (one UV per vertex of cut.cut), uv_faces = cut.cut.F; harmonic_residual is the
/// final max angle error (the method's equations are Theta_i = target_i).
struct CetmResult : ParameterizationResult {
  std::string group_conway;
  OrbifoldCut cut;                 ///< the same cut as the orbifold embedding of these marks
  Tile tile;                       ///< the tile of the layout (the group's tile mapped by shape_map)
  Eigen::Matrix2d shape_map = Eigen::Matrix2d::Identity();
  Eigen::VectorXd u;               ///< #V log scale factors (0 at vertex 0)
  Eigen::VectorXd target;          ///< #V target angle sums
  std::string minimizer;           ///< "newton" or "ceres"
  bool converged = false;
  int iterations = 0;
  int halvings = 0;                ///< Newton line-search halvings
  int regularized = 0;             ///< Newton steps solved with H + delta I (H singular)
  int symbolic_reused = 0;         ///< Newton factorizations on the first step's symbolic analysis
  double factor_seconds = 0;       ///< Newton: analysis + factorization seconds over all steps
  double max_angle_error = 0;      ///< max_i |Theta_i - target_i| (radians)
  double energy = 0;
  std::vector<double> error_history;
  /// Faces whose new lengths violate the triangle inequality: the metric is not a flat metric on
  /// this triangulation (the paper's failure case, sec. 3.2); they are laid out flat.
  std::vector<int> violated_faces;
  double corner_residual = 0, seam_residual = 0, mirror_residual = 0;  ///< see CetmLayout
  int added_vertices = 0;          ///< vertices added by split_boundary_chords
  TriMesh refined_mesh;            ///< the mesh actually used, if vertices were added (else empty)
  const TriMesh& mesh(const TriMesh& input) const { return added_vertices > 0 ? refined_mesh : input; }
  std::string brief_report() const override;
  /// The common keys plus group, cetm {minimizer, converged, iterations, max_angle_error, ...,
  /// violated_faces}, layout residuals and the tile's shape map.
  nlohmann::json to_json() const override;
};

/// Whether cetm() handles the group. Not handled (why says so): groups whose tile pairs sides by
/// glide reflections without a cone to fix the glide axes (xx, *x): there the metric places the
/// cutter's base/boundary point elsewhere relative to the axes than the tile does, so no map of
/// the layout onto the tile respects the side maps.
bool cetm_supports(const WallpaperGroup& group, std::string* why = nullptr);

/// CETM for group with marks (vertex ids in the group's mark order, as for embed()). Every group
/// whose orbifold cut the mesh admits is handled; targets from cetm_target_angles. Status: ok;
/// inaccurate-solve if the angle error stays above options.angle_tolerance or a layout residual
/// above max_layout_residual; flipped-faces if faces violate the triangle inequality (listed in
/// violated_faces and the message) or the layout has flipped or degenerate faces.
/// Throws InputError (bad options or marks, a group cetm_supports rejects), MeshError (topology not the group's, zero-length
/// edges), SolverError (a Newton system cannot be factored).
CetmResult cetm(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                const CetmOptions& options = {});
/// The same on a given orbifold cut (e.g. an EmbedResult's cut, so both maps share their cut
/// disk): mesh is the mesh the cut was made on (EmbedResult::mesh(input)); chords are not split
/// here. Throws InputError (options, group, a cut of another mesh) and as above.
CetmResult cetm_on_cut(const TriMesh& mesh, const WallpaperGroup& group, const OrbifoldCut& cut,
                const CetmOptions& options = {});

}  // namespace orb
