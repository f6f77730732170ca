// The pictures' work begun before the solve ends (experiments/early_pictures.h).
#include "orbifold/experiments/early_pictures.h"

#include <future>
#include <thread>
#include "orbifold/analysis/render.h"

namespace orb {

namespace {

bool same_colour(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

bool same_spheres(const std::vector<Sphere3>& a, const std::vector<Sphere3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].centre != b[i].centre || a[i].radius != b[i].radius || !same_colour(a[i].colour, b[i].colour)) return false;
  return true;
}

bool same_tubes(const std::vector<Tube3>& a, const std::vector<Tube3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].points != b[i].points || a[i].radius != b[i].radius || a[i].round_joints != b[i].round_joints ||
        !same_colour(a[i].colour, b[i].colour))
      return false;
  return true;
}

}  // namespace

struct EarlyPictures::State {
  const TriMesh* input = nullptr;
  WallpaperGroup group;
  OutputOptions oo;
  bool early_raster = true;
  bool started = false, render = false;
  std::unique_ptr<TriMesh> own_mesh;  // the refined mesh (the hook's is valid during the call only)
  const TriMesh* mesh = nullptr;      // input or own_mesh
  EmbeddingRenderSetup setup;
  std::future<SceneRaster> future;
  SceneRaster raster;
  bool taken = false, ok = false;
};

bool EarlyPictures::spare_core_for_raster() { return std::thread::hardware_concurrency() > 2; }

EarlyPictures::EarlyPictures(const TriMesh& input, const WallpaperGroup& g, const OutputOptions& oo,
                             bool early_raster)
    : s_(std::make_unique<State>()) {
  s_->early_raster = early_raster;
  s_->input = &input;
  s_->group = g;
  s_->oo = oo;
}

EarlyPictures::~EarlyPictures() {
  if (s_ && s_->future.valid()) s_->future.wait();
}

CutReadyHook EarlyPictures::hook() {
  State* st = s_.get();
  return [st](const TriMesh& mesh, const OrbifoldCut& cut) {
    if (st->started || !st->oo.png) return;
    st->started = true;
    st->render = st->early_raster && draws_render(st->oo, mesh.num_faces());
    if (st->render) {
      if (&mesh == st->input) {
        st->mesh = st->input;
      } else {
        st->own_mesh = std::make_unique<TriMesh>(mesh);
        st->mesh = st->own_mesh.get();
      }
      st->setup = embedding_render_setup(*st->mesh, cut, st->group, st->oo);
      // One thread: the caller goes on with the weights and the assembly on the other core.
      st->setup.options.threads = 1;
    }
    st->future = std::async(std::launch::async, [st] {
      SceneRaster raster;
      if (st->render) raster = rasterize_scene(st->setup.scene, st->setup.options);
      preload_picture_fonts();
      return raster;
    });
  };
}

bool EarlyPictures::take(const TriMesh& mesh, const OrbifoldCut& cut, const EmbeddingRenderSetup** setup,
                         const SceneRaster** raster) {
  State& st = *s_;
  if (!st.started || !st.render) return false;
  if (!st.taken) {
    st.taken = true;
    try {
      st.raster = st.future.get();
      st.ok = true;
    } catch (const std::exception&) {
      st.ok = false;  // drawn again by the caller, which then reports the error
    }
  }
  if (!st.ok) return false;
  const TriMesh& m = *st.mesh;
  const bool same_mesh = &mesh == &m || (mesh.V.rows() == m.V.rows() && mesh.F.rows() == m.F.rows() &&
                                         mesh.V == m.V && mesh.F == m.F);
  if (!same_mesh) return false;
  const EmbeddingRenderSetup now = embedding_render_setup(mesh, cut, st.group, st.oo);
  if (!same_spheres(now.scene.spheres, st.setup.scene.spheres) || !same_tubes(now.scene.tubes, st.setup.scene.tubes) ||
      now.options.view_dir != st.setup.options.view_dir)
    return false;
  *setup = &st.setup;
  *raster = &st.raster;
  return true;
}

}  // namespace orb
