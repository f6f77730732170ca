#pragma once
// render.png and render_uv.png of an embedding (the mesh in 3D coloured by conformal distortion,
// then through its UVs as a checkerboard; the marks as spheres, the cut as tubes): their scene
// (which needs only the mesh and the cut) and their shading from its raster (render3d.h: the
// geometry is rasterized once and shaded per colouring).
#include <string>
#include "orbifold/analysis/render3d.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// Whether the options draw render.png and render_uv.png for a mesh of `faces` faces: render
/// and png on, faces within render_face_budget.
bool draws_render(const OutputOptions& oo, long long faces);

/// The uncoloured scene of the two renders and their options (size, supersample, camera aimed at
/// the marks and the cut unless render_auto_view is off, closed_surface for sphere and torus
/// groups). scene.V and scene.F point into `mesh` (the mesh the cut was made on): keep it alive.
/// Throws InputError if the cut refers past the mesh.
struct EmbeddingRenderSetup {
  Scene3d scene;
  Render3dOptions options;
};
EmbeddingRenderSetup embedding_render_setup(const TriMesh& mesh, const OrbifoldCut& cut, const WallpaperGroup& g,
                                            const OutputOptions& oo);

/// Shades render.png (conformal distortion per face, colour scale 1..distortion_cap as the tile
/// picture's) and render_uv.png (a checkerboard of about
/// 8 cells across the tile through the result's UVs) from `raster` (rasterize_scene of
/// setup.scene and setup.options) and writes them into `dir` (each atomically). Throws IOError,
/// or InputError when the raster is not the setup's.
void write_embedding_renders(const std::string& dir, const EmbeddingRenderSetup& setup, const SceneRaster& raster,
                             const EmbedResult& r, double distortion_cap);

}  // namespace orb
