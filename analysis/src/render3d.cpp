// The 3D rasterizer: project, rasterize into a supersampled depth + triangle-id buffer, then shade
// each sample from its triangle and box-filter down to pixels.
//
// Rasterization: sample centres at (i + 0.5, j + 0.5) of the supersampled grid, edge functions
// with a top-left rule (a sample on an edge shared by two triangles is covered exactly once), the
// depth key interpolated affinely in screen space (1/z for a pinhole camera, C - z orthographic:
// larger is nearer). Triangles are taken in both orientations (no back-face culling); ties in
// depth keep the first triangle drawn. The screen is split into row bands that threads take from
// a counter; every band sees the triangles in the same order, so the image does not depend on the
// thread count. Shading is deferred: a sample's colour is computed once from its triangle id, with
// perspective-correct barycentrics for interpolated values and UVs.
#include "orbifold/analysis/render3d.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <thread>

#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"

namespace orb {

namespace {
constexpr double kPi = 3.14159265358979323846;
bool finite3(const Eigen::Vector3d& p) { return p.allFinite(); }
}  // namespace

bool Camera::valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!finite3(eye) || !finite3(target) || !finite3(up)) return fail("camera: eye, target and up must be finite");
  const Eigen::Vector3d d = target - eye;
  if (!(d.norm() > 0)) return fail("camera: eye and target coincide");
  if (!(d.normalized().cross(up).norm() > 1e-9 * up.norm())) return fail("camera: up is parallel to the view direction");
  if (!(fov_deg >= 0 && fov_deg < 120)) return fail("camera: fov_deg must be in [0, 120)");
  if (fov_deg == 0 && !(ortho_height > 0 && std::isfinite(ortho_height)))
    return fail("camera: ortho_height must be a finite number > 0");
  if (why) why->clear();
  return true;
}

bool Render3dOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (width < 8 || width > 16000 || height < 8 || height > 16000)
    return fail("render size " + std::to_string(width) + " x " + std::to_string(height) + " is outside [8, 16000]");
  if (supersample < 1 || supersample > 8) return fail("supersample must be in [1, 8]");
  if (static_cast<double>(width) * height * supersample * supersample > 4.0e8)
    return fail("render size x supersample^2 is above 4e8 samples");
  if (!std::isfinite(azimuth_deg) || !std::isfinite(elevation_deg)) return fail("azimuth/elevation must be finite");
  if (!view_dir.allFinite()) return fail("view_dir must be finite");
  if (!(fov_deg >= 0 && fov_deg < 120)) return fail("fov_deg must be in [0, 120)");
  if (!auto_camera && !camera.valid(why)) return false;
  if (!(std::isfinite(value_lo) && std::isfinite(value_hi) && value_lo < value_hi))
    return fail("value range: need finite value_lo < value_hi");
  if (!(checker_cells > 0 && std::isfinite(checker_cells))) return fail("checker_cells must be a finite number > 0");
  if (!(ambient >= 0 && diffuse >= 0 && ambient + diffuse <= 1.5)) return fail("ambient, diffuse must be >= 0 with sum <= 1.5");
  if (threads < 0 || threads > 256) return fail("threads must be in [0, 256]");
  if (why) why->clear();
  return true;
}

