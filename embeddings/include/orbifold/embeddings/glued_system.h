#pragma once
// Glued-system assembly: the convex-combination (Tutte) equations summed over all copies of each
// vertex, sum_c A_c^T (L u)_c = 0, with u_c = B_c z + b_c substituted (frames.h), projected on the
// vertex's unknowns. For symmetric weights the matrix is the SPD glued Laplacian. One pattern
// builder gives the real form (Whole), the x/y split form and the complex Hermitian form.
// Nothing here knows about groups: any method with frames, copies and edge weights reuses it.
#include <vector>
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/frames.h"

namespace orb {

/// The equations' data: mesh topology (of the glued mesh, #V vertices), per-face directed edge
/// weights (#F by 6, weights.h layout; any values: cotan, mean-value, a Newton step's...), and
/// corner_copy (3 #F): the copy of corner (f, j), in mesh face order; copies.vertex of it is F(f, j).
struct GluedEquations {
  const EdgeTopology& topo;
  const FaceWeights& W;
  const std::vector<int>& corner_copy;
};

/// corner_copy for a cut mesh: corner (f, j) of the mesh -> cut vertex (cut.flipped[f] faces
/// have their corners 1 and 2 swapped). 3 #F entries.
std::vector<int> cut_corner_copies(const CutMesh& cut, const TriMesh& mesh);
/// corner_copy for an uncut mesh (copy = vertex): 3 #F entries F(f, j).
std::vector<int> identity_corner_copies(const TriMesh& mesh);

/// Calls fn(a, b, w) for every directed contribution: copy a's row gets weight w on copy b.
template <class Fn>
void for_each_contribution(const FaceWeights& W, const std::vector<int>& corner_copy, Fn&& fn) {
  const int nf = static_cast<int>(W.rows());
  for (int f = 0; f < nf; ++f)
    for (int s = 0; s < 3; ++s) {
      const int a = corner_copy[3 * f + s], b = corner_copy[3 * f + (s + 1) % 3];
      fn(a, b, W(f, 2 * s));
      fn(b, a, W(f, 2 * s + 1));
    }
}

/// The form the frames allow: Split when decouple, every unknown moves along x or y and every
/// copy with unknowns has a diagonal A_c; Complex when complex_ok, every vertex has 0 or 2
/// unknowns (P = I) and every such A_c is a rotation; else Whole.
LinearSystem::Form choose_glued_form(const ConstraintFrames& fr, const CopyMaps& copies, bool decouple,
                                     bool complex_ok);

/// The glued matrix (n = fr.n real unknowns) in the given form; only the linear parts B_c are
/// read. The pattern is the vertex adjacency of eq.topo restricted to vertices with unknowns.
/// Precondition (ORB_ASSERT): the form is one choose_glued_form allows.
LinearSystem assemble_glued_matrix(const GluedEquations& eq, const ConstraintFrames& fr, const CopyMaps& copies,
                                   LinearSystem::Form form);

/// Right-hand side (length fr.n): sum over contributions w B_a^T (b_b - b_a) in the rows of a's vertex.
Eigen::VectorXd assemble_glued_rhs(const GluedEquations& eq, const ConstraintFrames& fr, const CopyMaps& copies);

/// Positions of every copy from the unknowns: #C by 2, row c = (B_c z + b_c)^T. z: length fr.n.
RowMat2d reconstruct_copies(const ConstraintFrames& fr, const CopyMaps& copies, const Eigen::VectorXd& z);

/// The unknowns read back from reference positions: z_v = P_v^T (u_v - q_v), u: one per vertex
/// (#V entries). Used as a warm start.
Eigen::VectorXd unknowns_from_positions(const ConstraintFrames& fr, const std::vector<Eigen::Vector2d>& u);

}  // namespace orb
