// render.png / render_uv.png of an embedding and their raster drawn while it is solved
// (experiments/embedding_render.h).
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

struct EarlyRender::State {
  const TriMesh* input = nullptr;
  WallpaperGroup group;
  OutputOptions oo;
  bool started = false;
  std::unique_ptr<TriMesh> own_mesh;  // the refined mesh (the hook's is valid during the call only)
  const TriMesh* mesh = nullptr;      // input or own_mesh
  EmbeddingRenderSetup setup;
  std::future<SceneRaster> future;
  SceneRaster raster;
  bool taken = false, ok = false;
};

EarlyRender::EarlyRender(const TriMesh& input, const WallpaperGroup& g, const OutputOptions& oo)
    : s_(std::make_unique<State>()) {
  s_->input = &input;
  s_->group = g;
  s_->oo = oo;
}

EarlyRender::~EarlyRender() {
  if (s_ && s_->future.valid()) s_->future.wait();
}

CutReadyHook EarlyRender::hook() {
  State* st = s_.get();
  return [st](const TriMesh& mesh, const OrbifoldCut& cut) {
    if (st->started || !draws_render(st->oo, mesh.num_faces())) return;
    st->started = true;
    if (&mesh == st->input) {
      st->mesh = st->input;
    } else {
      st->own_mesh = std::make_unique<TriMesh>(mesh);
      st->mesh = st->own_mesh.get();
    }
    st->setup = embedding_render_setup(*st->mesh, cut, st->group, st->oo);
    // One thread: the caller goes on with the weights and the assembly on the other core.
    st->setup.options.threads = 1;
    st->future = std::async(std::launch::async, [st] { return rasterize_scene(st->setup.scene, st->setup.options); });
  };
}

bool EarlyRender::take(const TriMesh& mesh, const OrbifoldCut& cut, const EmbeddingRenderSetup** setup,
                       const SceneRaster** raster) {
  State& st = *s_;
  if (!st.started) return false;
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
