// Verification of wallpaper-group data; see verify.h and the wallpaper reference, section 6.1.
#include "orbifold/groups/verify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <unordered_map>

#include "orbifold/core/errors.h"

namespace orb {

namespace {

using Vec = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ formatting

std::string fmt(double v) {
  if (std::abs(v) < 1e-12) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string fmt(const Vec& p) { return "(" + fmt(p.x()) + "," + fmt(p.y()) + ")"; }
std::string fmt(const Eigen::Matrix2d& A) {
  return "[[" + fmt(A(0, 0)) + "," + fmt(A(0, 1)) + "],[" + fmt(A(1, 0)) + "," + fmt(A(1, 1)) + "]]";
}
std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}
std::string join_ints(const std::vector<int>& v, const char* sep = ",") {
  std::vector<std::string> s;
  for (int x : v) s.push_back(std::to_string(x));
  return join(s, sep);
}

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

// ------------------------------------------------------------------ small helpers

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) {
    for (int i = 0; i < n; ++i) p[i] = i;
  }
  int find(int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

struct SurfaceTraits {
  SurfaceType type;
  int chi;
  bool orientable;
  int boundary;
};
const SurfaceTraits kSurfaces[] = {
    {SurfaceType::Sphere, 2, true, 0},      {SurfaceType::Disk, 1, true, 1},
    {SurfaceType::Torus, 0, true, 0},       {SurfaceType::Annulus, 0, true, 2},
    {SurfaceType::MobiusBand, 0, false, 1}, {SurfaceType::KleinBottle, 0, false, 0},
    {SurfaceType::ProjectivePlane, 1, false, 0},
};
const SurfaceTraits* traits(SurfaceType t) {
  for (const auto& s : kSurfaces)
    if (s.type == t) return &s;
  return nullptr;
}

std::string surface_words(int chi, bool orientable, int boundary) {
  return "chi=" + std::to_string(chi) + ", " + (orientable ? "orientable" : "non-orientable") + ", " +
         std::to_string(boundary) + " boundary curve" + (boundary == 1 ? "" : "s");
}

/// Conway symbol from features: cones, corners per boundary curve, topology numbers.
std::string conway_symbol(std::vector<int> cones, std::vector<std::vector<int>> corners_per_curve, int chi,
                          bool orientable, int boundary) {
  std::string s;
  int xcap = 0;
  if (orientable) {
    const int genus = (2 - boundary - chi) / 2;
    for (int i = 0; i < genus; ++i) s += "o";
  } else {
    xcap = 2 - boundary - chi;
  }
  std::sort(cones.rbegin(), cones.rend());
  for (int k : cones) s += std::to_string(k);
  corners_per_curve.resize(std::max<size_t>(corners_per_curve.size(), static_cast<size_t>(std::max(boundary, 0))));
  for (auto& c : corners_per_curve) {
    std::sort(c.rbegin(), c.rend());
    s += "*";
    for (int k : c) s += std::to_string(k);
  }
  for (int i = 0; i < xcap; ++i) s += "x";
  return s;
}

bool is_mark(RoleKind k) { return k == RoleKind::Cone || k == RoleKind::Corner; }

std::string describe_role(RoleKind kind, int order) {
  switch (kind) {
    case RoleKind::Cone: return "cone of order " + std::to_string(order);
    case RoleKind::Corner: return "corner of order " + std::to_string(order);
    case RoleKind::Base: return "regular point (base)";
    case RoleKind::BoundaryPoint: return "plain mirror point (boundary_point)";
  }
  return "?";
}

bool finite(const Vec& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool finite(const Isometry& g) { return g.A.allFinite() && g.t.allFinite(); }

// ------------------------------------------------------------------ group elements

Vec centroid(const Tile& t) {
  const int n = static_cast<int>(t.vertices.size());
  double a = 0;
  Vec c = Vec::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec& p = t.vertices[i].pos;
    const Vec& q = t.vertices[(i + 1) % n].pos;
    const double w = cross(p, q);
    a += w;
    c += (p + q) * w;
  }
  if (std::abs(a) < 1e-300) {
    Vec m = Vec::Zero();
    for (const auto& v : t.vertices) m += v.pos;
    return m / std::max(1, n);
  }
  return c / (3.0 * a);
}

double diameter(const Tile& t) {
  double d = 0;
  for (const auto& a : t.vertices)
    for (const auto& b : t.vertices) d = std::max(d, (a.pos - b.pos).norm());
  return d;
}

/// Elements deduplicated by the images of two generic points (and the sign of det).
class ElementSet {
public:
  ElementSet(const Vec& p1, const Vec& p2, double tol) : p1_(p1), p2_(p2), tol_(tol), h_(std::max(tol * 100, 1e-300)) {}
  int find(const Isometry& g) const {
    const Vec a = g(p1_), b = g(p2_);
    const int64_t ix = cell(a.x()), iy = cell(a.y());
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid_.find(key(ix + dx, iy + dy));
        if (it == grid_.end()) continue;
        for (int idx : it->second) {
          const Isometry& e = elems_[idx];
          if ((e(p1_) - a).norm() < tol_ && (e(p2_) - b).norm() < tol_ && (e.det() > 0) == (g.det() > 0))
            return idx;
        }
      }
    return -1;
  }
  int add(const Isometry& g) {
    const Vec a = g(p1_);
    elems_.push_back(g);
    grid_[key(cell(a.x()), cell(a.y()))].push_back(static_cast<int>(elems_.size()) - 1);
    return static_cast<int>(elems_.size()) - 1;
  }
  const std::vector<Isometry>& elems() const { return elems_; }

private:
  int64_t cell(double x) const { return static_cast<int64_t>(std::floor(x / h_)); }
  static uint64_t key(int64_t ix, int64_t iy) {
    return static_cast<uint64_t>(ix) * 0x9E3779B97F4A7C15ULL ^ static_cast<uint64_t>(iy);
  }
  Vec p1_, p2_;
  double tol_, h_;
  std::vector<Isometry> elems_;
  std::unordered_map<uint64_t, std::vector<int>> grid_;
};

struct Orbit {
  std::vector<Isometry> elems;
  bool exploded = false;
  size_t bound = 0;
};

/// Breadth-first words in the generators, right-multiplying (e*s is the neighbour of e(T) across
/// e(side)), pruned to image centroids within prune_radius of the tile centroid.
Orbit generate(const Tile& t, const std::vector<Isometry>& gens, double prune_radius, double area) {
  const Vec cen = centroid(t);
  const double diam = diameter(t);
  const Vec p2 = cen + diam * Vec(0.01234567, 0.00765432);
  Orbit o;
  const double r = prune_radius + diam;
  o.bound = static_cast<size_t>(kPi * r * r / std::max(area, 1e-300)) + 8;
  ElementSet set(cen, p2, 1e-7 * diam);
  set.add(Isometry::identity());
  std::vector<int> frontier{0};
  while (!frontier.empty()) {
    std::vector<int> next;
    for (int idx : frontier) {
      for (const Isometry& s : gens) {
        const Isometry g = set.elems()[idx] * s;
        if ((g(cen) - cen).norm() > prune_radius) continue;
        if (set.find(g) >= 0) continue;
        next.push_back(set.add(g));
        if (set.elems().size() > o.bound) {
          o.exploded = true;
          o.elems = set.elems();
          return o;
        }
      }
    }
    frontier.swap(next);
  }
  o.elems = set.elems();
  return o;
}

std::vector<Isometry> generators(const Tile& t) {
  std::vector<Isometry> g;
  for (const TileSide& s : t.sides) g.push_back(s.g);
  return g;
}

// ------------------------------------------------------------------ the checker

class Checker {
public:
  Checker(const WallpaperGroup& G, GroupCheck& out) : G_(G), out_(out) {}

