// render.png / render_uv.png of an embedding: scene and shading (experiments/embedding_render.h).
#include "orbifold/experiments/embedding_render.h"

#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/analysis/image.h"
#include "orbifold/core/errors.h"

namespace orb {

bool draws_render(const OutputOptions& oo, long long faces) {
  return oo.render && oo.png && faces <= oo.render_face_budget;
}

EmbeddingRenderSetup embedding_render_setup(const TriMesh& mesh, const OrbifoldCut& cut, const WallpaperGroup& g,
                                            const OutputOptions& oo) {
  const CutDecorations3d deco = cut_decorations_3d(mesh.V, cut);
  EmbeddingRenderSetup s;
  s.scene.V = &mesh.V;
  s.scene.F = &mesh.F;
  s.scene.spheres = deco.spheres;
  s.scene.tubes = deco.tubes;
  const ApplicationView view = application_view(oo, mesh.num_faces(), oo.image_width);
  s.options = view.render;
  if (view.auto_view) s.options.view_dir = view_towards(deco, mesh.V, s.options.up);
  // Embedded meshes are closed spheres or tori seen from outside: faces turned away are hidden.
  s.options.closed_surface = g.topology == SurfaceType::Sphere || g.topology == SurfaceType::Torus;
  return s;
}

void write_embedding_renders(const std::string& dir, const EmbeddingRenderSetup& setup, const SceneRaster& raster,
                             const EmbedResult& r, double distortion_cap) {
  Scene3d sc = setup.scene;
  Render3dOptions ro = setup.options;
  ro.value_lo = 1;
  ro.value_hi = distortion_cap;  // the tile picture's colour scale
  sc.face_value = r.distortion;
  write_png(shade_scene(raster, sc, ro), dir + "/render.png");
  // The UVs as a checkerboard: about 8 cells across the tile.
  const double diam = tile_diameter(r.tile);
  sc.face_value.resize(0);
  sc.uv = &r.uv;
  sc.uv_faces = &r.cut.cut.F;
  ro.checker_cells = diam > 0 ? 8.0 / diam : 8.0;
  write_png(shade_scene(raster, sc, ro), dir + "/render_uv.png");
}

}  // namespace orb
