#include "orbifold/analysis/affine_fix.h"

namespace orb {

AffineFixResult lscm_affine_fix(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv,
                                ShapeFixWeights weights) {
  AffineFixResult r;
  r.before = face_measures(V, F3, uv, Fuv);  // checks sizes and indices first
  ShapeFixEnergy e;
  r.L = lscm_shape_map(V, F3, uv, Fuv, ShapeFix::Affine, &e, weights);
  r.lscm_before = e.before;
  r.lscm_after = e.after;
  r.uv = uv * r.L.transpose();
  r.after = face_measures(V, F3, r.uv, Fuv);
  return r;
}

}  // namespace orb