  void run();

  void fail(const std::string& m) { out_.failures.push_back(m); }
  void note(const std::string& m) { out_.notes.push_back(m); }
  const WallpaperGroup& group() const { return G_; }
  const Role* role(const std::string& name) const {
    for (const Role& r : G_.roles)
      if (r.name == name) return &r;
    return nullptr;
  }

private:
  class TileCheck;

  void check_group_level() {
    const WallpaperGroup& G = G_;
    if (G.conway.empty()) fail("group has an empty Conway symbol");
    if (G.iuc.empty()) fail("group " + G.conway + " has an empty IUC name");
    if (G.tiles.empty()) fail("group has no tiles");
    const SurfaceTraits* st = traits(G.topology);
    if (!st) fail(std::string("topology '") + to_string(G.topology) + "' is not the quotient of a wallpaper group");
    // roles
    std::set<std::string> names;
    std::vector<int> mark_idx;
    std::vector<int> cones, corners;
    for (const Role& r : G.roles) {
      const std::string w = "role '" + r.name + "'";
      if (r.name.empty()) fail("a role has an empty name");
      if (!names.insert(r.name).second) fail(w + " is declared twice");
      if (is_mark(r.kind)) {
        if (r.order < 2) fail(w + ": a " + to_string(r.kind) + " needs order >= 2, got " + std::to_string(r.order));
        mark_idx.push_back(r.mark_index);
        (r.kind == RoleKind::Cone ? cones : corners).push_back(r.order);
      } else {
        if (r.order != 1) fail(w + ": a " + std::string(to_string(r.kind)) + " role has order 1, got " + std::to_string(r.order));
        if (r.mark_index != -1) fail(w + ": only cones and corners have a mark_index (got " + std::to_string(r.mark_index) + ")");
      }
      if (r.kind == RoleKind::BoundaryPoint) {
        if (r.boundary_loop < -1 || r.boundary_loop > 1) fail(w + ": boundary_loop must be -1, 0 or 1");
        if (G.topology == SurfaceType::Annulus && r.boundary_loop < 0)
          fail(w + ": on an annulus a boundary point must name its boundary loop (0 or 1)");
      } else if (r.boundary_loop != -1) {
        fail(w + ": only boundary points have a boundary_loop");
      }
    }
    std::vector<int> sorted = mark_idx;
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size(); ++i)
      if (sorted[i] != static_cast<int>(i)) {
        fail("mark_index of the cones/corners must be 0.." + std::to_string(sorted.size() - 1) + " once each, got " +
             join_ints(mark_idx));
        break;
      }
    // magic theorem on the declared features
    if (st) {
      double chi = st->chi;
      for (int k : cones) chi -= 1.0 - 1.0 / k;
      for (int k : corners) chi -= 0.5 * (1.0 - 1.0 / k);
      if (std::abs(chi) > 1e-12)
        fail("declared features (" + std::string(to_string(G.topology)) + ", " + G.marks_string() +
             ") have orbifold Euler characteristic " + fmt(chi) + ", not 0 (not a wallpaper orbifold)");
      std::vector<std::vector<int>> cpc;
      if (!corners.empty()) cpc.push_back(corners);
      const std::string sym = conway_symbol(cones, cpc, st->chi, st->orientable, st->boundary);
      if (sym != G.conway)
        fail("declared topology and roles (" + std::string(to_string(G.topology)) + ", " + G.marks_string() +
             ") give the Conway symbol '" + sym + "', but the group is declared '" + G.conway + "'");
    }
    // cut spec
    for (const std::string& r : G.cut.path)
      if (!role(r)) fail("cut path names undeclared role '" + r + "'");
    if (G.cut.loops < 0) fail("cut loops must be >= 0, got " + std::to_string(G.cut.loops));
    // moduli / shape fix / paper type / point group
    const ShapeFix expect_fix = G.moduli == 0 ? ShapeFix::None : G.moduli == 1 ? ShapeFix::Diagonal : ShapeFix::Affine;
    if (G.moduli < 0 || G.moduli > 2) fail("moduli must be 0, 1 or 2, got " + std::to_string(G.moduli));
    else if (G.shape_fix != expect_fix)
      fail("shape_fix '" + std::string(to_string(G.shape_fix)) + "' does not fit " + std::to_string(G.moduli) +
           " moduli (expected '" + to_string(expect_fix) + "')");
    static const char* const kPaper[] = {"", "442", "333", "632", "2222"};
    if (G.paper_type < 0 || G.paper_type > 4) fail("paper_type must be 0..4, got " + std::to_string(G.paper_type));
    else if (G.paper_type != 0 && G.conway != kPaper[G.paper_type])
      fail("paper type " + std::to_string(G.paper_type) + " is the group " + kPaper[G.paper_type] + ", not " + G.conway);
    if (G.point_group_order < 1) fail("point_group_order must be >= 1");
  }