namespace {
constexpr NameEntry<UpAxis> kUpAxisNames[] = {{UpAxis::Y, "y"},     {UpAxis::Z, "z"},     {UpAxis::X, "x"},
                                              {UpAxis::NegY, "-y"}, {UpAxis::NegZ, "-z"}, {UpAxis::NegX, "-x"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(UpAxis, "up axis", kUpAxisNames, all_up_axes)
UpAxis up_axis_from_string(const std::string& s) { return value_of<UpAxis>(s); }

Eigen::Matrix3d up_frame(UpAxis up) {
  // Rows: side (screen right in the front view), up, front (towards the eye); side = up x front.
  Eigen::Vector3d u, f;
  switch (up) {
    case UpAxis::Y: u = {0, 1, 0}; f = {0, 0, 1}; break;
    case UpAxis::Z: u = {0, 0, 1}; f = {0, -1, 0}; break;
    case UpAxis::X: u = {1, 0, 0}; f = {0, 0, 1}; break;
    case UpAxis::NegY: u = {0, -1, 0}; f = {0, 0, -1}; break;
    case UpAxis::NegZ: u = {0, 0, -1}; f = {0, 1, 0}; break;
    case UpAxis::NegX: u = {-1, 0, 0}; f = {0, 0, 1}; break;
  }
  Eigen::Matrix3d R;
  R.row(0) = u.cross(f).transpose();
  R.row(1) = u.transpose();
  R.row(2) = f.transpose();
  return R;
}

Eigen::Vector3d view_direction(double azimuth_deg, double elevation_deg, UpAxis up) {
  const double a = azimuth_deg * kPi / 180, e = elevation_deg * kPi / 180;
  const Eigen::Vector3d canonical(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
  return up_frame(up).transpose() * canonical;
}

Eigen::Vector3d head_light() { return Eigen::Vector3d(-0.35, 0.45, 1.0).normalized(); }

Camera fit_camera(const RowMat3d& P, const Eigen::Vector3d& dir_in, double fov_deg, double aspect, UpAxis up) {
  if (P.rows() == 0) throw InputError("fit_camera: no points");
  if (!(dir_in.norm() > 0) || !dir_in.allFinite()) throw InputError("fit_camera: view direction is zero or not finite");
  if (!(aspect > 0) || !std::isfinite(aspect)) throw InputError("fit_camera: aspect must be > 0");
  const Eigen::Vector3d lo = P.colwise().minCoeff().transpose(), hi = P.colwise().maxCoeff().transpose();
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  double r = std::sqrt((P.rowwise() - c.transpose()).rowwise().squaredNorm().maxCoeff());
  if (!(r > 0)) r = 1;
  const Eigen::Vector3d dir = dir_in.normalized();
  Camera cam;
  cam.target = c;
  const Eigen::Matrix3d R = up_frame(up);
  const Eigen::Vector3d u = R.row(1).transpose();
  cam.up = std::abs(dir.dot(u)) > 0.99 ? Eigen::Vector3d(-R.row(2).transpose()) : u;
  cam.fov_deg = fov_deg;
  const double margin = 1.03;
  if (fov_deg > 0) {
    const double half_v = 0.5 * fov_deg * kPi / 180;
    const double half_h = std::atan(std::tan(half_v) * aspect);
    cam.eye = c + dir * (margin * r / std::sin(std::min(half_v, half_h)));
  } else {
    cam.ortho_height = 2 * margin * r * std::max(1.0, 1.0 / aspect);
    cam.eye = c + dir * (3 * r);
  }
  return cam;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Helper geometry: spheres and tubes as triangles with per-vertex normals and a colour each.

struct Extras {
  std::vector<Eigen::Vector3d> P, N;
  std::vector<int> T;  // 3 per triangle
  std::vector<Rgb> colour;  // per triangle
  int triangles() const { return static_cast<int>(colour.size()); }
};

const TriMesh& unit_sphere(int level) {
  static const TriMesh fine = make_icosphere(3), coarse = make_icosphere(1);
  return level > 0 ? fine : coarse;
}

void add_sphere(Extras& x, const Eigen::Vector3d& c, double r, const Rgb& col, int level) {
  const TriMesh& s = unit_sphere(level);
  const int base = static_cast<int>(x.P.size());
  for (int i = 0; i < s.num_vertices(); ++i) {
    const Eigen::Vector3d n = s.V.row(i).transpose().normalized();
    x.P.push_back(c + r * n);
    x.N.push_back(n);
  }
  for (int f = 0; f < s.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) x.T.push_back(base + s.F(f, k));
    x.colour.push_back(col);
  }
}

void add_tube(Extras& x, const Tube3& t) {
  constexpr int kSides = 10;
  for (size_t i = 0; i + 1 < t.points.size(); ++i) {
    const Eigen::Vector3d a = t.points[i], b = t.points[i + 1], d = b - a;
    const double len = d.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d u = d / len;
    Eigen::Vector3d e1 = std::abs(u.x()) < 0.9 ? u.cross(Eigen::Vector3d::UnitX()) : u.cross(Eigen::Vector3d::UnitY());
    e1.normalize();
    const Eigen::Vector3d e2 = u.cross(e1);
    const int base = static_cast<int>(x.P.size());
    for (int k = 0; k < kSides; ++k) {
      const double ang = 2 * kPi * k / kSides;
      const Eigen::Vector3d n = std::cos(ang) * e1 + std::sin(ang) * e2;
      x.P.push_back(a + t.radius * n);
      x.N.push_back(n);
      x.P.push_back(b + t.radius * n);
      x.N.push_back(n);
    }
    for (int k = 0; k < kSides; ++k) {
      const int k1 = (k + 1) % kSides;
      const int a0 = base + 2 * k, b0 = a0 + 1, a1 = base + 2 * k1, b1 = a1 + 1;
      x.T.insert(x.T.end(), {a0, a1, b1, a0, b1, b0});
      x.colour.push_back(t.colour);
      x.colour.push_back(t.colour);
    }
  }
  // Round joints (and ends) so bends and open ends show no gaps.
  if (t.round_joints)
    for (const Eigen::Vector3d& p : t.points) add_sphere(x, p, t.radius, t.colour, 0);
}

// ---------------------------------------------------------------------------------------------
// Projection.

struct Projected {
  std::vector<float> x, y, key;  // supersampled screen position, depth key (> 0; 0 = not drawn)
  std::vector<float> z;          // camera-space depth (perspective weights)
};

struct Projector {
  Eigen::Vector3d eye, right, up, fwd;
  bool persp = true;
  double f = 1, scale = 1, cx = 0, cy = 0, near = 0, key_offset = 0;
};

Projector make_projector(const Camera& cam, int W, int H, double scene_radius, const Eigen::Vector3d& scene_centre) {
  Projector p;
  p.eye = cam.eye;
  p.fwd = (cam.target - cam.eye).normalized();
  p.right = p.fwd.cross(cam.up).normalized();
  p.up = p.right.cross(p.fwd);
  p.cx = 0.5 * W;
  p.cy = 0.5 * H;
  p.persp = cam.fov_deg > 0;
  if (p.persp) {
    p.f = 0.5 * H / std::tan(0.5 * cam.fov_deg * kPi / 180);
    p.near = 1e-6 * std::max(1e-300, (cam.target - cam.eye).norm());
  } else {
    p.scale = H / cam.ortho_height;
    // key = offset - z stays > 0 for everything up to far beyond the scene.
    p.key_offset = (scene_centre - cam.eye).dot(p.fwd) + 4 * scene_radius + 1;
  }
  return p;
}

void project_points(const Projector& pr, const std::vector<Eigen::Vector3d>* pts, const RowMat3d* M, Projected& out) {
  const size_t n = pts ? pts->size() : static_cast<size_t>(M->rows());
  out.x.resize(n);
  out.y.resize(n);
  out.key.resize(n);
  out.z.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = pts ? (*pts)[i] : Eigen::Vector3d(M->row(static_cast<Eigen::Index>(i)).transpose());
    const Eigen::Vector3d d = q - pr.eye;
    const double x = d.dot(pr.right), y = d.dot(pr.up), z = d.dot(pr.fwd);
    out.z[i] = static_cast<float>(z);
    if (pr.persp) {
      if (!(z > pr.near)) {
        out.x[i] = out.y[i] = 0;
        out.key[i] = 0;
        continue;
      }
      out.x[i] = static_cast<float>(pr.cx + pr.f * x / z);
      out.y[i] = static_cast<float>(pr.cy - pr.f * y / z);
      out.key[i] = static_cast<float>(1.0 / z);
    } else {
      out.x[i] = static_cast<float>(pr.cx + pr.scale * x);
      out.y[i] = static_cast<float>(pr.cy - pr.scale * y);
      out.key[i] = static_cast<float>(std::max(1e-30, pr.key_offset - z));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Rasterization into [row0, row1) of a W-wide buffer.

struct Buffers {
  int W = 0, H = 0;
  std::vector<float> depth;
  std::vector<std::int32_t> id;
};

// A sample exactly on an edge (edge function 0) belongs to the triangle whose edge vector passes
// this test: of the two triangles sharing an edge, which run along it in opposite directions once
// both are oriented alike, exactly one passes it.
inline bool top_left(double ex, double ey) { return ey < 0 || (ey == 0 && ex > 0); }

constexpr int kBand = 32;  // sample rows per band of the parallel passes

// The sample rows [jy0, jy1] of a triangle (j + 0.5 in its y range), clipped to [0, H); false if
// it is not drawn (a vertex behind the near plane) or meets no row.
inline bool triangle_rows(const Projected& pj, int i0, int i1, int i2, int H, int& jy0, int& jy1) {
  if (pj.key[i0] <= 0 || pj.key[i1] <= 0 || pj.key[i2] <= 0) return false;
  const double ymin = std::min({pj.y[i0], pj.y[i1], pj.y[i2]}), ymax = std::max({pj.y[i0], pj.y[i1], pj.y[i2]});
  jy0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
  jy1 = std::min(H - 1, static_cast<int>(std::floor(ymax - 0.5)));
  return jy0 <= jy1;
}

// Triangle ids (mesh faces [0, nf), then the extras' triangles) per band of kBand sample rows, in
// id order within each band: every band draws its triangles in the same order as one pass over
// all of them would, so ties in depth resolve alike whatever the thread count.
struct Bins {
  std::vector<int> start;  // #bands + 1
  std::vector<int> ids;
};

// keep_sign != 0: only the mesh faces whose screen orientation (y down) has this sign are binned
// (the others face away from the eye on a closed surface); the extras are always binned.
Bins bin_triangles(const Projected& pm, const int* F, int nf, const Projected& px, const int* T, int nt, int H,
                   int keep_sign) {
  const int nb = (H + kBand - 1) / kBand;
  std::vector<int> lo(static_cast<size_t>(nf) + nt, -1), hi(lo.size(), -1);
  Bins b;
  b.start.assign(static_cast<size_t>(nb) + 1, 0);
  for (int id = 0; id < nf + nt; ++id) {
    const Projected& pj = id < nf ? pm : px;
    const int* t = id < nf ? F + 3 * static_cast<size_t>(id) : T + 3 * static_cast<size_t>(id - nf);
    if (keep_sign != 0 && id < nf) {
      const double x0 = pj.x[t[0]], y0 = pj.y[t[0]];
      const double area = (pj.x[t[1]] - x0) * (pj.y[t[2]] - y0) - (pj.y[t[1]] - y0) * (pj.x[t[2]] - x0);
      if (!(area * keep_sign > 0)) continue;
    }
    int j0, j1;
    if (!triangle_rows(pj, t[0], t[1], t[2], H, j0, j1)) continue;
    lo[id] = j0 / kBand;
    hi[id] = j1 / kBand;
    for (int k = lo[id]; k <= hi[id]; ++k) ++b.start[k + 1];
  }
  for (int k = 0; k < nb; ++k) b.start[k + 1] += b.start[k];
  b.ids.resize(static_cast<size_t>(b.start[nb]));
  std::vector<int> fill(b.start.begin(), b.start.end() - 1);
  for (int id = 0; id < nf + nt; ++id)
    for (int k = lo[id]; k >= 0 && k <= hi[id]; ++k) b.ids[static_cast<size_t>(fill[k]++)] = id;
  return b;
}

// Draws triangle (i0, i1, i2) of pj with id `id` into rows [row0, row1) of the buffers.
void raster_triangle(const Projected& pj, int i0, int i1, int i2, std::int32_t id, int row0, int row1, Buffers& b) {
  const int W = b.W;
  {
    int jy0, jy1;
    if (!triangle_rows(pj, i0, i1, i2, b.H, jy0, jy1)) return;
    jy0 = std::max(jy0, row0);
    jy1 = std::min(jy1, row1 - 1);
    if (jy0 > jy1) return;
    const double xmin = std::min({pj.x[i0], pj.x[i1], pj.x[i2]}), xmax = std::max({pj.x[i0], pj.x[i1], pj.x[i2]});
    int ix0 = static_cast<int>(std::ceil(xmin - 0.5)), ix1 = static_cast<int>(std::floor(xmax - 0.5));
    ix0 = std::max(ix0, 0);
    ix1 = std::min(ix1, W - 1);
    if (ix0 > ix1) return;
    double x0 = pj.x[i0], y0 = pj.y[i0], x1 = pj.x[i1], y1 = pj.y[i1], x2 = pj.x[i2], y2 = pj.y[i2];
    double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (area == 0 || !std::isfinite(area)) return;
    double k0 = pj.key[i0], k1 = pj.key[i1], k2 = pj.key[i2];
    if (area < 0) {  // make the orientation positive (y down: clockwise on screen)
      std::swap(x1, x2);
      std::swap(y1, y2);
      std::swap(k1, k2);
      area = -area;
    }
    // Edge function of edge (a -> b) at p: (b - a) x (p - a); positive inside.
    auto setup = [](double ax, double ay, double bx, double by, double& A, double& B, double& C) {
      A = -(by - ay);
      B = bx - ax;
      C = -(A * ax + B * ay);
    };
    double A0, B0, C0, A1, B1, C1, A2, B2, C2;
    setup(x1, y1, x2, y2, A0, B0, C0);  // opposite vertex 0
    setup(x2, y2, x0, y0, A1, B1, C1);  // opposite vertex 1
    setup(x0, y0, x1, y1, A2, B2, C2);  // opposite vertex 2
    const bool tl0 = top_left(x2 - x1, y2 - y1), tl1 = top_left(x0 - x2, y0 - y2), tl2 = top_left(x1 - x0, y1 - y0);
    const double inv = 1.0 / area;
    const int steps = ix1 - ix0;
    // The steps t from ix0 where edge function w + A t >= 0 (a bound from every edge, widened by
    // one step for rounding): samples outside cannot be inside, the exact test decides the rest.
    auto span = [steps](double w, double A, int& t0, int& t1) {
      if (A > 0) {
        const double t = std::ceil(-w / A) - 1;
        if (t > t0) t0 = t > steps ? steps + 1 : static_cast<int>(t);
      } else if (A < 0) {
        const double t = std::floor(w / -A) + 1;
        if (t < t1) t1 = t < -1 ? -1 : static_cast<int>(t);
      } else if (w < 0) {
        t1 = -1;
      }
    };
    for (int j = jy0; j <= jy1; ++j) {
      const double py = j + 0.5;
      const double px = ix0 + 0.5;
      const double e0 = A0 * px + B0 * py + C0, e1 = A1 * px + B1 * py + C1, e2 = A2 * px + B2 * py + C2;
      int t0 = 0, t1 = steps;
      span(e0, A0, t0, t1);
      span(e1, A1, t0, t1);
      span(e2, A2, t0, t1);
      if (t0 > t1) continue;
      double w0 = e0 + A0 * t0, w1 = e1 + A1 * t0, w2 = e2 + A2 * t0;
      float* drow = b.depth.data() + static_cast<size_t>(j) * W;
      std::int32_t* irow = b.id.data() + static_cast<size_t>(j) * W;
      for (int i = ix0 + t0; i <= ix0 + t1; ++i, w0 += A0, w1 += A1, w2 += A2) {
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        if ((w0 == 0 && !tl0) || (w1 == 0 && !tl1) || (w2 == 0 && !tl2)) continue;
        const float key = static_cast<float>((w0 * k0 + w1 * k1 + w2 * k2) * inv);
        if (key > drow[i]) {
          drow[i] = key;
          irow[i] = id;
        }
      }
    }
  }
}

void parallel_bands(int rows, int threads, const std::function<void(int, int)>& fn) {
  const int band = kBand;
  const int nb = (rows + band - 1) / band;
  std::atomic<int> next{0};
  auto work = [&] {
    for (int k; (k = next.fetch_add(1)) < nb;) fn(k * band, std::min(rows, (k + 1) * band));
  };
  const int nt = std::max(1, std::min(threads, nb));
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

// Screen-space barycentrics of sample (px, py) in triangle (a, b, c) of pj; returns false if the
// triangle is degenerate on screen.
inline bool screen_bary(const Projected& pj, int a, int b, int c, double px, double py, double w[3]) {
  const double x0 = pj.x[a], y0 = pj.y[a], x1 = pj.x[b], y1 = pj.y[b], x2 = pj.x[c], y2 = pj.y[c];
  const double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  if (area == 0) return false;
  w[1] = ((px - x0) * (y2 - y0) - (py - y0) * (x2 - x0)) / area;
  w[2] = ((x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)) / area;
  w[0] = 1 - w[1] - w[2];
  return true;
}

// Perspective-correct weights from screen-space ones.
inline void correct(const Projected& pj, bool persp, int a, int b, int c, double w[3]) {
  if (!persp) return;
  const double q0 = w[0] / pj.z[a], q1 = w[1] / pj.z[b], q2 = w[2] / pj.z[c];
  const double s = q0 + q1 + q2;
  if (!(s != 0)) return;
  w[0] = q0 / s;
  w[1] = q1 / s;
  w[2] = q2 / s;
}

Rgb scale(const Rgb& c, double s) { return {c.r * s, c.g * s, c.b * s}; }

const Rgb kNaNColour{0.60, 0.60, 0.60};

void check_scene(const Scene3d& s, const Render3dOptions& opt) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("render options: " + why);
  if (!s.V || !s.F) throw InputError("render: the scene has no mesh (V and F are required)");
  const RowMat3d& V = *s.V;
  const RowMat3i& F = *s.F;
  if (V.rows() > std::numeric_limits<int>::max() / 4 || F.rows() > std::numeric_limits<int>::max() / 4)
    throw InputError("render: mesh too large");
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite()) throw InputError("render: vertex " + std::to_string(i) + " is not finite");
  const int nv = static_cast<int>(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv)
        throw InputError("render: face " + std::to_string(f) + " has vertex index " + std::to_string(F(f, k)) +
                         " outside [0, " + std::to_string(nv) + ")");
  const int colourings = (s.face_value.size() != 0) + (s.vertex_value.size() != 0) + (s.uv != nullptr);
  if (colourings > 1) throw InputError("render: give at most one of face_value, vertex_value, uv");
  if (s.face_value.size() != 0 && s.face_value.size() != F.rows())
    throw InputError("render: face_value has " + std::to_string(s.face_value.size()) + " entries for " +
                     std::to_string(F.rows()) + " faces");
  if (s.vertex_value.size() != 0 && s.vertex_value.size() != V.rows())
    throw InputError("render: vertex_value has " + std::to_string(s.vertex_value.size()) + " entries for " +
                     std::to_string(V.rows()) + " vertices");
  if ((s.uv == nullptr) != (s.uv_faces == nullptr)) throw InputError("render: uv and uv_faces go together");
  if (s.texture && !s.uv) throw InputError("render: a texture needs uv and uv_faces");
  if (s.uv) {
    if (s.uv_faces->rows() != F.rows())
      throw InputError("render: uv_faces has " + std::to_string(s.uv_faces->rows()) + " rows for " +
                       std::to_string(F.rows()) + " faces");
    const int nu = static_cast<int>(s.uv->rows());
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if ((*s.uv_faces)(f, k) < 0 || (*s.uv_faces)(f, k) >= nu)
          throw InputError("render: uv_faces row " + std::to_string(f) + " has index " +
                           std::to_string((*s.uv_faces)(f, k)) + " outside [0, " + std::to_string(nu) + ")");
  }
  if (s.texture) {
    const Image& t = *s.texture;
    if (!t.consistent())
      throw InputError("render: texture size does not match its pixel data");
  }
  for (size_t i = 0; i < s.spheres.size(); ++i)
    if (!finite3(s.spheres[i].centre) || !(s.spheres[i].radius > 0) || !std::isfinite(s.spheres[i].radius))
      throw InputError("render: sphere " + std::to_string(i) + " needs a finite centre and a radius > 0");
  for (size_t i = 0; i < s.tubes.size(); ++i) {
    const Tube3& t = s.tubes[i];
    if (t.points.size() < 2 || !(t.radius > 0) || !std::isfinite(t.radius))
      throw InputError("render: tube " + std::to_string(i) + " needs >= 2 points and a radius > 0");
    for (const auto& p : t.points)
      if (!finite3(p)) throw InputError("render: tube " + std::to_string(i) + " has a point that is not finite");
  }
}

Camera camera_of(const RowMat3d& all, const Render3dOptions& opt) {
  if (!opt.auto_camera) return opt.camera;
  const Eigen::Vector3d dir =
      opt.view_dir.norm() > 0 ? opt.view_dir : view_direction(opt.azimuth_deg, opt.elevation_deg, opt.up);
  return fit_camera(all, dir, opt.fov_deg, static_cast<double>(opt.width) / opt.height, opt.up);
}

const RowMat3d& points_or_origin(const RowMat3d& V) {
  static const RowMat3d origin = RowMat3d::Zero(1, 3);
  return V.rows() > 0 ? V : origin;
}

}  // namespace

Camera scene_camera(const Scene3d& s, const Render3dOptions& opt) {
  check_scene(s, opt);
  return camera_of(points_or_origin(*s.V), opt);
}

Eigen::Vector3d project_to_pixel(const Camera& cam, const Eigen::Vector3d& p, int width, int height) {
  std::string why;
  if (!cam.valid(&why)) throw InputError("project_to_pixel: " + why);
  const Projector pr = make_projector(cam, width, height, 1.0, cam.target);
  const Eigen::Vector3d d = p - pr.eye;
  const double x = d.dot(pr.right), y = d.dot(pr.up), z = d.dot(pr.fwd);
  if (pr.persp) return {pr.cx + pr.f * x / z, pr.cy - pr.f * y / z, z};
  return {pr.cx + pr.scale * x, pr.cy - pr.scale * y, z};
}

struct SceneRaster::Impl {
  const RowMat3d* V = nullptr;
  const RowMat3i* F = nullptr;
  std::vector<Sphere3> spheres;
  std::vector<Tube3> tubes;
  int width = 0, height = 0, ss = 1, W = 0, H = 0, nf = 0;
  bool closed_surface = false;
  Camera cam;
  Projector pr;
  Projected pm, px;
  Extras ex;
  std::vector<std::int32_t> id;  // W * H, -1 = background
};

namespace {

bool same_camera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_deg == b.fov_deg &&
         a.ortho_height == b.ortho_height;
}

bool same_spheres(const std::vector<Sphere3>& a, const std::vector<Sphere3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].centre != b[i].centre || a[i].radius != b[i].radius) return false;
  return true;
}

bool same_tubes(const std::vector<Tube3>& a, const std::vector<Tube3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].points != b[i].points || a[i].radius != b[i].radius || a[i].round_joints != b[i].round_joints) return false;
  return true;
}

