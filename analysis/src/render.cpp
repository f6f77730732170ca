// Pictures of a planar embedding with Cairo: PNG (image surface) and SVG (SVG surface).
//
// Layout (device units = pixels for PNG, points for SVG, y down on the device, y up in the
// picture): outer margin | title band (if a title) | drawing area | colour-bar band (if face
// values) | outer margin. The drawing area holds the bounding box of everything drawn (all mesh
// images, all tile images, the marks), scaled uniformly and centred horizontally.
//
// Speed: faces are classified once (colour bin, flipped, degenerate, NaN) and counting-sorted by
// bin. PNG: the faces are rasterized once into a class raster at the picture's resolution
// (plane_raster.h: pixel-centre sampling, what Cairo's aliased fill does) and every image of the
// tiling is stamped from it under its isometry, so the cost is one pass over the faces plus the
// pixels; the mesh edges are box-filtered lines drawn into the same pixels (draw_segments). SVG (and PNG with cairo_reference): each bin is filled as one Cairo path per group element.
#include "orbifold/analysis/render.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/plane_raster.h"
#include "orbifold/analysis/view_fit.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/progress.h"
#include "orbifold/analysis/png_encode.h"
#include "temp_file.h"

namespace orb {

bool PictureOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  if (width < 16 || width > 20000)
    return fail("picture width " + std::to_string(width) + " is outside [16, 20000]");
  if (max_edge_faces < 0) return fail("max_edge_faces must be >= 0");
  if (!std::isfinite(min_edge_pixels) || min_edge_pixels < 0)
    return fail("min_edge_pixels must be a finite number >= 0");
  if (!std::isfinite(distortion_cap) || !(distortion_cap > 1.0))
    return fail("distortion_cap must be a finite number > 1");
  if (title.size() > 1000) return fail("title is longer than 1000 characters");
  if (value_label.size() > 200) return fail("value_label is longer than 200 characters");
  if (why) why->clear();
  return true;
}

