#pragma once
// 3D pictures of the paper's applications (Figs 1, 13, 14), drawn with render3d.h: a field on A
// and the same field carried to B by a surface map, side by side; a mesh textured with a
// group-invariant pattern; a quad mesh with its edges as tubes.
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/quad_mesh.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/analysis/surface_map.h"
#include "orbifold/analysis/symmetric_pattern.h"

namespace orb {

/// How an application picture is taken: the render options (size of one view, supersampling, up
/// axis, camera, lighting) and whether the view is aimed at the marks (view_towards) instead of
/// render.azimuth_deg / elevation_deg.
struct ApplicationView {
  Render3dOptions render;
  bool auto_view = true;
  bool marks = true;  ///< draw the marks as spheres in their colours (mark_colour)
  bool valid(std::string* why) const;
};

/// A field on A (#V(A as read), values in [-1, 1], drawn through ColourMap::distortion()) and a
/// field on B (#V(B as read); normally A's field carried by the map, NaN = grey), each mesh in 3D,
/// A left and B right; each half is view.render.width x height. cam_a / cam_b (optional) receive
/// the cameras of the two halves (project_to_pixel; B's x offset by the left half's width).
/// Throws InputError on sizes that do not match or bad options.
Image render_transfer(const SurfaceMapResult& r, const Eigen::VectorXd& field_a, const Eigen::VectorXd& field_b,
                      const ApplicationView& view, Camera* cam_a = nullptr, Camera* cam_b = nullptr);

/// The embedded mesh (`mesh`: the mesh r refers to, r.mesh(input)) textured with the pattern
/// through its texture coordinates (one lattice cell of `texture` per unit square, as
/// pattern.obj). Throws InputError on bad options or a texture that does not match.
Image render_pattern(const TriMesh& mesh, const EmbedResult& r, const SymmetricPattern& p, const Image& texture,
                     const ApplicationView& view, Camera* cam = nullptr);

/// The colours of the quad picture.
struct QuadColours {
  Rgb face{0.86, 0.88, 0.92}, edge{0.10, 0.14, 0.30};
};
/// The quad mesh (each quad as two triangles, flat shaded) with every quad edge as a tube of radius
/// `edge_radius` x the mean quad edge length, marks at q.mark_vertex. s: the surface q was made
/// from (for the view). Throws InputError on bad options or an empty quad mesh.
Image render_quads(const QuadMeshResult& q, const MappedSurface& s, const ApplicationView& view, Camera* cam = nullptr,
                   double edge_radius = 0.06, const QuadColours& colours = {});

/// The quad mesh as triangles: #Q quads -> 2 #Q faces (corners 0 1 2 and 0 2 3), indices into q.V.
RowMat3i quad_triangles(const QuadMeshResult& q);

}  // namespace orb
