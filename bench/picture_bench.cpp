// orbifold_picture_bench: the plane pictures of `orbifold embed` (tile.png, tiling.png;
// analysis/render.h) drawn the old way (cairo_reference: one Cairo path per colour class and image)
// and the new way (faces rasterized once at the picture's resolution, the tiling's images stamped
// from that raster), both in the same run, on warped grids in the 442 tile (20K-1.3M faces,
// 37 images in the tiling), 1200 pixels wide. Prints one JSON object per case: median wall and
// CPU seconds of write_picture (drawing + PNG encoding) over `--reps` after a warm-up, and the
// fraction of pixels where the two PNGs agree; the old path only up to --old-max faces x images
// (default 1.5M). Each case with the default edge rule and with fills only (draw_edges off);
// up to 200K faces also tile.svg, new (the mesh written directly) and old (all Cairo).
// Usage: orbifold_picture_bench [--reps N] [--sizes 100,200,...] [--old-max FACE_IMAGES] [--out DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>
#include <unistd.h>

#include <cairo.h>

#include "orbifold/analysis/image.h"
#include "orbifold/analysis/render.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/warped_grid.h"
#include "orbifold/groups/group.h"
#include "orbifold/groups/group_elements.h"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The warped grid of core/warped_grid.h; a value per cell, the second face of a cell 2% above the first.
void warped_grid(int n, orb::RowMat2d& uv, orb::RowMat3i& F, Eigen::VectorXd& val) {
  orb::make_warped_grid(n, uv, F);
  val.resize(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d c = orb::warped_grid_cell_centre(n, f);
    val[f] = (1.0 + 2.2 * std::abs(std::sin(3 * c.x()) * std::cos(5 * c.y()))) * (f % 2 ? 1.02 : 1.0);
  }
}

struct Png {
  int w = 0, h = 0;
  std::vector<std::uint32_t> px;
};

/// The PNG as 0xRRGGBB pixels, read by the library's read_png (throws IOError if unreadable).
Png load(const std::string& path) {
  const orb::Image im = orb::read_png(path);
  Png p;
  p.w = im.width;
  p.h = im.height;
  p.px.reserve(im.rgb.size() / 3);
  for (size_t i = 0; i + 2 < im.rgb.size(); i += 3)
    p.px.push_back(std::uint32_t(im.rgb[i]) << 16 | std::uint32_t(im.rgb[i + 1]) << 8 | im.rgb[i + 2]);
  return p;
}

double agreement(const Png& a, const Png& b) {
  if (a.w != b.w || a.h != b.h || a.px.empty()) return 0;
  long same = 0;
  for (size_t i = 0; i < a.px.size(); ++i) same += a.px[i] == b.px[i];
  return double(same) / double(a.px.size());
}

struct Timing {
  double wall = 0, cpu = 0;
};

Timing measure(int reps, const std::function<void()>& fn) {
  fn();  // warm-up
  std::vector<double> w, c;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    fn();
    w.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    c.push_back(cpu_seconds() - c0);
  }
  std::sort(w.begin(), w.end());
  std::sort(c.begin(), c.end());
  return {w[w.size() / 2], c[c.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  int reps = 3;
  long old_max = 1500000;
  std::vector<int> sizes = {100, 200, 405, 810};  // 20K, 80K, 328K, 1.31M faces
  std::string out = (std::filesystem::temp_directory_path() / ("orb_picture_bench." + std::to_string(getpid()))).string();
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--old-max")) old_max = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--out")) out = argv[++i];
    else if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) sizes.push_back(std::atoi(t.c_str()));
    }
  }
  std::filesystem::create_directories(out);
  const orb::Tile& tile = orb::find_group("442").tiles[0];
  double diam = 0;
  for (const auto& a : tile.vertices)
    for (const auto& b : tile.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
  const std::vector<orb::Isometry> elements = orb::group_elements_near(tile, 1.25 * diam);
  for (int n : sizes) {
    orb::RowMat2d uv;
    orb::RowMat3i F;
    Eigen::VectorXd val;
    warped_grid(n, uv, F, val);
    for (const bool tiling : {false, true})
    for (const bool edges : {true, false}) {
      orb::Picture pic;
      pic.uv = &uv;
      pic.F = &F;
      pic.face_value = val;
      for (const auto& v : tile.vertices) pic.tile.push_back(v.pos);
      if (tiling) pic.elements = elements;
      const std::string stem = out + "/" + (tiling ? "tiling_" : "tile_") + std::to_string(F.rows()) + (edges ? "" : "_fills");
      orb::PictureOptions po;
      po.width = 1200;
      po.draw_edges = edges;
      const Timing tn = measure(reps, [&] { orb::write_picture(pic, po, stem + "_new.png", ""); });
      const long drawn = static_cast<long>(F.rows()) * (tiling ? static_cast<long>(elements.size()) : 1);
      Timing to{-1, -1};
      double agree = -1;
      if (drawn <= old_max) {
        po.cairo_reference = true;
        to = measure(tiling ? 1 : reps, [&] { orb::write_picture(pic, po, stem + "_old.png", ""); });
        agree = agreement(load(stem + "_old.png"), load(stem + "_new.png"));
      }
      std::printf("{\"picture\": \"%s\", \"edges\": %s, \"faces\": %ld, \"images\": %zu, \"new_wall_s\": %.4f, \"new_cpu_s\": %.4f, "
                  "\"old_wall_s\": %.4f, \"old_cpu_s\": %.4f, \"pixels_equal\": %.5f}\n",
                  tiling ? "tiling" : "tile", edges ? "true" : "false", static_cast<long>(F.rows()), tiling ? elements.size() : size_t{1},
                  tn.wall, tn.cpu, to.wall, to.cpu, agree);
      std::fflush(stdout);
      // tile.svg (within the SVG face budget): the mesh written by orbifold into Cairo's
      // document of the rest, against Cairo's drawing of the whole picture; MB per CPU second.
      if (!tiling && edges && F.rows() <= 200000) {
        po.cairo_reference = false;
        const Timing sn = measure(reps, [&] { orb::write_picture(pic, po, "", stem + "_new.svg"); });
        po.cairo_reference = true;
        const Timing so = measure(reps, [&] { orb::write_picture(pic, po, "", stem + "_old.svg"); });
        const double mb_new = std::filesystem::file_size(stem + "_new.svg") / 1e6;
        const double mb_old = std::filesystem::file_size(stem + "_old.svg") / 1e6;
        std::printf("{\"picture\": \"tile.svg\", \"faces\": %ld, \"new_wall_s\": %.4f, \"new_cpu_s\": %.4f, \"new_mb\": %.2f, "
                    "\"new_mb_per_cpu_s\": %.0f, \"old_wall_s\": %.4f, \"old_cpu_s\": %.4f, \"old_mb\": %.2f}\n",
                    static_cast<long>(F.rows()), sn.wall, sn.cpu, mb_new, mb_new / std::max(1e-9, sn.cpu), so.wall, so.cpu,
                    mb_old);
        std::fflush(stdout);
      }
    }
  }
  std::error_code ec;
  if (!getenv("ORB_KEEP_PICTURES")) std::filesystem::remove_all(out, ec);
  return 0;
}