namespace {

constexpr int kBins = 256;

const ColourMap& colour_map() { return ColourMap::distortion(); }

const Rgb kFlipped{0.0, 0.0, 0.0};
const Rgb kDegenerate{1.0, 0.0, 1.0};
const Rgb kNaN{0.60, 0.60, 0.60};
const Rgb kFlat{0.74, 0.82, 0.92};
const Rgb kTile{0.08, 0.20, 0.55};
const Rgb kMark{0.0, 0.55, 0.30};
const Rgb kEdge{0.12, 0.12, 0.12};

// Images of the mesh under non-identity elements are mixed a quarter of the way to white: light
// enough to tell the embedding itself apart, dark enough to see on a nearly conformal map (whose
// faces are all near the light end of the map; half way to white made torus tilings vanish).
constexpr double kCopyFade = 0.25;
Rgb lighter(const Rgb& c) { return mix(c, Rgb{1, 1, 1}, kCopyFade); }

// Face classes: 0..kBins-1 colour bins, then the special classes. Classes are painted in this
// order, and where faces are smaller than a pixel the later class wins, so flipped faces come
// last among the fills (degenerate faces are stroked on top of everything).
constexpr int kClassFlat = kBins;
constexpr int kClassNaN = kBins + 1;
constexpr int kClassFlipped = kBins + 2;
constexpr int kClassDegenerate = kBins + 3;
constexpr int kNumClasses = kBins + 4;

Rgb class_colour(int c) {
  if (c < kBins) return colour_map().bin_colour(c);
  switch (c) {
    case kClassFlipped: return kFlipped;
    case kClassNaN: return kNaN;
    case kClassFlat: return kFlat;
    default: return kDegenerate;
  }
}

void set_rgb(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  if (alpha >= 1.0)
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
  else
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// ---------------------------------------------------------------------------------------------
// Cairo handles.

struct SurfaceDel {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDel {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDel>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDel>;

using detail::TempFile;

void check_folder(const std::string& path) { detail::check_picture_folder(path); }

// ---------------------------------------------------------------------------------------------
// Input checks and face classification.

bool finite2(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

bool is_identity(const Isometry& g) {
  return (g.A - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff() <= 1e-12 &&
         g.t.cwiseAbs().maxCoeff() <= 1e-12;
}

void check_input(const Picture& pic, const PictureOptions& opt) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("picture options: " + why);
  if ((pic.uv == nullptr) != (pic.F == nullptr))
    throw InputError("picture: uv and F must both be given (or both left empty)");
  const Eigen::Index nf = pic.F ? pic.F->rows() : 0;
  if (pic.face_value.size() != 0 && pic.face_value.size() != nf)
    throw InputError("picture: face_value has " + std::to_string(pic.face_value.size()) +
                     " entries for " + std::to_string(nf) + " faces");
  if (pic.uv) {
    const RowMat2d& uv = *pic.uv;
    const RowMat3i& F = *pic.F;
    if (uv.rows() > std::numeric_limits<int>::max() / 2 || F.rows() > std::numeric_limits<int>::max() / 4)
      throw InputError("picture: mesh too large");
    for (Eigen::Index i = 0; i < uv.rows(); ++i)
      if (!std::isfinite(uv(i, 0)) || !std::isfinite(uv(i, 1)))
        throw InputError("picture: uv row " + std::to_string(i) + " is not finite");
    const int nv = static_cast<int>(uv.rows());
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if (F(f, k) < 0 || F(f, k) >= nv)
          throw InputError("picture: face " + std::to_string(f) + " has vertex index " +
                           std::to_string(F(f, k)) + " outside [0, " + std::to_string(nv) + ")");
  }
  for (size_t i = 0; i < pic.tile.size(); ++i)
    if (!finite2(pic.tile[i])) throw InputError("picture: tile point " + std::to_string(i) + " is not finite");
  for (size_t i = 0; i < pic.marks.size(); ++i)
    if (!finite2(pic.marks[i].first)) throw InputError("picture: mark " + std::to_string(i) + " is not finite");
  for (size_t i = 0; i < pic.seams.size(); ++i)
    for (const auto& p : pic.seams[i].points)
      if (!finite2(p)) throw InputError("picture: seam " + std::to_string(i) + " has a point that is not finite");
  if (!pic.mark_colours.empty() && pic.mark_colours.size() != pic.marks.size())
    throw InputError("picture: " + std::to_string(pic.mark_colours.size()) + " mark colours for " +
                     std::to_string(pic.marks.size()) + " marks");
  for (size_t i = 0; i < pic.elements.size(); ++i) {
    const Isometry& g = pic.elements[i];
    if (!g.A.allFinite() || !g.t.allFinite())
      throw InputError("picture: group element " + std::to_string(i) + " is not finite");
  }
}

struct Classified {
  std::vector<int> order;        // faces sorted by class
  std::array<int, kNumClasses + 1> start{};  // class c holds order[start[c] .. start[c+1])
  int flipped = 0, degenerate = 0, nan = 0;
  int count(int c) const { return start[c + 1] - start[c]; }
};

Classified classify(const Picture& pic, const PictureOptions& opt) {
  Classified out;
  if (!pic.F) return out;
  const RowMat2d& uv = *pic.uv;
  const RowMat3i& F = *pic.F;
  const int nf = static_cast<int>(F.rows());
  std::vector<std::uint16_t> cls(nf);
  const bool has_value = pic.face_value.size() != 0;
  const double cap = opt.distortion_cap;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
    const Eigen::Vector2d e1 = b - a, e2 = c - a, e3 = c - b;
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    const double longest2 = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
    int k;
    if (!(std::abs(cross) > 1e-12 * longest2)) {
      k = kClassDegenerate;
    } else if (cross < 0) {
      k = kClassFlipped;
    } else if (!has_value) {
      k = kClassFlat;
    } else {
      const double v = pic.face_value[f];
      if (std::isnan(v)) {
        k = kClassNaN;
      } else {
        k = colour_map().bin(normalized(v, 1.0, cap));
      }
    }
    cls[f] = static_cast<std::uint16_t>(k);
  }
  for (int f = 0; f < nf; ++f) ++out.start[cls[f] + 1];
  for (int c = 0; c < kNumClasses; ++c) out.start[c + 1] += out.start[c];
  std::array<int, kNumClasses + 1> pos = out.start;
  out.order.resize(nf);
  for (int f = 0; f < nf; ++f) out.order[pos[cls[f]]++] = f;
  out.flipped = out.count(kClassFlipped);
  out.degenerate = out.count(kClassDegenerate);
  out.nan = out.count(kClassNaN);
  return out;
}

// Unique undirected edges as (min, max) pairs.
std::vector<std::uint64_t> unique_edges(const RowMat3i& F) {
  std::vector<std::uint64_t> e;
  e.reserve(static_cast<size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = static_cast<std::uint32_t>(F(f, k));
      const std::uint32_t v = static_cast<std::uint32_t>(F(f, (k + 1) % 3));
      if (u == v) continue;
      const std::uint64_t lo = std::min(u, v), hi = std::max(u, v);
      e.push_back(lo << 32 | hi);
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

// ---------------------------------------------------------------------------------------------
// Layout.

struct View {
  double xmin = 0, ymax = 1;   // world corner mapped to (ox, oy)
  double s = 1;                // device units per world unit
  double ox = 0, oy = 0;       // device position of (xmin, ymax)
  int width = 0, height = 0;
  double u = 1;                // line/font unit
  double font = 12;
  double margin = 0;
  double title_base = 0;       // baseline of the title
  double draw_top = 0, draw_bottom = 0;  // the drawing area between the title and colour-bar bands
  double bar_top = 0;          // top of the colour-bar band
  double dx(double x) const { return ox + s * (x - xmin); }
  double dy(double y) const { return oy + s * (ymax - y); }
};

std::vector<Isometry> elements_of(const Picture& pic) {
  if (pic.elements.empty()) return {Isometry::identity()};
  // Non-identity images first so that the embedding itself is painted on top.
  std::vector<Isometry> out;
  for (const Isometry& g : pic.elements)
    if (!is_identity(g)) out.push_back(g);
  for (const Isometry& g : pic.elements)
    if (is_identity(g)) out.push_back(g);
  return out;
}

View make_view(const Picture& pic, const PictureOptions& opt, const std::vector<Isometry>& elems,
               bool colour_bar) {
  Box2 box;
  if (pic.uv) {
    const RowMat2d& uv = *pic.uv;
    const RowMat3i& F = *pic.F;
    std::vector<char> used(uv.rows(), 0);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) used[F(f, k)] = 1;
    // The box of an image g(p) = A p + t of the used vertices: x ranges over t.x + [min, max] of
    // A.row(0) . p (the box of a rotated box would be larger). The extremes depend only on A,
    // and a group has few linear parts, so they are computed once per distinct A.
    std::vector<std::pair<Eigen::Matrix2d, Eigen::Vector4d>> extremes;  // A -> min x, max x, min y, max y
    for (const Isometry& g : elems) {
      const Eigen::Vector4d* ex = nullptr;
      for (const auto& [A, e] : extremes)
        if ((A - g.A).cwiseAbs().maxCoeff() == 0) ex = &e;
      if (!ex) {
        const double inf = std::numeric_limits<double>::infinity();
        Eigen::Vector4d e(inf, -inf, inf, -inf);
        for (Eigen::Index i = 0; i < uv.rows(); ++i) {
          if (!used[i]) continue;
          const Eigen::Vector2d q = g.A * Eigen::Vector2d(uv(i, 0), uv(i, 1));
          e[0] = std::min(e[0], q.x());
          e[1] = std::max(e[1], q.x());
          e[2] = std::min(e[2], q.y());
          e[3] = std::max(e[3], q.y());
        }
        extremes.emplace_back(g.A, e);
        ex = &extremes.back().second;
      }
      if (!((*ex)[0] <= (*ex)[1])) continue;  // no used vertex
      box.add(Eigen::Vector2d((*ex)[0] + g.t.x(), (*ex)[2] + g.t.y()));
      box.add(Eigen::Vector2d((*ex)[1] + g.t.x(), (*ex)[3] + g.t.y()));
    }
  }
  for (const Isometry& g : elems)
    for (const Eigen::Vector2d& p : pic.tile) box.add(g(p));
  for (const auto& m : pic.marks) box.add(m.first);
  box = padded_box(box);
  const double bw = box.x1 - box.x0, bh = box.y1 - box.y0;

  View v;
  v.width = opt.width;
  v.u = std::max(0.5, opt.width / 1000.0);
  v.font = std::max(10.0, 14.0 * v.u);
  v.margin = std::max(6.0, std::round(0.035 * opt.width));
  const double title_h = opt.title.empty() ? 0.0 : std::round(1.8 * v.font);
  const double bar_h = colour_bar ? std::round(3.2 * v.font) : 0.0;
  const double avail_w = std::max(1.0, opt.width - 2.0 * v.margin);
  const double max_h = std::max(1.0, std::min(4.0 * avail_w, 20000.0 - 2 * v.margin - title_h - bar_h));
  const double s = std::min(avail_w / bw, max_h / bh);
  const double draw_h = std::ceil(s * bh);
  v.height = std::max(16, static_cast<int>(std::ceil(2 * v.margin + title_h + bar_h + draw_h)));
  const ViewFit fit = fit_view(box, Box2{v.margin, v.margin + title_h, v.margin + avail_w, v.margin + title_h + draw_h});
  v.s = fit.s;
  v.xmin = fit.xmin;
  v.ymax = fit.ymax;
  v.ox = fit.ox;
  v.oy = fit.oy;
  v.draw_top = v.margin + title_h;
  v.draw_bottom = v.draw_top + draw_h;
  v.title_base = v.margin + v.font;
  v.bar_top = v.draw_bottom + 0.6 * v.font;
  return v;
}

// ---------------------------------------------------------------------------------------------
// Drawing.

struct Scene {
  const Picture* pic;
  const PictureOptions* opt;
  std::vector<Isometry> elems;
  Classified cls;
  std::vector<std::uint64_t> edges;  // empty when edges are not drawn
  View view;
  double edge_alpha = 0.5;
};

void add_triangle(cairo_t* cr, const double* P, int a, int b, int c) {
  const double ax = P[2 * a], ay = P[2 * a + 1];
  double bx = P[2 * b], by = P[2 * b + 1], cx = P[2 * c], cy = P[2 * c + 1];
  // All subpaths get the same winding, so the nonzero fill is the union of the triangles.
  if ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax) < 0) {
    std::swap(bx, cx);
    std::swap(by, cy);
  }
  cairo_move_to(cr, ax, ay);
  cairo_line_to(cr, bx, by);
  cairo_line_to(cr, cx, cy);
  cairo_close_path(cr);
}

// Device positions of the mesh's vertices under g: 2 doubles per vertex.
void device_positions(const Scene& sc, const Isometry& g, std::vector<double>& P) {
  const RowMat2d& uv = *sc.pic->uv;
  const View& v = sc.view;
  const Eigen::Index nv = uv.rows();
  P.resize(2 * static_cast<size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) {
    const Eigen::Vector2d q = g(Eigen::Vector2d(uv(i, 0), uv(i, 1)));
    P[2 * i] = v.dx(q.x());
    P[2 * i + 1] = v.dy(q.y());
  }
}

double edge_width(const View& v) { return std::max(0.6, 0.5 * v.u); }
double edge_alpha(const Scene& sc, bool full) { return full ? sc.edge_alpha : 0.8 * sc.edge_alpha; }

// The strokes of zero-area faces of one image (positions P).
void draw_degenerate_faces(cairo_t* cr, const Scene& sc, bool full, const std::vector<double>& P);

// Edge lines and the strokes of zero-area faces of one image (positions P), with Cairo.
void draw_mesh_lines(cairo_t* cr, const Scene& sc, bool full, const std::vector<double>& P) {
  const View& v = sc.view;
  if (!sc.edges.empty()) {
    cairo_new_path(cr);
    for (std::uint64_t e : sc.edges) {
      const auto a = static_cast<size_t>(e >> 32), b = static_cast<size_t>(e & 0xffffffffu);
      cairo_move_to(cr, P[2 * a], P[2 * a + 1]);
      cairo_line_to(cr, P[2 * b], P[2 * b + 1]);
    }
    cairo_set_line_width(cr, edge_width(v));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    set_rgb(cr, kEdge, edge_alpha(sc, full));
    cairo_stroke(cr);
  }
  draw_degenerate_faces(cr, sc, full, P);
}

void draw_degenerate_faces(cairo_t* cr, const Scene& sc, bool full, const std::vector<double>& P) {
  const RowMat3i& F = *sc.pic->F;
  const View& v = sc.view;
  if (sc.cls.degenerate > 0) {
    // Zero-area faces cannot be filled: stroke them (round caps make even a point visible).
    cairo_new_path(cr);
    for (int i = sc.cls.start[kClassDegenerate]; i < sc.cls.start[kClassDegenerate + 1]; ++i) {
      const int f = sc.cls.order[i];
      const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
      cairo_move_to(cr, P[2 * a], P[2 * a + 1]);
      cairo_line_to(cr, P[2 * b], P[2 * b + 1]);
      cairo_line_to(cr, P[2 * c], P[2 * c + 1]);
      cairo_close_path(cr);
    }
    cairo_set_line_width(cr, std::max(1.5, 2.0 * v.u));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    set_rgb(cr, full ? kDegenerate : lighter(kDegenerate));
    cairo_stroke(cr);
  }
}

// The reference path: each colour class filled as one Cairo path per image.
void draw_mesh_image(cairo_t* cr, const Scene& sc, const Isometry& g, bool full, bool raster,
                     std::vector<double>& P) {
  const RowMat3i& F = *sc.pic->F;
  device_positions(sc, g, P);
  // Without edge lines, antialiased neighbouring fills would leave light seams (and tiny faces
  // would wash out), so raster fills are then aliased; lines and text stay antialiased.
  const bool aliased = raster && sc.edges.empty();
  cairo_save(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  if (aliased) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int c = 0; c < kNumClasses; ++c) {
    if (c == kClassDegenerate || sc.cls.count(c) == 0) continue;
    cairo_new_path(cr);
    for (int i = sc.cls.start[c]; i < sc.cls.start[c + 1]; ++i) {
      const int f = sc.cls.order[i];
      add_triangle(cr, P.data(), F(f, 0), F(f, 1), F(f, 2));
    }
    const Rgb col = full ? class_colour(c) : lighter(class_colour(c));
    set_rgb(cr, col);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  draw_mesh_lines(cr, sc, full, P);
}

// Cairo's opaque solid fill of colour c on an RGB24 surface: each channel to 16 bits (rounded),
// then its high byte.
std::uint32_t cairo_pixel(const Rgb& c) {
  auto ch = [](double d) {
    const double x = std::clamp(d, 0.0, 1.0);
    return static_cast<std::uint32_t>(static_cast<std::uint16_t>(x * 65535.0 + 0.5) >> 8);
  };
  return 0xff000000u | ch(c.r) << 16 | ch(c.g) << 8 | ch(c.b);
}

// Faces of mean device area at least this (pixels) are rasterized in every image of a tiling;
// smaller ones are rasterized once and the images stamped from that raster. Either way the
// faces x images drawn stay below the picture's pixels / kDirectFacePixels.
constexpr double kDirectFacePixels = 4.0;

// The raster of the faces at device positions P, over their bounding box clipped to W x H.
ClassRaster rasterize_image(const Scene& sc, const std::vector<double>& P, int W, int H) {
  const RowMat3i& F = *sc.pic->F;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      x0 = std::min(x0, P[2 * i]);
      x1 = std::max(x1, P[2 * i]);
      y0 = std::min(y0, P[2 * i + 1]);
      y1 = std::max(y1, P[2 * i + 1]);
    }
  const int rx0 = std::clamp(static_cast<int>(std::floor(x0)), 0, W), ry0 = std::clamp(static_cast<int>(std::floor(y0)), 0, H);
  const int rx1 = std::clamp(static_cast<int>(std::ceil(x1)) + 1, 0, W), ry1 = std::clamp(static_cast<int>(std::ceil(y1)) + 1, 0, H);
  ClassRaster raster(rx0, ry0, rx1 - rx0, ry1 - ry0);
  const std::vector<std::int64_t> Q = fixed_positions(P.data(), static_cast<Eigen::Index>(P.size() / 2));
  for (int c = 0; c < kNumClasses; ++c) {
    if (c == kClassDegenerate || sc.cls.count(c) == 0) continue;
    rasterize_faces(raster, Q, F, sc.cls.order.data() + sc.cls.start[c], sc.cls.count(c),
                    static_cast<std::uint16_t>(c));
  }
  return raster;
}

// The default PNG path: the faces rasterized at the picture's resolution (pixel-centre samples,
// the aliased Cairo fill), the identity's raster painted exactly; a tiling's other images are
// rasterized again when the faces are large on the picture, else stamped from the identity's
// raster under the isometry conjugated into device coordinates (nearest source pixel). Each
// image's edges are then drawn into the pixels (draw_segments), its zero-area faces by Cairo.
void draw_meshes_rasterized(cairo_t* cr, const Scene& sc) {
  const RowMat3i& F = *sc.pic->F;
  const View& v = sc.view;
  cairo_surface_t* surf = cairo_get_target(cr);
  const int W = cairo_image_surface_get_width(surf), H = cairo_image_surface_get_height(surf);
  std::vector<double> P;
  device_positions(sc, Isometry::identity(), P);
  const ClassRaster raster = rasterize_image(sc, P, W, H);
  double area2 = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double* a = &P[2 * F(f, 0)];
    const double* b = &P[2 * F(f, 1)];
    const double* c = &P[2 * F(f, 2)];
    area2 += std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  const bool direct = 0.5 * area2 >= kDirectFacePixels * static_cast<double>(F.rows());
  std::vector<std::uint32_t> full(kNumClasses), light(kNumClasses);
  for (int c = 0; c < kNumClasses; ++c) {
    full[c] = cairo_pixel(class_colour(c));
    light[c] = cairo_pixel(lighter(class_colour(c)));
  }
  // Device map of g: q -> D(g(W(q))), W the inverse of the view's world -> device map D.
  const Eigen::Matrix2d S = Eigen::Vector2d(v.s, -v.s).asDiagonal();
  const Eigen::Matrix2d Si = Eigen::Vector2d(1 / v.s, -1 / v.s).asDiagonal();
  const Eigen::Vector2d o(v.ox, v.oy), corner(v.xmin, v.ymax);
  for (size_t i = 0; i < sc.elems.size(); ++i) {
    const Isometry& g = sc.elems[i];
    const bool id = is_identity(g);
    const bool lines = !sc.edges.empty() || sc.cls.degenerate > 0;
    if (!id && (direct || lines)) device_positions(sc, g, P);
    if (id) device_positions(sc, Isometry::identity(), P);
    cairo_surface_flush(surf);
    auto* pixels = reinterpret_cast<std::uint32_t*>(cairo_image_surface_get_data(surf));
    const int stride = cairo_image_surface_get_stride(surf) / 4;
    if (id) {
      stamp_raster(raster, DeviceMap{}, full.data(), pixels, stride, W, H);
    } else if (direct) {
      stamp_raster(rasterize_image(sc, P, W, H), DeviceMap{}, light.data(), pixels, stride, W, H);
    } else {
      DeviceMap m;
      m.A = S * g.A * Si;
      m.t = o + S * (g.A * (corner - Si * o) + g.t - corner);
      stamp_raster(raster, m, light.data(), pixels, stride, W, H, true);
    }
    // The edges as box-filtered lines into the pixels (plane_raster.h: the look of Cairo's
    // stroke of them, at a fraction of its cost), the zero-area faces stroked by Cairo.
    if (!sc.edges.empty())
      draw_segments(P.data(), sc.edges.data(), sc.edges.size(), edge_width(v), cairo_pixel(kEdge) & 0xffffffu,
                    edge_alpha(sc, id), pixels, stride, W, H);
    cairo_surface_mark_dirty(surf);
    if (sc.cls.degenerate > 0) draw_degenerate_faces(cr, sc, id, P);
    progress_fraction(double(i + 1) / double(sc.elems.size()));
  }
}

void draw_tile(cairo_t* cr, const Scene& sc, const Isometry& g, bool full) {
  const auto& tile = sc.pic->tile;
  if (tile.size() < 2) return;
  const View& v = sc.view;
  cairo_new_path(cr);
  for (size_t i = 0; i < tile.size(); ++i) {
    const Eigen::Vector2d q = g(tile[i]);
    if (i == 0)
      cairo_move_to(cr, v.dx(q.x()), v.dy(q.y()));
    else
      cairo_line_to(cr, v.dx(q.x()), v.dy(q.y()));
  }
  cairo_close_path(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, full ? std::max(2.5, 3.0 * v.u) : std::max(1.0, 1.2 * v.u));
  set_rgb(cr, kTile, full ? 1.0 : 0.6);
  cairo_stroke(cr);
}

// Seams: a white under-stroke and the colour on top, so they read over any face colour.
void draw_seams(cairo_t* cr, const Scene& sc, const Isometry& g, bool full) {
  const View& v = sc.view;
  const double w = full ? std::max(2.0, 3.0 * v.u) : std::max(0.8, 1.1 * v.u);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (int pass = 0; pass < 2; ++pass)
    for (const Polyline2& pl : sc.pic->seams) {
      if (pl.points.size() < 2) continue;
      cairo_new_path(cr);
      for (size_t i = 0; i < pl.points.size(); ++i) {
        const Eigen::Vector2d q = g(pl.points[i]);
        if (i == 0)
          cairo_move_to(cr, v.dx(q.x()), v.dy(q.y()));
        else
          cairo_line_to(cr, v.dx(q.x()), v.dy(q.y()));
      }
      if (pass == 0) {
        cairo_set_source_rgba(cr, 1, 1, 1, full ? 0.9 : 0.6);
        cairo_set_line_width(cr, w + std::max(1.0, 1.5 * v.u));
      } else {
        set_rgb(cr, pl.colour, full ? 1.0 : 0.85);
        cairo_set_line_width(cr, w);
      }
      cairo_stroke(cr);
    }
}

// Text with a thin white halo so it stays readable over any face colour.
void halo_text(cairo_t* cr, double x, double y, const std::string& text, const View& v) {
  cairo_move_to(cr, x, y);
  cairo_text_path(cr, text.c_str());
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, std::max(1.5, 2.5 * v.u));
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
  cairo_move_to(cr, x, y);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_show_text(cr, text.c_str());
}

void draw_marks(cairo_t* cr, const Scene& sc) {
  const View& v = sc.view;
  const double r = std::max(3.0, 5.0 * v.u);
  cairo_set_font_size(cr, v.font);
  for (size_t k = 0; k < sc.pic->marks.size(); ++k) {
    const auto& m = sc.pic->marks[k];
    const double x = v.dx(m.first.x()), y = v.dy(m.first.y());
    cairo_new_path(cr);
    cairo_arc(cr, x, y, r, 0, 2 * 3.14159265358979323846);
    set_rgb(cr, sc.pic->mark_colours.empty() ? Rgb{1, 1, 1} : sc.pic->mark_colours[k]);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, std::max(1.2, 1.8 * v.u));
    set_rgb(cr, sc.pic->mark_colours.empty() ? kMark : Rgb{0.1, 0.1, 0.1});
    cairo_stroke(cr);
    if (m.second.empty()) continue;
    // Beside the mark, never in the title band or the colour-bar band (nor off the picture).
    cairo_text_extents_t ext;
    cairo_text_extents(cr, m.second.c_str(), &ext);
    const Box2 area{2.0, v.draw_top, v.width - 2.0, v.draw_bottom + 0.5 * v.font};
    const Box2 at = place_label(x, y, ext.x_advance, v.font, 1.6 * r, area);
    const double tx = at.x0, ty = at.y1 - 0.2 * v.font;  // baseline a little above the box bottom
    halo_text(cr, tx, ty, m.second, v);
  }
}

std::string fmt_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

void draw_colour_bar(cairo_t* cr, const Scene& sc) {
  const View& v = sc.view;
  const double cap = sc.opt->distortion_cap;
  const double x0 = v.margin, y0 = v.bar_top;
  const double bw = std::max(40.0, std::min(260.0 * v.u, 0.4 * v.width)), bh = 0.9 * v.font;
  cairo_pattern_t* grad = cairo_pattern_create_linear(x0, 0, x0 + bw, 0);
  for (int i = 0; i <= 16; ++i) {
    const Rgb c = colour_map().at(i / 16.0);
    cairo_pattern_add_color_stop_rgb(grad, i / 16.0, c.r, c.g, c.b);
  }
  cairo_new_path(cr);
  cairo_rectangle(cr, x0, y0, bw, bh);
  cairo_set_source(cr, grad);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(grad);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, std::max(0.5, 0.6 * v.u));
  cairo_stroke(cr);

