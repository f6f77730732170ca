#pragma once
// Per-face measures as an ASCII PLY: the 3D mesh (optionally with u, v per vertex) and every
// distortion measure as a face property, for viewers that colour faces by a property.
#include <string>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/core/mesh.h"

namespace orb {

/// The PLY text: vertex x y z (and u v if uv is given: #V by 2, row i the UV of vertex i), face
/// vertex_indices plus double properties area_3d and every measure of measure_table() by its
/// name (non-finite values written as inf / nan). V #V by 3, F #F by 3, m of #F faces.
/// Throws InputError on a size mismatch or an index out of range.
std::string face_measures_ply(const RowMat3d& V, const RowMat3i& F, const FaceMeasures& m,
                              const RowMat2d* uv = nullptr);

}  // namespace orb
