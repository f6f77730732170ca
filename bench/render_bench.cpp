// orbifold_render_bench: wall time of the 3D rasterizer (analysis/render3d.h) on generated
// icospheres from 20K to 1.3M faces, coloured by a per-face value, with marks and a cut tube,
// at 1200 x 900 pixels and supersample 2 and 3 (render_scene, both sides of every face drawn);
// then "embed": what orbifold embed does for render.png and render_uv.png (closed_surface, one
// raster shaded by the face values and by a UV checkerboard, both PNGs encoded, supersample 2). Prints one JSON object per case; the median of `--reps` runs
// (default 3) after one warm-up, wall and CPU (all threads) seconds. Usage: orbifold_render_bench [--reps N] [--max-level L]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>
#include <sys/resource.h>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/png_encode.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/generators.h"

// CPU seconds of the process (all threads): on a loaded machine wall time mostly measures waiting.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  int reps = 3, max_level = 8;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--max-level")) max_level = std::atoi(argv[++i]);
  }
  using Clock = std::chrono::steady_clock;
  for (int level = 5; level <= max_level; ++level) {
    const orb::TriMesh m = orb::make_icosphere(level, 0.2);
    Eigen::VectorXd val(m.num_faces());
    for (int f = 0; f < m.num_faces(); ++f) val[f] = 1.0 + 2.0 * std::abs(m.V(m.F(f, 0), 1));
    orb::Scene3d s;
    s.V = &m.V;
    s.F = &m.F;
    s.face_value = val;
    for (int k = 0; k < 3; ++k) s.spheres.push_back({Eigen::Vector3d(m.V.row(k * 7)), 0.04, orb::mark_colour(k)});
    orb::Tube3 cut;
    cut.radius = 0.01;
    cut.colour = orb::seam_colour(0);
    for (int i = 0; i <= 200; ++i) {
      const double t = 3.14159265358979 * i / 200;
      cut.points.emplace_back(std::sin(t), std::cos(t), 0.0);
    }
    s.tubes.push_back(cut);
    // The embed outputs' pair: one raster, two shadings, two PNGs.
    {
      orb::RowMat2d uv(m.num_vertices(), 2);
      for (int i = 0; i < m.num_vertices(); ++i) uv.row(i) << m.V(i, 0) + 0.3 * m.V(i, 2), m.V(i, 1) - 0.3 * m.V(i, 2);
      orb::Render3dOptions o;
      o.supersample = 2;  // application_view's
      o.closed_surface = true;
      orb::Scene3d uvs = s;
      uvs.face_value.resize(0);
      uvs.uv = &uv;
      uvs.uv_faces = &m.F;
      auto pair = [&] {
        const orb::SceneRaster raster = orb::rasterize_scene(s, o);
        const orb::Image a = orb::shade_scene(raster, s, o);
        const std::string pa = orb::detail::encode_png_rgb8(a.rgb.data(), a.width, a.height);
        const orb::Image b = orb::shade_scene(raster, uvs, o);
        const std::string pb = orb::detail::encode_png_rgb8(b.rgb.data(), b.width, b.height);
        return pa.size() + pb.size();
      };
      pair();  // warm-up
      std::vector<double> t, c;
      size_t bytes = 0;
      for (int r = 0; r < reps; ++r) {
        const auto t0 = Clock::now();
        const double c0 = cpu_seconds();
        bytes = pair();
        t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        c.push_back(cpu_seconds() - c0);
      }
      std::sort(t.begin(), t.end());
      std::sort(c.begin(), c.end());
      std::printf("{\"faces\": %d, \"case\": \"embed: render.png + render_uv.png\", \"supersample\": %d, "
                  "\"median_s\": %.4f, \"min_s\": %.4f, \"median_cpu_s\": %.4f, \"png_bytes\": %zu}\n",
                  m.num_faces(), o.supersample, t[t.size() / 2], t.front(), c[c.size() / 2], bytes);
      std::fflush(stdout);
    }
    for (int ss : {2, 3}) {
      orb::Render3dOptions o;
      o.supersample = ss;
      orb::render_scene(s, o);  // warm-up
      std::vector<double> t, c;
      for (int r = 0; r < reps; ++r) {
        const auto t0 = Clock::now();
        const double c0 = cpu_seconds();
        const orb::Image img = orb::render_scene(s, o);
        t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        c.push_back(cpu_seconds() - c0);
        if (img.rgb.empty()) return 1;
      }
      std::sort(t.begin(), t.end());
      std::sort(c.begin(), c.end());
      std::printf("{\"faces\": %d, \"width\": %d, \"height\": %d, \"supersample\": %d, \"threads\": %u, "
                  "\"median_s\": %.4f, \"min_s\": %.4f, \"median_cpu_s\": %.4f}\n",
                  m.num_faces(), o.width, o.height, ss, std::min(8u, std::thread::hardware_concurrency()),
                  t[t.size() / 2], t.front(), c[c.size() / 2]);
      std::fflush(stdout);
    }
  }
  return 0;
}
