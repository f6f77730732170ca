#pragma once
// The pictures of `orbifold embed` begun before the solve ends: what needs only the mesh and the
// cut, which embed() hands to its CutReadyHook before the weights, the assembly and the solve.
#include <memory>
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/embedding_render.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// The pictures' work that needs no UVs, started on another thread from embed()'s CutReadyHook so
/// that it overlaps the weights, the assembly and the solve: the renders' raster (when the options
/// draw them) and the pictures' font (preload_picture_fonts, when they draw PNGs).
/// write_embedding_outputs takes the raster.
class EarlyPictures {
 public:
  /// `input`: the mesh given to embed(), by reference (keep it alive while this lives); g and oo
  /// are copied. Starts nothing when the options draw no PNG. early_raster: also rasterize the
  /// renders (else only the font); default spare_core_for_raster().
  EarlyPictures(const TriMesh& input, const WallpaperGroup& g, const OutputOptions& oo,
                bool early_raster = spare_core_for_raster());
  /// Whether the machine has a core beyond the two the solve's OpenMP kernels use
  /// (hardware_concurrency() > 2). On 2 cores under load the raster drawn beside the weights, the
  /// assembly and the factorization slowed them by more than its own cost (bench/README.md
  /// "Session 8: outputs"), so there it is drawn after the solve.
  static bool spare_core_for_raster();
  ~EarlyPictures();  ///< waits for the raster thread
  EarlyPictures(const EarlyPictures&) = delete;
  EarlyPictures& operator=(const EarlyPictures&) = delete;
  /// For embed(..., on_cut): the first call computes the renders' scene (on the calling thread; a
  /// copy of the mesh if it is not `input`, i.e. refined) and starts the work on a thread of its own.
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