  const WallpaperGroup& G_;
  GroupCheck& out_;
};

class Checker::TileCheck {
public:
  TileCheck(Checker& c, const Tile& t, bool primary)
      : C_(c), G_(c.group()), T_(t), primary_(primary), n_(static_cast<int>(t.vertices.size())) {}

  void run() {
    if (!structure()) return;
    if (!polygon()) return;
    if (!sides()) return;
    if (!endpoints()) return;
    if (!tiling()) return;
    classes();
    topology();
    point_group_and_lattice();
    cut_spec();
  }

private:
  void fail(const std::string& m) { C_.fail(where() + ": " + m); }
  void note(const std::string& m) { C_.note(where() + ": " + m); }
  std::string where() const { return "tile '" + T_.name + "'"; }
  const Vec& P(int i) const { return T_.vertices[((i % n_) + n_) % n_].pos; }
  std::string vname(int i) const { return std::to_string(i) + " ('" + T_.vertices[i].role + "')"; }

  // ---- 0. shape of the data
  bool structure() {
    bool ok = true;
    if (n_ < 3) {
      fail("needs at least 3 vertices, has " + std::to_string(n_));
      return false;
    }
    if (static_cast<int>(T_.sides.size()) != n_) {
      fail("has " + std::to_string(n_) + " vertices but " + std::to_string(T_.sides.size()) +
           " sides (side i runs from vertex i to vertex i+1)");
      return false;
    }
    for (int i = 0; i < n_; ++i) {
      if (!finite(T_.vertices[i].pos)) fail("vertex " + std::to_string(i) + " has a non-finite position"), ok = false;
      if (!finite(T_.sides[i].g)) fail("side " + std::to_string(i) + ": g has non-finite entries"), ok = false;
      if (!C_.role(T_.vertices[i].role))
        fail("vertex " + std::to_string(i) + " has undeclared role '" + T_.vertices[i].role + "'"), ok = false;
    }
    if (!ok) return false;
    diam_ = diameter(T_);
    eps_ = 1e-9 * diam_;
    loose_ = 1e-7 * diam_;
    return true;
  }

  // ---- 1. polygon
  bool polygon() {
    area_ = T_.area();
    if (!(area_ > 1e-12 * diam_ * diam_)) {
      fail("vertices are not listed counter-clockwise (signed area " + fmt(area_) + ")");
      return false;
    }
    bool ok = true;
    for (int i = 0; i < n_; ++i) {
      if ((P(i + 1) - P(i)).norm() < eps_) {
        fail("side " + std::to_string(i) + " has zero length");
        ok = false;
        continue;
      }
      const double turn = cross(P(i + 1) - P(i), P(i + 2) - P(i + 1));
      if (turn < -eps_ * diam_) {
        fail("not convex at vertex " + vname((i + 1) % n_) + " " + fmt(P(i + 1)));
        ok = false;
      }
    }
    cen_ = centroid(T_);
    return ok;
  }

