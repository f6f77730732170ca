#include "orbifold/analysis/application_renders.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/core/errors.h"

namespace orb {

bool ApplicationView::valid(std::string* why) const { return render.valid(why); }

namespace {

void check_view(const ApplicationView& view, const char* what) {
  std::string why;
  if (!view.valid(&why)) throw InputError(std::string(what) + ": render options: " + why);
}

/// The marks of an embedding as spheres (no cut tubes: the pictures of maps, patterns and quads
/// are seamless, the cut is not what they show).
CutDecorations3d mark_spheres(const RowMat3d& V, const OrbifoldCut& cut) {
  CutDecorations3d d = cut_decorations_3d(V, cut);
  d.tubes.clear();
  return d;
}

/// The options of one view: aimed at the marks when asked.
Render3dOptions aimed(const ApplicationView& view, const CutDecorations3d& deco, const RowMat3d& V) {
  Render3dOptions o = view.render;
  if (view.auto_view && o.auto_camera) o.view_dir = view_towards(deco, V, o.up);
  return o;
}

}  // namespace

Image render_transfer(const SurfaceMapResult& r, const Eigen::VectorXd& field_a, const Eigen::VectorXd& field_b,
                      const ApplicationView& view, Camera* cam_a, Camera* cam_b) {
  check_view(view, "transfer render");
  if (field_a.size() != r.a.mesh.num_vertices() || field_b.size() != r.b.mesh.num_vertices())
    throw InputError("transfer render: the fields have " + std::to_string(field_a.size()) + " and " +
                     std::to_string(field_b.size()) + " values for meshes of " +
                     std::to_string(r.a.mesh.num_vertices()) + " and " + std::to_string(r.b.mesh.num_vertices()) +
                     " vertices");
  const auto half = [&](const MappedSurface& s, const Eigen::VectorXd& field, Camera* cam) {
    const CutDecorations3d deco = mark_spheres(s.refined.V, s.embedding.cut);
    Scene3d sc;
    sc.V = &s.mesh.V;
    sc.F = &s.mesh.F;
    sc.vertex_value = field;
    if (view.marks) sc.spheres = deco.spheres;
    Render3dOptions o = aimed(view, deco, s.mesh.V);
    o.value_lo = -1;
    o.value_hi = 1;
    if (cam) *cam = scene_camera(sc, o);
    return render_scene(sc, o);
  };
  return side_by_side(half(r.a, field_a, cam_a), half(r.b, field_b, cam_b));
}

Image render_pattern(const TriMesh& mesh, const EmbedResult& r, const SymmetricPattern& p, const Image& texture,
                     const ApplicationView& view, Camera* cam) {
  check_view(view, "pattern render");
  if (!texture.consistent()) throw InputError("pattern render: the texture's size does not match its pixel data");
  if (r.cut.cut.F.rows() != mesh.num_faces() || r.uv.rows() < r.cut.cut.num_vertices())
    throw InputError("pattern render: the embedding has " + std::to_string(r.cut.cut.F.rows()) +
                     " faces, the mesh " + std::to_string(mesh.num_faces()));
  RowMat2d tc(r.uv.rows(), 2);
  for (int c = 0; c < r.uv.rows(); ++c) tc.row(c) = p.texture_coordinates(r.uv.row(c).transpose()).transpose();
  const CutDecorations3d deco = mark_spheres(mesh.V, r.cut);
  Scene3d sc;
  sc.V = &mesh.V;
  sc.F = &mesh.F;
  sc.uv = &tc;
  sc.uv_faces = &r.cut.cut.F;
  sc.texture = &texture;
  if (view.marks) sc.spheres = deco.spheres;
  const Render3dOptions o = aimed(view, deco, mesh.V);
  if (cam) *cam = scene_camera(sc, o);
  return render_scene(sc, o);
}

RowMat3i quad_triangles(const QuadMeshResult& q) {
  RowMat3i F(2 * static_cast<Eigen::Index>(q.quads.size()), 3);
  for (size_t i = 0; i < q.quads.size(); ++i) {
    const auto& c = q.quads[i];
    F.row(2 * i) << c[0], c[1], c[2];
    F.row(2 * i + 1) << c[0], c[2], c[3];
  }
  return F;
}

Image render_quads(const QuadMeshResult& q, const MappedSurface& s, const ApplicationView& view, Camera* cam,
                   double edge_radius, const QuadColours& colours) {
  check_view(view, "quads render");
  if (q.quads.empty() || q.V.rows() == 0) throw InputError("quads render: the quad mesh is empty");
  if (!(edge_radius > 0) || !std::isfinite(edge_radius)) throw InputError("quads render: edge_radius must be > 0");
  const RowMat3i F = quad_triangles(q);
  // Every edge once (by its two vertices), a bare cylinder each.
  std::set<std::pair<int, int>> edges;
  for (const auto& c : q.quads)
    for (int k = 0; k < 4; ++k) edges.insert(std::minmax(c[k], c[(k + 1) % 4]));
  double total = 0;
  for (const auto& e : edges) total += (q.V.row(e.first) - q.V.row(e.second)).norm();
  const double radius = edge_radius * total / std::max<size_t>(1, edges.size());
  Scene3d sc;
  sc.V = &q.V;
  sc.F = &F;
  if (radius > 0)
    for (const auto& e : edges) {
      Tube3 t;
      t.points = {q.V.row(e.first).transpose(), q.V.row(e.second).transpose()};
      t.radius = radius;
      t.colour = colours.edge;
      t.round_joints = false;
      sc.tubes.push_back(std::move(t));
    }
  const CutDecorations3d deco = mark_spheres(s.refined.V, s.embedding.cut);
  if (view.marks) {
    const double diag = (q.V.colwise().maxCoeff() - q.V.colwise().minCoeff()).norm();
    for (size_t k = 0; k < q.mark_vertex.size(); ++k)
      if (q.mark_vertex[k] >= 0)
        sc.spheres.push_back({q.V.row(q.mark_vertex[k]).transpose(), std::max(0.014 * diag, 1.6 * radius),
                              mark_colour(static_cast<int>(k))});
  }
  Render3dOptions o = aimed(view, deco, s.refined.V);
  o.flat = colours.face;
  if (cam) *cam = scene_camera(sc, o);
  return render_scene(sc, o);
}

}  // namespace orb