  cairo_set_font_size(cr, 0.85 * v.font);
  cairo_set_source_rgb(cr, 0, 0, 0);
  const double ty = y0 + bh + 1.0 * v.font;
  const std::string lo = "1", mid = fmt_number(0.5 * (1 + cap)), hi = ">= " + fmt_number(cap);
  cairo_text_extents_t ext;
  cairo_move_to(cr, x0, ty);
  cairo_show_text(cr, lo.c_str());
  cairo_text_extents(cr, mid.c_str(), &ext);
  cairo_move_to(cr, x0 + 0.5 * bw - 0.5 * ext.x_advance, ty);
  cairo_show_text(cr, mid.c_str());
  cairo_text_extents(cr, hi.c_str(), &ext);
  cairo_move_to(cr, x0 + bw - ext.x_advance, ty);
  cairo_show_text(cr, hi.c_str());

  // What the colours measure, right of the bar; then swatches for the special classes that occur.
  double x = x0 + bw + 1.2 * v.font;
  if (!sc.opt->value_label.empty()) {
    cairo_move_to(cr, x, y0 + bh);
    cairo_show_text(cr, sc.opt->value_label.c_str());
    cairo_text_extents(cr, sc.opt->value_label.c_str(), &ext);
    x += ext.x_advance + 1.2 * v.font;
  }
  auto swatch = [&](const Rgb& c, const std::string& label) {
    if (x + 2 * v.font > v.width) return;
    cairo_new_path(cr);
    cairo_rectangle(cr, x, y0, bh, bh);
    set_rgb(cr, c);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + bh + 0.3 * v.font, y0 + bh);
    cairo_show_text(cr, label.c_str());
    cairo_text_extents(cr, label.c_str(), &ext);
    x += bh + 0.3 * v.font + ext.x_advance + v.font;
  };
  if (sc.cls.flipped) swatch(kFlipped, "flipped " + std::to_string(sc.cls.flipped));
  if (sc.cls.degenerate) swatch(kDegenerate, "degenerate " + std::to_string(sc.cls.degenerate));
  if (sc.cls.nan) swatch(kNaN, "NaN " + std::to_string(sc.cls.nan));
}