  // ---- 1./2. side bookkeeping, orthogonality, twins, mirrors
  bool sides() {
    bool ok = true;
    for (int i = 0; i < n_; ++i) {
      const TileSide& s = T_.sides[i];
      const std::string w = "side " + std::to_string(i);
      const double orth = (s.g.A.transpose() * s.g.A - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff();
      if (orth > 1e-9) {
        fail(w + ": g.A = " + fmt(s.g.A) + " is not orthogonal (|A^T A - I| = " + fmt(orth) + ")");
        ok = false;
        continue;
      }
      if (s.kind == SideKind::Mirror) {
        if (s.g.det() > 0) {
          fail(w + " (mirror): g has det +1, a reflection has det -1");
          ok = false;
          continue;
        }
        for (int e = 0; e < 2; ++e) {
          const Vec q = s.g(P(i + e));
          if ((q - P(i + e)).norm() > loose_) {
            fail(w + " (mirror): g is not the reflection in the side's line: it maps endpoint " + fmt(P(i + e)) +
                 " to " + fmt(q));
            ok = false;
            break;
          }
        }
        continue;
      }
      // paired
      if (s.twin < 0 || s.twin >= n_ || s.twin == i) {
        fail(w + ": paired side needs a twin in 0.." + std::to_string(n_ - 1) + " other than itself, got " +
             std::to_string(s.twin));
        ok = false;
        continue;
      }
      const TileSide& tw = T_.sides[s.twin];
      const std::string wt = "side " + std::to_string(s.twin);
      if (tw.kind != SideKind::Paired) {
        fail(w + " -> " + std::to_string(s.twin) + ": the twin is a mirror side");
        ok = false;
      } else if (tw.twin != i) {
        fail(w + " -> " + std::to_string(s.twin) + ": the twin's twin is " + std::to_string(tw.twin) + ", not " +
             std::to_string(i) + " (each side is in exactly one pair)");
        ok = false;
      } else if (i < s.twin && tw.g.distance(s.g.inverse()) > 1e-9 * std::max(1.0, diam_)) {
        fail(w + " -> " + std::to_string(s.twin) + ": the twin's g is not the inverse of this side's g");
        ok = false;
      }
      (void)wt;
    }
    return ok;
  }

  // ---- 2. endpoint rule and far side
  bool endpoints() {
    bool ok = true;
    uf_ = UnionFind(n_);
    orientable_ = true;
    for (int i = 0; i < n_; ++i) {
      const TileSide& s = T_.sides[i];
      if (s.kind != SideKind::Paired || i > s.twin) continue;
      ++pairs_;
      const int j = s.twin;
      const bool pres = s.g.det() > 0;
      if (!pres) orientable_ = false;
      const int a = pres ? (j + 1) % n_ : j, b = pres ? j : (j + 1) % n_;
      const std::string w = "side " + std::to_string(i) + " -> " + std::to_string(j);
      bool side_ok = true;
      const int src[2] = {i, (i + 1) % n_}, dst[2] = {a, b};
      for (int e = 0; e < 2 && side_ok; ++e) {
        const Vec q = s.g(P(src[e]));
        if ((q - P(dst[e])).norm() > loose_) {
          fail(w + ": g maps endpoint " + fmt(P(src[e])) + " to " + fmt(q) + ", expected " + fmt(P(dst[e])) +
               (pres ? " (det +1: the twin is traversed in the opposite direction)"
                     : " (det -1: the twin is traversed in the same direction)"));
          side_ok = false;
        }
      }
      if (side_ok) {
        double mx = -1e300, mn = 1e300;
        const Vec pj = P(j), dj = P(j + 1) - P(j);
        for (int k = 0; k < n_; ++k) {
          const double c = cross(dj, s.g(P(k)) - pj) / dj.norm();
          mx = std::max(mx, c), mn = std::min(mn, c);
        }
        if (mx > loose_ || mn > -loose_) {
          fail(w + ": g(T) is not on the far side of side " + std::to_string(j) + " (it overlaps the tile)");
          side_ok = false;
        }
      }
      if (side_ok) {
        uf_.unite(src[0], dst[0]);
        uf_.unite(src[1], dst[1]);
      }
      ok &= side_ok;
    }
    for (const TileSide& s : T_.sides) mirrors_ += s.kind == SideKind::Mirror;
    return ok;
  }

  // ---- 3. tiling test
  bool tiling() {
    const double R = 6.0 * diam_;
    orbit_ = generate(T_, generators(T_), R + 3.0 * diam_, area_);
    if (orbit_.exploded) {
      fail("the side maps do not generate a discrete group: more than " + std::to_string(orbit_.bound) +
           " images of the tile have their centroid within " + fmt(R + 3.0 * diam_) +
           " of the tile (a tiling fits at most that many)");
      return false;
    }
    const auto& E = orbit_.elems;
    // bucket the images by bounding box
    const double cell = diam_;
    std::unordered_map<int64_t, std::vector<int>> grid;
    auto key = [](int64_t ix, int64_t iy) { return ix * 1000003LL + iy; };
    std::vector<std::vector<Vec>> imgs(E.size());
    for (size_t e = 0; e < E.size(); ++e) {
      Vec lo(1e300, 1e300), hi(-1e300, -1e300);
      for (int k = 0; k < n_; ++k) {
        imgs[e].push_back(E[e](P(k)));
        lo = lo.cwiseMin(imgs[e].back());
        hi = hi.cwiseMax(imgs[e].back());
      }
      for (int64_t ix = static_cast<int64_t>(std::floor(lo.x() / cell)); ix <= static_cast<int64_t>(std::floor(hi.x() / cell)); ++ix)
        for (int64_t iy = static_cast<int64_t>(std::floor(lo.y() / cell)); iy <= static_cast<int64_t>(std::floor(hi.y() / cell)); ++iy)
          grid[key(ix, iy)].push_back(static_cast<int>(e));
    }
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const int npts = 1500;
    int tested = 0, gaps = 0, overlaps = 0, attempts = 0;
    Vec gap_at, overlap_at;
    while (tested < npts && attempts < 20 * npts) {
      ++attempts;
      const double r = R * std::sqrt(U(rng)), th = 2 * kPi * U(rng);
      const Vec q = cen_ + r * Vec(std::cos(th), std::sin(th));
      int cnt = 0;
      bool on_boundary = false;
      auto it = grid.find(key(static_cast<int64_t>(std::floor(q.x() / cell)), static_cast<int64_t>(std::floor(q.y() / cell))));
      if (it != grid.end())
        for (int e : it->second) {
          const double sg = E[e].det() > 0 ? 1.0 : -1.0;
          double m = 1e300;
          for (int k = 0; k < n_; ++k) {
            const Vec& a = imgs[e][k];
            const Vec d = imgs[e][(k + 1) % n_] - a;
            m = std::min(m, sg * cross(d, q - a) / d.norm());
          }
          if (std::abs(m) < loose_) on_boundary = true;
          else if (m > 0) ++cnt;
        }
      if (on_boundary) continue;
      ++tested;
      if (cnt == 0 && gaps++ == 0) gap_at = q;
      if (cnt >= 2 && overlaps++ == 0) overlap_at = q;
    }
    if (gaps || overlaps) {
      std::string m = "tiling test: of " + std::to_string(tested) + " random points in the disk of radius " + fmt(R) +
                      " about the tile, ";
      if (gaps) m += std::to_string(gaps) + " are not covered (gap, e.g. " + fmt(gap_at) + ")";
      if (gaps && overlaps) m += " and ";
      if (overlaps) m += std::to_string(overlaps) + " are covered more than once (overlap, e.g. " + fmt(overlap_at) + ")";
      fail(m + "; " + std::to_string(E.size()) + " group elements");
      return false;
    }
    return true;
  }

  std::vector<Isometry> stabiliser(const Vec& p) const {
    std::vector<Isometry> s;
    for (const Isometry& g : orbit_.elems)
      if ((g(p) - p).norm() < loose_) s.push_back(g);
    return s;
  }

  double interior_angle(int i) const {
    const Vec e1 = P(i + 1) - P(i), e0 = P(i - 1) - P(i);
    return std::atan2(std::abs(cross(e1, e0)), e1.dot(e0));
  }

  // ---- 4. vertex cycles, stabilisers, roles
  void classes() {
    std::map<int, std::vector<int>> by_root;
    for (int v = 0; v < n_; ++v) by_root[uf_.find(v)].push_back(v);
    for (auto& kv : by_root) {
      Class c;
      c.verts = kv.second;
      const auto S = stabiliser(P(c.verts[0]));
      c.stab = static_cast<int>(S.size());
      c.reflection = std::any_of(S.begin(), S.end(), [](const Isometry& g) { return g.det() < 0; });
      c.k = c.reflection ? c.stab / 2 : c.stab;
      for (int v : c.verts) c.angle += interior_angle(v);
      c.role = T_.vertices[c.verts[0]].role;
      cls_.push_back(c);
    }
    for (int v = 0; v < n_; ++v)
      for (size_t ci = 0; ci < cls_.size(); ++ci)
        if (std::find(cls_[ci].verts.begin(), cls_[ci].verts.end(), v) != cls_[ci].verts.end()) vcls_[v] = static_cast<int>(ci);

    std::map<std::string, int> role_class;
    for (size_t ci = 0; ci < cls_.size(); ++ci) {
      const Class& c = cls_[ci];
      std::vector<std::string> vs;
      for (int v : c.verts) vs.push_back(vname(v));
      const std::string w = "vertex class {" + join(vs, ", ") + "}";
      if (std::abs(c.angle * c.stab - 2 * kPi) > 1e-7)
        fail(w + ": angle sum " + fmt(c.angle / kPi) + "*pi times |stabiliser| " + std::to_string(c.stab) + " is " +
             fmt(c.angle * c.stab / kPi) + "*pi, not 2*pi");
      for (int v : c.verts) {
        if (static_cast<int>(stabiliser(P(v)).size()) != c.stab)
          fail(w + ": stabiliser of vertex " + vname(v) + " has a different size than that of vertex " + vname(c.verts[0]));
        if (T_.vertices[v].role != c.role)
          fail("vertices " + vname(c.verts[0]) + " and " + vname(v) + " are copies of one point but have different roles");
      }
      if (role_class.count(c.role))
        fail("role '" + c.role + "' names two different points (vertex " + vname(cls_[role_class[c.role]].verts[0]) +
             " and vertex " + vname(c.verts[0]) + " are not identified by the side maps)");
      else
        role_class[c.role] = static_cast<int>(ci);
      // read off the singular point and compare with the declared role
      const int order = c.k >= 2 ? c.k : 1;
      const RoleKind kind = c.k >= 2 ? (c.reflection ? RoleKind::Corner : RoleKind::Cone)
                                     : (c.reflection ? RoleKind::BoundaryPoint : RoleKind::Base);
      const Role* r = C_.role(c.role);
      if (r && (r->kind != kind || (is_mark(kind) && r->order != order)))
        fail(w + ": stabiliser of order " + std::to_string(c.stab) + (c.reflection ? " with" : " without") +
             " reflections makes it a " + describe_role(kind, order) + ", but role '" + c.role + "' is declared " +
             describe_role(r->kind, r->order));
    }
    for (const Role& r : G_.roles)
      if (!role_class.count(r.name)) fail("declared role '" + r.name + "' (" + describe_role(r.kind, r.order) + ") is not a vertex of the tile");
    // midpoints
    for (int i = 0; i < n_; ++i) {
      const auto S = stabiliser(0.5 * (P(i) + P(i + 1)));
      const bool refl = std::any_of(S.begin(), S.end(), [](const Isometry& g) { return g.det() < 0; });
      if (T_.sides[i].kind == SideKind::Paired && S.size() != 1)
        fail("midpoint of paired side " + std::to_string(i) + " has a stabiliser of order " + std::to_string(S.size()) +
             " (expected trivial)");
      if (T_.sides[i].kind == SideKind::Mirror && (S.size() != 2 || !refl))
        fail("midpoint of mirror side " + std::to_string(i) + " has a stabiliser of order " + std::to_string(S.size()) +
             " (expected exactly one reflection)");
    }
    // chi_orb from the cells
    double chi = 1.0 - pairs_ - 0.5 * mirrors_;
    for (const Class& c : cls_) chi += 1.0 / std::max(1, c.stab);
    if (std::abs(chi) > 1e-9)
      fail("orbifold Euler characteristic from the tile's cells is " + fmt(chi) + ", not 0");
  }

  // ---- 5. underlying surface, boundary curves, Conway symbol
  void topology() {
    const int nc = static_cast<int>(cls_.size());
    const int chi_top = nc - pairs_ - mirrors_ + 1;
    UnionFind bu(nc);
    for (int i = 0; i < n_; ++i)
      if (T_.sides[i].kind == SideKind::Mirror) bu.unite(vcls_[i], vcls_[(i + 1) % n_]);
    std::vector<int> comps;
    for (int i = 0; i < n_; ++i)
      if (T_.sides[i].kind == SideKind::Mirror) comps.push_back(bu.find(vcls_[i]));
    std::sort(comps.begin(), comps.end());
    comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
    const int nb = static_cast<int>(comps.size());
    const SurfaceTraits* found = nullptr;
    for (const auto& s : kSurfaces)
      if (s.chi == chi_top && s.orientable == orientable_ && s.boundary == nb) found = &s;
    const std::string got = (found ? std::string(to_string(found->type)) : std::string("no wallpaper quotient")) +
                            " (" + surface_words(chi_top, orientable_, nb) + ")";
    if (!found || found->type != G_.topology)
      fail("underlying surface from the tile is " + got + ", but the group declares " + to_string(G_.topology));
    // Conway symbol
    std::vector<int> cones;
    std::map<int, std::vector<int>> corners;
    for (int c : comps) corners[c];
    for (int ci = 0; ci < nc; ++ci) {
      if (cls_[ci].k < 2) continue;
      if (cls_[ci].reflection) corners[bu.find(ci)].push_back(cls_[ci].k);
      else cones.push_back(cls_[ci].k);
    }
    std::vector<std::vector<int>> cpc;
    for (auto& kv : corners) cpc.push_back(kv.second);
    const std::string sym = conway_symbol(cones, cpc, chi_top, orientable_, nb);
    if (sym != G_.conway) fail("Conway symbol rebuilt from the tile is '" + sym + "', but the group is declared '" + G_.conway + "'");
    // boundary points on the right loops
    std::map<int, std::set<int>> loop_comps;
    for (const Class& c : cls_) {
      const Role* r = C_.role(c.role);
      if (r && r->kind == RoleKind::BoundaryPoint && r->boundary_loop >= 0 && c.reflection)
        loop_comps[r->boundary_loop].insert(bu.find(vcls_[c.verts[0]]));
    }
    std::map<int, int> comp_loop;
    for (auto& kv : loop_comps) {
      if (kv.second.size() > 1) fail("boundary points declared on loop " + std::to_string(kv.first) + " lie on different boundary curves");
      for (int comp : kv.second) {
        if (comp_loop.count(comp) && comp_loop[comp] != kv.first)
          fail("boundary points declared on loops " + std::to_string(comp_loop[comp]) + " and " + std::to_string(kv.first) +
               " lie on the same boundary curve");
        comp_loop[comp] = kv.first;
      }
    }
    topo_text_ = got;
    conway_text_ = sym;
  }

  // ---- 6. point group, lattice, pins, moduli
  void point_group_and_lattice() {
    std::vector<Eigen::Matrix2d> pg;
    std::vector<Vec> trans;
    for (const Isometry& g : orbit_.elems) {
      bool seen = false;
      for (const auto& A : pg) seen |= (A - g.A).cwiseAbs().maxCoeff() < 1e-7;
      if (!seen) pg.push_back(g.A);
      if ((g.A - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff() < 1e-7 && g.t.norm() > loose_) trans.push_back(g.t);
    }
    if (static_cast<int>(pg.size()) != G_.point_group_order)
      fail("point group (distinct linear parts) has order " + std::to_string(pg.size()) + ", declared " +
           std::to_string(G_.point_group_order));
    // lattice
    std::sort(trans.begin(), trans.end(), [](const Vec& a, const Vec& b) { return a.norm() < b.norm(); });
    Vec t1, t2;
    bool have = false;
    if (!trans.empty()) {
      t1 = trans[0];
      for (const Vec& t : trans)
        if (std::abs(cross(t1, t) / (t1.norm() * t.norm())) > 1e-6) {
          t2 = t, have = true;
          break;
        }
    }
    if (!have) {
      fail("the group contains no two independent translations");
      return;
    }
    for (int it = 0; it < 100; ++it) {  // Lagrange-Gauss reduction
      if (t2.norm() < t1.norm() - eps_) std::swap(t1, t2);
      const double m = std::round(t1.dot(t2) / t1.dot(t1));
      if (m == 0) break;
      t2 -= m * t1;
    }
    if (t1.x() < -eps_ || (std::abs(t1.x()) <= eps_ && t1.y() < 0)) t1 = -t1;  // cosmetic sign choice
    if (cross(t1, t2) < 0) t2 = -t2;
    const double cellA = cross(t1, t2);
    auto in_lattice = [&](const Vec& v) {
      const double a = cross(v, t2) / cellA, b = cross(t1, v) / cellA;
      return std::abs(a - std::round(a)) < 1e-6 && std::abs(b - std::round(b)) < 1e-6;
    };
    int bad = 0;
    for (const Vec& t : trans) bad += !in_lattice(t);
    if (bad) fail(std::to_string(bad) + " translations found are not integer combinations of the reduced basis " + fmt(t1) + ", " + fmt(t2));
    for (const auto& A : pg)
      if (!in_lattice(A * t1) || !in_lattice(A * t2)) {
        fail("the lattice " + fmt(t1) + ", " + fmt(t2) + " is not invariant under the point group element " + fmt(A));
        break;
      }
    if (std::abs(area_ * pg.size() - cellA) > 1e-7 * cellA)
      fail("area(tile) * |point group| = " + fmt(area_) + " * " + std::to_string(pg.size()) + " = " + fmt(area_ * pg.size()) +
           " differs from the lattice cell area " + fmt(cellA));
    if (!T_.lattice.empty()) {
      if (T_.lattice.size() != 2) fail("declared lattice needs exactly 2 basis vectors, has " + std::to_string(T_.lattice.size()));
      else {
        const Vec &b1 = T_.lattice[0], &b2 = T_.lattice[1];
        if (!in_lattice(b1) || !in_lattice(b2) || std::abs(std::abs(cross(b1, b2)) - cellA) > 1e-7 * cellA)
          fail("declared lattice " + fmt(b1) + ", " + fmt(b2) + " is not a basis of the group's translations (reduced basis " +
               fmt(t1) + ", " + fmt(t2) + ")");
      }
    }
    // translations commuting with G = subspace fixed by the point group -> pins
    Eigen::MatrixXd M(2 * pg.size(), 2);
    for (size_t k = 0; k < pg.size(); ++k) M.block<2, 2>(2 * k, 0) = pg[k] - Eigen::Matrix2d::Identity();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
    int dim = 0;
    std::vector<Vec> fixed_basis;
    for (int k = 0; k < 2; ++k)
      if (svd.singularValues()(k) < 1e-7) ++dim, fixed_basis.push_back(svd.matrixV().col(k));
    std::vector<Vec> dirs;
    for (const Pin& p : T_.pins) {
      bool found = false;
      for (int v = 0; v < n_; ++v) found |= T_.vertices[v].role == p.role;
      if (!found) fail("pin on role '" + p.role + "', which is not a vertex of the tile");
      const Role* r = C_.role(p.role);
      if (r && is_mark(r->kind)) fail("pin on role '" + p.role + "', a " + to_string(r->kind) + " (already fixed)");
      for (const Vec& d : p.directions) dirs.push_back(d);
    }
    std::vector<std::string> fb;
    for (const Vec& v : fixed_basis) fb.push_back(fmt(v));
    const std::string sub = "a " + std::to_string(dim) + "-dimensional subspace" + (dim ? " (basis " + join(fb, ", ") + ")" : "");
    if (static_cast<int>(dirs.size()) != dim) {
      fail("pins: translations commuting with the group form " + sub + ", but " + std::to_string(dirs.size()) +
           " pin directions are declared (need a basis of it)");
    } else {
      for (const Vec& d : dirs) {
        if (d.norm() < 1e-12) {
          fail("pins: zero pin direction");
          continue;
        }
        for (const auto& A : pg)
          if ((A * d - d).norm() > 1e-7 * d.norm()) {
            fail("pins: direction " + fmt(d) + " is not fixed by the point group element " + fmt(A) + " (translations commuting with the group form " + sub + ")");
            break;
          }
      }
      if (dirs.size() == 2 && std::abs(cross(dirs[0], dirs[1])) < 1e-9 * dirs[0].norm() * dirs[1].norm())
        fail("pins: the two directions " + fmt(dirs[0]) + ", " + fmt(dirs[1]) + " are parallel");
    }
    // moduli: linear maps commuting with the point group, modulo the similarities among them
    Eigen::MatrixXd K(4 * pg.size(), 4);
    for (size_t k = 0; k < pg.size(); ++k) {
      const Eigen::Matrix2d& A = pg[k];
      for (int u = 0; u < 4; ++u) {  // basis matrix E_u, u = 2*row + col
        Eigen::Matrix2d E = Eigen::Matrix2d::Zero();
        E(u / 2, u % 2) = 1.0;
        const Eigen::Matrix2d D = A * E - E * A;
        for (int q = 0; q < 4; ++q) K(4 * k + q, u) = D(q / 2, q % 2);
      }
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> ksvd(K);
    int commutant = 0;
    for (int k = 0; k < 4; ++k) commutant += ksvd.singularValues()(k) < 1e-7;
    const bool pg_orient = std::all_of(pg.begin(), pg.end(), [](const Eigen::Matrix2d& A) { return A.determinant() > 0; });
    const int moduli = commutant - (pg_orient ? 2 : 1);
    if (moduli != G_.moduli)
      fail("moduli: the point group leaves " + std::to_string(moduli) + " real shape parameters free, declared " +
           std::to_string(G_.moduli));
    if (G_.shape_fix == ShapeFix::Diagonal)
      for (const auto& A : pg)
        if (std::abs(A(0, 1)) > 1e-9 || std::abs(A(1, 0)) > 1e-9) {
          fail("shape_fix 'diagonal' needs mirror/glide axes parallel to the coordinate axes, but the point group contains " + fmt(A));
          break;
        }
    // summary
    std::vector<std::string> cs;
    for (const Class& c : cls_) {
      const Role* r = C_.role(c.role);
      cs.push_back(c.role + ":" + (r ? describe_role(r->kind, r->order) : "?") + " |Stab| " + std::to_string(c.stab));
    }
    note(std::to_string(n_) + " vertices, " + std::to_string(pairs_) + " side pairs, " + std::to_string(mirrors_) +
         " mirror sides; " + std::to_string(orbit_.elems.size()) + " group elements near the tile; " + topo_text_ +
         ", Conway '" + conway_text_ + "'; |PG| " + std::to_string(pg.size()) + "; lattice " + fmt(t1) + ", " + fmt(t2) +
         "; commuting translations: " + sub + "; classes " + join(cs, "; "));
    if (G_.paper_type) {
      std::vector<std::string> angs;
      for (const Class& c : cls_) angs.push_back(fmt(c.angle / kPi) + "*pi");
      note("cone angles " + join(angs, ", ") + " (Aigerman-Lipman type " + std::to_string(G_.paper_type) + ")");
    }
  }

  // ---- cut spec: the side pairs are exactly the cut path edges and loops
  void cut_spec() {
    using Edge = std::pair<std::string, std::string>;
    auto edge = [](std::string a, std::string b) { return a < b ? Edge(a, b) : Edge(b, a); };
    std::vector<Edge> have, want;
    for (int i = 0; i < n_; ++i)
      if (T_.sides[i].kind == SideKind::Paired && i < T_.sides[i].twin)
        have.push_back(edge(T_.vertices[i].role, T_.vertices[(i + 1) % n_].role));
    const auto& path = G_.cut.path;
    for (size_t k = 0; k + 1 < path.size(); ++k) want.push_back(edge(path[k], path[k + 1]));
    std::string base = path.empty() ? "" : path.back();
    for (const Role& r : G_.roles)
      if (r.kind == RoleKind::Base) base = r.name;
    for (int k = 0; k < G_.cut.loops; ++k) want.push_back(edge(base, base));
    std::sort(have.begin(), have.end());
    std::sort(want.begin(), want.end());
    if (have == want) return;
    auto str = [](const std::vector<Edge>& v) {
      std::vector<std::string> s;
      for (const Edge& e : v) s.push_back(e.first + "-" + e.second);
      return s.empty() ? std::string("none") : join(s, ", ");
    };
    const std::string m = "side pairs join roles {" + str(have) + "}, the cut spec (path {" + join(path, ",") + "}, " +
                          std::to_string(G_.cut.loops) + " loops) gives {" + str(want) + "}";
    if (primary_) fail(m);
    else note("alternative cut pattern: " + m);
  }

  struct Class {
    std::vector<int> verts;
    int stab = 0, k = 0;
    bool reflection = false;
    double angle = 0;
    std::string role;
  };

  Checker& C_;
  const WallpaperGroup& G_;
  const Tile& T_;
  bool primary_;
  int n_;
  double diam_ = 0, eps_ = 0, loose_ = 0, area_ = 0;
  Vec cen_ = Vec::Zero();
  UnionFind uf_{0};
  bool orientable_ = true;
  int pairs_ = 0, mirrors_ = 0;
  Orbit orbit_;
  std::vector<Class> cls_;
  std::map<int, int> vcls_;
  std::string topo_text_, conway_text_;
};

void Checker::run() {
  check_group_level();
  std::set<std::string> names;
  for (size_t k = 0; k < G_.tiles.size(); ++k) {
    const Tile& t = G_.tiles[k];
    if (t.name.empty()) fail("tile " + std::to_string(k) + " has an empty name");
    if (!names.insert(t.name).second) fail("two tiles are named '" + t.name + "'");
    TileCheck tc(*this, t, k == 0);
    tc.run();
  }
  out_.ok = out_.failures.empty();
}

}  // namespace

GroupCheck verify_group(const WallpaperGroup& group) {
  GroupCheck out;
  Checker(group, out).run();
  return out;
}

void require_valid(const WallpaperGroup& group) {
  const GroupCheck c = verify_group(group);
  if (!c.ok) throw ConfigError("group " + group.conway + " (" + group.iuc + ") is invalid: " + join(c.failures, "; "));
}

std::vector<Isometry> group_elements_near(const Tile& tile, double radius) {
  const std::string w = "tile '" + tile.name + "'";
  if (tile.vertices.size() < 3 || tile.sides.size() != tile.vertices.size())
    throw ConfigError(w + ": needs >= 3 vertices and one side per vertex");
  for (const TileSide& s : tile.sides)
    if (!finite(s.g) || (s.g.A.transpose() * s.g.A - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff() > 1e-9)
      throw ConfigError(w + ": a side map is not an isometry");
  const double area = tile.area();
  const double diam = diameter(tile);
  if (!(area > 0) || !std::isfinite(radius) || radius < 0)
    throw ConfigError(w + ": needs a counter-clockwise tile and a finite radius >= 0");
  const Orbit o = generate(tile, generators(tile), radius + 3.0 * diam, area);
  if (o.exploded)
    throw ConfigError(w + ": the side maps do not generate a discrete group (more than " + std::to_string(o.bound) +
                      " images near the tile)");
  const Vec cen = centroid(tile);
  std::vector<std::pair<double, int>> order;
  for (size_t k = 0; k < o.elems.size(); ++k) {
    const double d = (o.elems[k](cen) - cen).norm();
    if (d <= radius + diam) order.push_back({k == 0 ? -1.0 : d, static_cast<int>(k)});
  }
  std::stable_sort(order.begin(), order.end());
  std::vector<Isometry> out;
  for (const auto& p : order) out.push_back(o.elems[p.second]);
  return out;
}

}  // namespace orb