int thread_count(const Render3dOptions& opt) {
  return opt.threads > 0 ? opt.threads : std::max(1, std::min(8, static_cast<int>(std::thread::hardware_concurrency())));
}

// The sign of the volume a closed mesh encloses: > 0 when its faces are oriented outwards.
double enclosed_volume_sign(const RowMat3d& V, const RowMat3i& F) {
  double vol = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    vol += a.dot(b.cross(c));
  }
  return vol;
}

}  // namespace

SceneRaster rasterize_scene(const Scene3d& s, const Render3dOptions& opt) {
  check_scene(s, opt);
  auto im = std::make_shared<SceneRaster::Impl>();
  SceneRaster::Impl& r = *im;
  r.V = s.V;
  r.F = s.F;
  r.spheres = s.spheres;
  r.tubes = s.tubes;
  const RowMat3d& V = *s.V;
  const RowMat3i& F = *s.F;
  r.width = opt.width;
  r.height = opt.height;
  r.ss = opt.supersample;
  r.W = opt.width * r.ss;
  r.H = opt.height * r.ss;
  r.closed_surface = opt.closed_surface;
  const int W = r.W, H = r.H;
  const int threads = thread_count(opt);

  for (const auto& sp : s.spheres) add_sphere(r.ex, sp.centre, sp.radius, sp.colour, 1);
  for (const auto& t : s.tubes) add_tube(r.ex, t);

  // Scene bounds (for the automatic camera and the orthographic depth offset).
  const RowMat3d& all = points_or_origin(V);
  const Eigen::Vector3d lo = all.colwise().minCoeff().transpose(), hi = all.colwise().maxCoeff().transpose();
  Eigen::Vector3d centre = 0.5 * (lo + hi);
  double radius = 0.5 * (hi - lo).norm();
  for (const auto& p : r.ex.P) radius = std::max(radius, (p - centre).norm());
  if (!(radius > 0)) radius = 1;

  r.cam = camera_of(all, opt);
  r.pr = make_projector(r.cam, W, H, radius, centre);
  project_points(r.pr, nullptr, &V, r.pm);
  project_points(r.pr, &r.ex.P, nullptr, r.px);

  Buffers b;
  b.W = W;
  b.H = H;
  b.depth.assign(static_cast<size_t>(W) * H, 0.0f);
  b.id.assign(static_cast<size_t>(W) * H, -1);
  r.nf = static_cast<int>(F.rows());
  const int nf = r.nf;
  // A closed surface seen from outside: the faces turned away from the eye are hidden behind the
  // others, so only those facing it are drawn (outward-oriented faces appear clockwise on the
  // y-down screen; the orientation is read off the sign of the enclosed volume).
  int keep_sign = 0;
  if (opt.closed_surface && nf > 0) keep_sign = enclosed_volume_sign(V, F) >= 0 ? -1 : 1;
  const Bins bins = bin_triangles(r.pm, F.data(), nf, r.px, r.ex.T.data(), r.ex.triangles(), H, keep_sign);
  const Projected &pm = r.pm, &px = r.px;
  const Extras& ex = r.ex;
  parallel_bands(H, threads, [&](int r0, int r1) {
    const int k = r0 / kBand;
    for (int i = bins.start[k]; i < bins.start[k + 1]; ++i) {
      const int id = bins.ids[static_cast<size_t>(i)];
      if (id < nf) {
        raster_triangle(pm, F(id, 0), F(id, 1), F(id, 2), id, r0, r1, b);
      } else {
        const int t = 3 * (id - nf);
        raster_triangle(px, ex.T[t], ex.T[t + 1], ex.T[t + 2], id, r0, r1, b);
      }
    }
  });
  r.id = std::move(b.id);
  SceneRaster out;
  out.impl_ = std::move(im);
  return out;
}

