#pragma once
// render.png and render_uv.png of an embedding (the mesh in 3D coloured by conformal distortion,
// then through its UVs as a checkerboard; the marks as spheres, the cut as tubes): their scene,
// and their raster drawn early, while the embedding is solved. The raster needs only the mesh and
// the cut (render3d.h: the geometry is rasterized once and shaded per colouring), which embed()
// hands to its CutReadyHook before the weights, the assembly and the solve.
#include <future>
#include <memory>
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

/// The renders' raster started on another thread from embed()'s CutReadyHook, so that it
/// overlaps the weights, the assembly and the solve; write_embedding_outputs takes it.
class EarlyRender {
 public:
  /// `input`: the mesh given to embed(), by reference (keep it alive while this lives); g and oo
  /// are copied. Draws nothing when the options draw no render.
  EarlyRender(const TriMesh& input, const WallpaperGroup& g, const OutputOptions& oo);
  ~EarlyRender();  ///< waits for the raster thread
  EarlyRender(const EarlyRender&) = delete;
  EarlyRender& operator=(const EarlyRender&) = delete;
  /// For embed(..., on_cut): the first call computes the scene (on the calling thread; a copy of
  /// the mesh if it is not `input`, i.e. refined) and starts its raster on a thread of its own.
  CutReadyHook hook();
  /// After the solve: waits for the raster and gives it with its setup when it was drawn for this
  /// mesh (equal positions and faces) and cut (equal spheres, tubes and view); else false (nothing
  /// started, options that draw no render, another mesh or cut, or the raster threw: the caller
  /// draws it again and meets the same error). The pointers stay valid while this lives.
  bool take(const TriMesh& mesh, const OrbifoldCut& cut, const EmbeddingRenderSetup** setup,
            const SceneRaster** raster);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace orb