constexpr const char* kFontFamily = "sans-serif";  // Cairo's toy font of every text

// mesh == false: neither the white background nor the mesh (the SVG writes them itself).
void draw_scene(cairo_t* cr, const Scene& sc, bool raster, bool mesh = true) {
  const View& v = sc.view;
  if (mesh) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  if (mesh && sc.pic->F && sc.pic->F->rows() > 0) {
    if (raster && !sc.opt->cairo_reference) {
      draw_meshes_rasterized(cr, sc);
    } else {
      std::vector<double> P;
      for (size_t i = 0; i < sc.elems.size(); ++i) {
        draw_mesh_image(cr, sc, sc.elems[i], is_identity(sc.elems[i]), raster, P);
        progress_fraction(double(i + 1) / double(sc.elems.size()));
      }
    }
  }
  for (const Isometry& g : sc.elems)
    if (!is_identity(g)) draw_tile(cr, sc, g, false);
  for (const Isometry& g : sc.elems)
    if (!is_identity(g)) draw_seams(cr, sc, g, false);
  for (const Isometry& g : sc.elems)
    if (is_identity(g)) draw_tile(cr, sc, g, true);
  for (const Isometry& g : sc.elems)
    if (is_identity(g)) draw_seams(cr, sc, g, true);
  draw_marks(cr, sc);
  if (sc.pic->face_value.size() != 0) draw_colour_bar(cr, sc);
  if (!sc.opt->title.empty()) {
    cairo_set_font_size(cr, v.font);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, v.margin, v.title_base);
    cairo_show_text(cr, sc.opt->title.c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// SVG: the background and the mesh (fills, edges, zero-area faces: what grows with the faces)
// written directly, everything else drawn by Cairo's SVG surface into the same document.

// x to 1/100 device unit (far below what a viewer shows), trailing zeros dropped: the digits of
// the rounded integer x * 100. Precondition: |x| < 1e15.
void put_number(std::string& out, double x) {
  long long v = std::llround(x * 100);
  char buf[32];
  char* e = buf + sizeof buf;
  char* p = e;
  const bool neg = v < 0;
  if (neg) v = -v;
  const int frac = static_cast<int>(v % 100);
  if (frac != 0) {
    if (frac % 10 != 0) *--p = static_cast<char>('0' + frac % 10);
    *--p = static_cast<char>('0' + frac / 10);
    *--p = '.';
  }
  long long ip = v / 100;
  do {
    *--p = static_cast<char>('0' + ip % 10);
    ip /= 10;
  } while (ip != 0);
  if (neg) *--p = '-';
  out.append(p, e);
}

void put_point(std::string& out, char cmd, const double* p) {
  out += cmd;
  put_number(out, p[0]);
  out += ' ';
  put_number(out, p[1]);
}

std::string svg_colour(const Rgb& c) {
  auto ch = [](double d) { return static_cast<int>(std::lround(255 * std::clamp(d, 0.0, 1.0))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return buf;
}

// The <g> of the background and every image's fills, edges and zero-area faces, in draw_scene's
// order (the identity last).
std::string svg_mesh(const Scene& sc) {
  const View& v = sc.view;
  std::string out;
  out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(v.width) + "\" height=\"" + std::to_string(v.height) +
         "\" fill=\"#ffffff\"/>\n";
  if (!sc.pic->F || sc.pic->F->rows() == 0) return out;
  const RowMat3i& F = *sc.pic->F;
  const size_t per_image = static_cast<size_t>(F.rows()) * 40 + sc.edges.size() * 28 + 1024;
  out.reserve(out.size() + per_image * sc.elems.size());
  std::vector<double> P;
  char num[64];
  for (const Isometry& g : sc.elems) {
    const bool full = is_identity(g);
    device_positions(sc, g, P);
    out += "<g stroke=\"none\" fill-rule=\"nonzero\">\n";
    for (int c = 0; c < kNumClasses; ++c) {
      if (c == kClassDegenerate || sc.cls.count(c) == 0) continue;
      out += "<path fill=\"" + svg_colour(full ? class_colour(c) : lighter(class_colour(c))) + "\" d=\"";
      for (int i = sc.cls.start[c]; i < sc.cls.start[c + 1]; ++i) {
        const int f = sc.cls.order[i];
        const double* a = &P[2 * F(f, 0)];
        const double* b = &P[2 * F(f, 1)];
        const double* cc = &P[2 * F(f, 2)];
        // One winding for all, so the nonzero fill is the union of the triangles.
        if ((b[0] - a[0]) * (cc[1] - a[1]) - (b[1] - a[1]) * (cc[0] - a[0]) < 0) std::swap(b, cc);
        put_point(out, 'M', a);
        put_point(out, 'L', b);
        put_point(out, 'L', cc);
        out += 'Z';
      }
      out += "\"/>\n";
    }
    out += "</g>\n";
    if (!sc.edges.empty()) {
      std::snprintf(num, sizeof num, "%.4g", edge_alpha(sc, full));
      out += "<path fill=\"none\" stroke=\"" + svg_colour(kEdge) + "\" stroke-opacity=\"" + num + "\" stroke-width=\"";
      put_number(out, edge_width(v));
      out += "\" stroke-linecap=\"butt\" d=\"";
      for (std::uint64_t e : sc.edges) {
        put_point(out, 'M', &P[2 * static_cast<size_t>(e >> 32)]);
        put_point(out, 'L', &P[2 * static_cast<size_t>(e & 0xffffffffu)]);
      }
      out += "\"/>\n";
    }
    if (sc.cls.degenerate > 0) {
      out += "<path fill=\"none\" stroke=\"" + svg_colour(full ? kDegenerate : lighter(kDegenerate)) + "\" stroke-width=\"";
      put_number(out, std::max(1.5, 2.0 * v.u));
      out += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
      for (int i = sc.cls.start[kClassDegenerate]; i < sc.cls.start[kClassDegenerate + 1]; ++i) {
        const int f = sc.cls.order[i];
        put_point(out, 'M', &P[2 * F(f, 0)]);
        put_point(out, 'L', &P[2 * F(f, 1)]);
        put_point(out, 'L', &P[2 * F(f, 2)]);
        out += 'Z';
      }
      out += "\"/>\n";
    }
  }
  return out;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// The SVG document: Cairo's drawing of the title, tile, seams, marks and colour bar, with the
// mesh inserted first into its surface group (so it lies under them, as in the PNG).
std::string svg_document(const Scene& sc, const std::string& path);

void check_cairo(cairo_status_t st, const std::string& what, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw IOError("cannot write " + path + ": " + what + ": " + cairo_status_to_string(st));
}

std::string svg_document(const Scene& sc, const std::string& path) {
  std::string doc;
  {
    SurfacePtr surf(cairo_svg_surface_create_for_stream(append_to_string, &doc, sc.view.width, sc.view.height));
    check_cairo(cairo_surface_status(surf.get()), "SVG surface", path);
    {
      ContextPtr cr(cairo_create(surf.get()));
      draw_scene(cr.get(), sc, false, false);
      check_cairo(cairo_status(cr.get()), "drawing", path);
    }
    cairo_surface_finish(surf.get());
    check_cairo(cairo_surface_status(surf.get()), "SVG", path);
  }
  // Cairo draws into <g id="surfaceN">; the mesh goes first inside it.
  const size_t g = doc.find("<g id=\"surface");
  const size_t at = g == std::string::npos ? std::string::npos : doc.find('>', g);
  ORB_ASSERT(at != std::string::npos, "SVG picture: Cairo's document has no surface group");
  doc.insert(at + 1, "\n" + svg_mesh(sc));
  return doc;
}

}  // namespace

void preload_picture_fonts() {
  SurfacePtr surf(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 16, 16));
  ContextPtr cr(cairo_create(surf.get()));
  cairo_select_font_face(cr.get(), kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), 12);
  cairo_move_to(cr.get(), 0, 12);
  cairo_show_text(cr.get(), "0123456789.");
}

void write_picture(const Picture& pic, const PictureOptions& opt, const std::string& png_path,
                   const std::string& svg_path) {
  check_input(pic, opt);
  if (png_path.empty() && svg_path.empty()) return;
  if (!png_path.empty()) check_folder(png_path);
  if (!svg_path.empty()) check_folder(svg_path);

  Scene sc;
  sc.pic = &pic;
  sc.opt = &opt;
  sc.elems = elements_of(pic);
  sc.cls = classify(pic, opt);
  sc.view = make_view(pic, opt, sc.elems, pic.face_value.size() != 0);
  // Edges shorter than a few pixels are not drawn one by one (they would only tint the fills
  // grey): estimated from the first edge of a sample of faces before any edge list is built.
  auto long_enough = [&] {
    const RowMat2d& uv = *pic.uv;
    const RowMat3i& F = *pic.F;
    const Eigen::Index step = std::max<Eigen::Index>(1, F.rows() / 4096);
    double len = 0;
    long n = 0;
    for (Eigen::Index f = 0; f < F.rows(); f += step, ++n) len += (uv.row(F(f, 0)) - uv.row(F(f, 1))).norm();
    return sc.view.s * len / std::max(1L, n) >= opt.min_edge_pixels;
  };
  if (pic.F && opt.draw_edges && pic.F->rows() > 0 && pic.F->rows() <= opt.max_edge_faces && long_enough()) {
    sc.edges = unique_edges(*pic.F);
    // Fade the lines when edges get short on the device, so dense meshes do not turn grey.
    const RowMat2d& uv = *pic.uv;
    double len = 0;
    const size_t step = std::max<size_t>(1, sc.edges.size() / 4096);
    size_t n = 0;
    for (size_t i = 0; i < sc.edges.size(); i += step, ++n)
      len += (uv.row(sc.edges[i] >> 32) - uv.row(sc.edges[i] & 0xffffffffu)).norm();
    const double mean_px = n ? sc.view.s * len / n : 0.0;
    sc.edge_alpha = std::clamp(0.08 * mean_px, 0.1, 0.6);
  }

  // Both files are rendered to temporary names first and only renamed once both are complete.
  std::unique_ptr<TempFile> png_tmp, svg_tmp;
  if (!png_path.empty()) {
    png_tmp = std::make_unique<TempFile>(png_path);
    SurfacePtr surf(cairo_image_surface_create(CAIRO_FORMAT_RGB24, sc.view.width, sc.view.height));
    check_cairo(cairo_surface_status(surf.get()), "image surface", png_path);
    {
      ContextPtr cr(cairo_create(surf.get()));
      draw_scene(cr.get(), sc, true);
      check_cairo(cairo_status(cr.get()), "drawing", png_path);
    }
    cairo_surface_flush(surf.get());
    if (opt.cairo_reference)
      check_cairo(cairo_surface_write_to_png(surf.get(), png_tmp->tmp().c_str()), "PNG", png_path);
    else
      detail::write_png_rgb(png_tmp->tmp(), png_path,
                            reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(surf.get())),
                            cairo_image_surface_get_stride(surf.get()) / 4, sc.view.width, sc.view.height);
  }
  if (!svg_path.empty()) {
    svg_tmp = std::make_unique<TempFile>(svg_path);
    if (opt.cairo_reference) {
      SurfacePtr surf(cairo_svg_surface_create(svg_tmp->tmp().c_str(), sc.view.width, sc.view.height));
      check_cairo(cairo_surface_status(surf.get()), "SVG surface", svg_path);
      {
        ContextPtr cr(cairo_create(surf.get()));
        draw_scene(cr.get(), sc, false);
        check_cairo(cairo_status(cr.get()), "drawing", svg_path);
      }
      cairo_surface_finish(surf.get());
      check_cairo(cairo_surface_status(surf.get()), "SVG", svg_path);
    } else {
      detail::write_file_bytes(svg_tmp->tmp(), svg_path, svg_document(sc, svg_path));
    }
  }
  if (png_tmp) png_tmp->commit();
  if (svg_tmp) svg_tmp->commit();
}

}  // namespace orb