Image shade_scene(const SceneRaster& raster, const Scene3d& s, const Render3dOptions& opt) {
  if (!raster.impl_) throw InputError("shade_scene: the raster is empty (use rasterize_scene)");
  const SceneRaster::Impl& r = *raster.impl_;
  check_scene(s, opt);
  if (s.V != r.V || s.F != r.F || !same_spheres(s.spheres, r.spheres) || !same_tubes(s.tubes, r.tubes))
    throw InputError("shade_scene: the scene's mesh, spheres or tubes are not the ones rasterized");
  if (opt.width != r.width || opt.height != r.height || opt.supersample != r.ss || opt.closed_surface != r.closed_surface ||
      !same_camera(camera_of(points_or_origin(*s.V), opt), r.cam))
    throw InputError("shade_scene: the options' size, supersample, camera or closed_surface differ from the raster's");
  const RowMat3d& V = *s.V;
  const RowMat3i& F = *s.F;
  const int ss = r.ss, W = r.W, nf = r.nf;
  const int threads = thread_count(opt);
  const Projector& pr = r.pr;
  const Projected &pm = r.pm, &px = r.px;
  const Extras& ex = r.ex;

  // Per-face base colour and shade (lambert with the head light, two-sided).
  const Eigen::Vector3d lc = head_light();
  const Eigen::Vector3d light = (pr.right * lc.x() + pr.up * lc.y() - pr.fwd * lc.z()).normalized();
  const ColourMap& cmap = opt.colour_map ? *opt.colour_map : ColourMap::distortion();
  std::vector<float> shade(nf);
  const bool face_field = s.face_value.size() != 0, vertex_field = s.vertex_value.size() != 0, textured = s.uv != nullptr;
  const bool per_face = !vertex_field && !textured;  // a face's colour does not vary over it
  std::vector<Rgb> face_colour(per_face ? nf : 0);   // per_face: base colour x shade
  parallel_bands(nf, threads, [&](int f0, int f1) {
    for (int f = f0; f < f1; ++f) {
      const Eigen::Vector3d a = V.row(F(f, 0)), bb = V.row(F(f, 1)), c = V.row(F(f, 2));
      const Eigen::Vector3d n = (bb - a).cross(c - a);
      const double len = n.norm();
      const double cosl = len > 0 ? std::abs(n.dot(light)) / len : 1.0;
      shade[f] = static_cast<float>(opt.ambient + opt.diffuse * cosl);
      if (face_field) {
        const double v = s.face_value[f];
        face_colour[f] = scale(std::isnan(v) ? kNaNColour : cmap.at(normalized(v, opt.value_lo, opt.value_hi)), shade[f]);
      } else if (per_face) {
        face_colour[f] = scale(opt.flat, shade[f]);
      }
    }
  });
  // Extras' triangles: the base colour of their sphere or tube (the scene's, not the raster's).
  std::vector<Rgb> extra_colour;
  extra_colour.reserve(ex.colour.size());
  {
    Extras tmp;
    for (const auto& sp : s.spheres) add_sphere(tmp, sp.centre, sp.radius, sp.colour, 1);
    for (const auto& t : s.tubes) add_tube(tmp, t);
    extra_colour = std::move(tmp.colour);
  }

  // A mesh face's screen-space barycentric planes and perspective weights, kept while the next
  // samples hit the same face (one setup per face per band instead of one per sample).
  struct FaceSetup {
    int id = -1;
    bool flat = false;  // degenerate on screen: the weights are 1/3 each
    double x0 = 0, y0 = 0, a1 = 0, b1 = 0, a2 = 0, b2 = 0, iz[3] = {1, 1, 1};
    double val[3][2] = {};  // per corner: the vertex value, or u and v
  };
  const bool persp = pr.persp;
  auto setup_face = [&](FaceSetup& fs, int f) {
    fs.id = f;
    const int a = F(f, 0), bb = F(f, 1), c = F(f, 2);
    const double x0 = pm.x[a], y0 = pm.y[a], x1 = pm.x[bb], y1 = pm.y[bb], x2 = pm.x[c], y2 = pm.y[c];
    const double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    fs.flat = area == 0;
    fs.x0 = x0;
    fs.y0 = y0;
    if (!fs.flat) {
      fs.a1 = (y2 - y0) / area;
      fs.b1 = -(x2 - x0) / area;
      fs.a2 = -(y1 - y0) / area;
      fs.b2 = (x1 - x0) / area;
    }
    const int vtx[3] = {a, bb, c};
    for (int k = 0; k < 3; ++k) {
      fs.iz[k] = persp ? 1.0 / pm.z[vtx[k]] : 1.0;
      if (vertex_field) {
        fs.val[k][0] = s.vertex_value[vtx[k]];
      } else {
        const int u = (*s.uv_faces)(f, k);
        fs.val[k][0] = (*s.uv)(u, 0);
        fs.val[k][1] = (*s.uv)(u, 1);
      }
    }
  };
  auto sample_colour = [&](FaceSetup& fs, int id, double sx, double sy) -> Rgb {
    if (id < 0) return opt.background;
    if (id < nf) {
      const int f = id;
      if (per_face) return face_colour[f];
      if (fs.id != f) setup_face(fs, f);
      double w[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
      if (!fs.flat) {
        const double dx = sx - fs.x0, dy = sy - fs.y0;
        w[1] = fs.a1 * dx + fs.b1 * dy;
        w[2] = fs.a2 * dx + fs.b2 * dy;
        w[0] = 1 - w[1] - w[2];
      }
      if (persp) {  // perspective-correct weights
        const double q0 = w[0] * fs.iz[0], q1 = w[1] * fs.iz[1], q2 = w[2] * fs.iz[2];
        const double sum = q0 + q1 + q2;
        if (sum != 0) {
          const double is = 1 / sum;
          w[0] = q0 * is;
          w[1] = q1 * is;
          w[2] = q2 * is;
        }
      }
      if (vertex_field) {
        const double v = w[0] * fs.val[0][0] + w[1] * fs.val[1][0] + w[2] * fs.val[2][0];
        return scale(std::isnan(v) ? kNaNColour : cmap.at(normalized(v, opt.value_lo, opt.value_hi)), shade[f]);
      }
      const double u = w[0] * fs.val[0][0] + w[1] * fs.val[1][0] + w[2] * fs.val[2][0];
      const double v = w[0] * fs.val[0][1] + w[1] * fs.val[1][1] + w[2] * fs.val[2][1];
      Rgb col;
      if (s.texture) {
        col = sample_repeating(*s.texture, Eigen::Vector2d(u, v));
      } else {
        const long long cu = static_cast<long long>(std::floor(u * opt.checker_cells));
        const long long cv = static_cast<long long>(std::floor(v * opt.checker_cells));
        col = ((cu + cv) & 1) ? opt.checker_b : opt.checker_a;
      }
      return scale(col, shade[f]);
    }
    const int t = id - nf;
    const int a = ex.T[3 * t], bb = ex.T[3 * t + 1], c = ex.T[3 * t + 2];
    double w[3];
    if (!screen_bary(px, a, bb, c, sx, sy, w)) w[0] = w[1] = w[2] = 1.0 / 3;
    correct(px, pr.persp, a, bb, c, w);
    const Eigen::Vector3d n = (w[0] * ex.N[a] + w[1] * ex.N[bb] + w[2] * ex.N[c]).normalized();
    // Spheres and tubes: the head light plus a little specular highlight.
    const double d = std::abs(n.dot(light));
    const double spec = std::pow(std::max(0.0, n.dot((light - pr.fwd).normalized())), 24.0);
    const Rgb base = scale(extra_colour[static_cast<size_t>(t)], opt.ambient + opt.diffuse * d);
    return mix(base, Rgb{1, 1, 1}, 0.5 * spec);
  };

  Image img;
  img.width = r.width;
  img.height = r.height;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 0);
  const double inv = 1.0 / (ss * ss);
  const std::int32_t* ids = r.id.data();
  auto byte = [&](double v) { return static_cast<std::uint8_t>(std::clamp(v * inv, 0.0, 1.0) * 255 + 0.5); };
  parallel_bands(r.height, threads, [&](int r0, int r1) {
    FaceSetup fs;
    for (int y = r0; y < r1; ++y)
      for (int x = 0; x < r.width; ++x) {
        const std::int32_t* first = ids + static_cast<size_t>(y) * ss * W + static_cast<size_t>(x) * ss;
        double red = 0, g = 0, bl = 0;
        // Where one face or the background covers all of a pixel's samples and its colour does
        // not vary over it, one lookup gives the pixel.
        bool uniform = per_face || first[0] < 0;
        for (int j = 0; j < ss && uniform; ++j)
          for (int i = 0; i < ss; ++i)
            if (first[static_cast<size_t>(j) * W + i] != first[0]) {
              uniform = false;
              break;
            }
        if (uniform && (first[0] < nf)) {
          const Rgb c = sample_colour(fs, first[0], x * ss + 0.5, y * ss + 0.5);
          red = c.r * (ss * ss);
          g = c.g * (ss * ss);
          bl = c.b * (ss * ss);
        } else {
          for (int j = 0; j < ss; ++j)
            for (int i = 0; i < ss; ++i) {
              const int sx = x * ss + i, sy = y * ss + j;
              const Rgb c = sample_colour(fs, first[static_cast<size_t>(j) * W + i], sx + 0.5, sy + 0.5);
              red += c.r;
              g += c.g;
              bl += c.b;
            }
        }
        const size_t o = 3 * (static_cast<size_t>(y) * img.width + x);
        img.rgb[o] = byte(red);
        img.rgb[o + 1] = byte(g);
        img.rgb[o + 2] = byte(bl);
      }
  });
  return img;
}

Image render_scene(const Scene3d& s, const Render3dOptions& opt) { return shade_scene(rasterize_scene(s, opt), s, opt); }

}  // namespace orb
