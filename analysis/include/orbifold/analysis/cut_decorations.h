#pragma once
// What the pictures draw on top of a mesh or an embedding to show its cut: the marks (spheres in
// 3D, coloured dots in the tile picture) and the seams (tubes in 3D, coloured polylines in the
// tile), in the same colours in both (colour_map.h: mark_colour(k) for the user's k-th mark,
// seam_colour(i) for seam pair i, mirror_colour() for mirror sides).
#include <vector>
#include "orbifold/analysis/render.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/embeddings/orbifold_cut.h"

namespace orb {

struct CutDecorations3d {
  std::vector<Sphere3> spheres;  ///< one per mark (cut.mark_roles order)
  std::vector<Tube3> tubes;      ///< one per seam pair (its `a` side) and per mirror side
};

/// V: #V by 3 positions of the mesh the cut was made on (cut.cut.orig indexes it). Radii are
/// fractions of V's bounding-box diagonal. Throws InputError if the cut refers past V.
CutDecorations3d cut_decorations_3d(const RowMat3d& V, const OrbifoldCut& cut, double mark_radius = 0.014,
                                    double tube_radius = 0.004);

/// A view direction (unit, from the mesh towards the eye) that shows the marks and the cut: of 26
/// candidates (axes, face and edge diagonals of a cube) the one with the marks and the tube points
/// most on the facing side of V's bounding-box centre, side views preferred on ties; a flat mesh
/// (bounding box thinner than 15 % of its largest side) face on; the up axis's front (up_frame)
/// when there is nothing to show. "Side" is relative to `up`.
Eigen::Vector3d view_towards(const CutDecorations3d& deco, const RowMat3d& V, UpAxis up = UpAxis::Y);

/// uv: #cut-vertices by 2. Both sides of every seam pair (same colour) and every mirror side, as
/// polylines in the plane. Throws InputError if uv has fewer rows than the cut has vertices.
std::vector<Polyline2> seam_polylines(const OrbifoldCut& cut, const RowMat2d& uv);

}  // namespace orb
