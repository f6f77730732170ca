// Procedural meshes: icosphere family, disk, torus, annulus, Moebius band, Klein bottle, RP^2.
//
// Conventions shared by the grid-like generators: parameter-space noise is a displacement drawn
// uniformly from a disk whose radius is `noise` times the local grid spacing (measured per axis),
// so with noise <= 0.25 no parameter-space triangle can flip: a vertex and the line through the
// opposite edge move at most 0.5 spacing towards each other, and the smallest altitude is
// 1/sqrt(2) spacing for the grids and about 0.72 ring spacing for the disk triangulation.
// Vertices on a boundary only move along the boundary. Randomness comes from splitmix64, so a
// seed gives the same mesh on every platform and standard library.
#include "orbifold/core/generators.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>

#include "orbifold/core/errors.h"

namespace orb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long long kMaxVertices = 20000000;

// ---------------------------------------------------------------------------------------------
// Deterministic random numbers.

class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// Uniform in [-1, 1).
  double uniform_pm1() { return 2.0 * uniform01() - 1.0; }
  /// Uniform in the closed unit disk (rejection sampling).
  void in_unit_disk(double& x, double& y) {
    do {
      x = uniform_pm1();
      y = uniform_pm1();
    } while (x * x + y * y > 1.0);
  }

private:
  std::uint64_t state_;
};

// ---------------------------------------------------------------------------------------------
// Parameter validation.

template <class T>
std::string str(T v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void check_int(const char* fn, const char* param, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw InputError(std::string(fn) + ": " + param + " must be an integer in [" + str(lo) + ", " +
                     str(hi) + "] (got " + str(v) + ")");
}

void check_real(const char* fn, const char* param, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(std::string(fn) + ": " + param + " must be in [" + str(lo) + ", " + str(hi) +
                     "] (got " + str(v) + ")");
}

void check_finite(const char* fn, const char* param, double v) {
  if (!std::isfinite(v))
    throw InputError(std::string(fn) + ": " + param + " must be a finite number (got " + str(v) + ")");
}

void check_size(const char* fn, long long vertices) {
  if (vertices > kMaxVertices)
    throw InputError(std::string(fn) + ": the mesh would have " + str(vertices) +
                     " vertices; at most " + str(kMaxVertices) + " are allowed");
}

// ---------------------------------------------------------------------------------------------
// Small mesh builder.

struct Builder {
  std::vector<double> v;  // 3 per vertex
  std::vector<int> f;     // 3 per face
  int add_vertex(double x, double y, double z) {
    v.push_back(x);
    v.push_back(y);
    v.push_back(z);
    return static_cast<int>(v.size() / 3 - 1);
  }
  void add_face(int a, int b, int c) {
    f.push_back(a);
    f.push_back(b);
    f.push_back(c);
  }
  TriMesh finish() const {
    TriMesh m;
    m.V.resize(static_cast<Eigen::Index>(v.size() / 3), 3);
    m.F.resize(static_cast<Eigen::Index>(f.size() / 3), 3);
    if (!v.empty()) std::memcpy(m.V.data(), v.data(), v.size() * sizeof(double));
    if (!f.empty()) std::memcpy(m.F.data(), f.data(), f.size() * sizeof(int));
    return m;
  }
};

/// Two triangles per parameter-space quad a=(i,j), b=(i+1,j), c=(i+1,j+1), d=(i,j+1): (a,b,c) and
/// (a,c,d), counter-clockwise in the (i, j) plane.
void add_quad(Builder& b, int a, int bb, int c, int d) {
  b.add_face(a, bb, c);
  b.add_face(a, c, d);
}

// ---------------------------------------------------------------------------------------------
// Icosphere.

/// Midpoint table keyed on the sorted edge (u < v): a hash whose bucket is the smaller endpoint u,
/// holding up to kSlots (v, midpoint) pairs. Every icosphere vertex has degree 5 or 6, so a bucket
/// never overflows (checked); the buckets follow the vertex order, which keeps lookups local and
/// the table small (48 bytes per vertex) -- this is what makes level 9 take about a second.
class EdgeMidpointTable {
public:
  static constexpr int kSlots = 6;
  explicit EdgeMidpointTable(std::size_t num_vertices) : data_(2 * kSlots * num_vertices, -1) {}
  /// Midpoint of (a, b), created by make() (called at most once per edge) if not yet there.
  template <class Make>
  int get(int a, int b, Make&& make) {
    const int u = std::min(a, b), v = std::max(a, b);
    int* s = data_.data() + static_cast<std::size_t>(2 * kSlots) * u;
    for (int k = 0; k < kSlots; ++k, s += 2) {
      if (s[0] == v) return s[1];
      if (s[0] < 0) {
        s[0] = v;
        s[1] = make(a, b);
        return s[1];
      }
    }
    ORB_ASSERT(false, "icosphere vertex " + std::to_string(u) + " has more than 6 neighbours");
    return -1;
  }

private:
  std::vector<int> data_;
};

long long icosphere_vertex_count(int s) { return 10LL * (1LL << (2 * s)) + 2; }

/// Unit icosphere, outward counter-clockwise faces.
TriMesh unit_icosphere(int subdivisions) {
  const long long nv_final = icosphere_vertex_count(subdivisions);
  const long long nf_final = 20LL << (2 * subdivisions);
  TriMesh m;
  m.V.resize(nv_final, 3);
  double* P = m.V.data();

  // Icosahedron: the 12 cyclic permutations of (0, +-1, +-phi); faces are the triples of mutually
  // adjacent vertices (edge length 2), oriented so the normal points away from the centre.
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  int nv = 0;
  for (int perm = 0; perm < 3; ++perm)
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        double c[3];
        c[perm] = 0.0;
        c[(perm + 1) % 3] = s1;
        c[(perm + 2) % 3] = s2 * phi;
        const double n = std::sqrt(1.0 + phi * phi);
        for (int k = 0; k < 3; ++k) P[3 * nv + k] = c[k] / n;
        ++nv;
      }
  auto d2 = [&](int a, int b) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (P[3 * a + k] - P[3 * b + k]) * (P[3 * a + k] - P[3 * b + k]);
    return s;
  };
  const double edge2 = 4.0 / (1.0 + phi * phi);
  auto adjacent = [&](int a, int b) { return std::abs(d2(a, b) - edge2) < 1e-9; };
  std::vector<int> faces;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c) {
        if (!adjacent(a, b) || !adjacent(b, c) || !adjacent(a, c)) continue;
        double e1[3], e2[3], ctr = 0.0;
        for (int k = 0; k < 3; ++k) {
          e1[k] = P[3 * b + k] - P[3 * a + k];
          e2[k] = P[3 * c + k] - P[3 * a + k];
        }
        const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                               e1[0] * e2[1] - e1[1] * e2[0]};
        for (int k = 0; k < 3; ++k) ctr += nrm[k] * (P[3 * a + k] + P[3 * b + k] + P[3 * c + k]);
        faces.push_back(a);
        if (ctr > 0) {
          faces.push_back(b);
          faces.push_back(c);
        } else {
          faces.push_back(c);
          faces.push_back(b);
        }
      }
  ORB_ASSERT(faces.size() == 60, "icosahedron construction found " + std::to_string(faces.size() / 3) +
                                     " faces");

  m.F.resize(nf_final, 3);
  if (subdivisions == 0) std::memcpy(m.F.data(), faces.data(), faces.size() * sizeof(int));
  std::vector<int> next;
  for (int level = 0; level < subdivisions; ++level) {
    const std::size_t nf = faces.size() / 3;
    EdgeMidpointTable table(static_cast<std::size_t>(nv));
    const bool last = level + 1 == subdivisions;
    if (!last) next.resize(nf * 12);
    auto make_midpoint = [&](int a, int b) {
      double x = P[3 * a] + P[3 * b], y = P[3 * a + 1] + P[3 * b + 1], z = P[3 * a + 2] + P[3 * b + 2];
      const double inv = 1.0 / std::sqrt(x * x + y * y + z * z);
      P[3 * nv] = x * inv;
      P[3 * nv + 1] = y * inv;
      P[3 * nv + 2] = z * inv;
      return nv++;
    };
    // Each face (a, b, c) becomes three corner triangles and the middle one, all keeping the
    // parent's orientation. The last level writes straight into the output.
    int* out = last ? m.F.data() : next.data();
    for (std::size_t f = 0; f < nf; ++f) {
      const int a = faces[3 * f], b = faces[3 * f + 1], c = faces[3 * f + 2];
      const int ab = table.get(a, b, make_midpoint), bc = table.get(b, c, make_midpoint),
                ca = table.get(c, a, make_midpoint);
      const int tri[12] = {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca};
      std::memcpy(out, tri, sizeof(tri));
      out += 12;
    }
    if (!last) faces.swap(next);
  }
  ORB_ASSERT(nv == nv_final, "icosphere subdivision produced the wrong vertex count");
  return m;
}

double mean_edge_length(const TriMesh& m) {
  // Every edge of a closed mesh is a side of exactly two faces, so the mean over face sides is
  // the mean over edges.
  const double* P = m.V.data();
  const int* F = m.F.data();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < 3 * m.F.rows(); i += 3)
    for (int k = 0; k < 3; ++k) {
      const double* p = P + 3 * F[i + k];
      const double* q = P + 3 * F[i + (k + 1) % 3];
      sum += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                       (p[2] - q[2]) * (p[2] - q[2]));
    }
  return m.num_faces() ? sum / (3.0 * m.num_faces()) : 0.0;
}

// ---------------------------------------------------------------------------------------------
// Disk parameter domain (shared by make_disk and make_projective_plane).

struct DiskDomain {
  int rings = 0;
  std::vector<double> x, y;  // positions in the unit disk
  std::vector<int> faces;    // 3 per face, counter-clockwise
  static int ring_start(int i) { return i == 0 ? 0 : 1 + 3 * i * (i - 1); }
};

/// Concentric rings: ring i (1..rings) has 6i vertices at radius i/rings, vertex k at angle
/// 2 pi k / (6i), so the six sector corners line up across rings. Neighbouring rings are zipped by
/// angle. Interior vertices get a displacement uniform in a disk of radius noise/rings; boundary
/// vertices move along the circle by at most noise/rings in arc length.
DiskDomain disk_domain(int rings, double noise, std::uint64_t seed) {
  DiskDomain d;
  d.rings = rings;
  const int nv = 1 + 3 * rings * (rings + 1);
  d.x.resize(nv);
  d.y.resize(nv);
  d.x[0] = d.y[0] = 0.0;
  for (int i = 1; i <= rings; ++i) {
    const int n = 6 * i, s = DiskDomain::ring_start(i);
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * kPi * k / n, r = static_cast<double>(i) / rings;
      d.x[s + k] = r * std::cos(t);
      d.y[s + k] = r * std::sin(t);
    }
  }
  d.faces.reserve(static_cast<std::size_t>(18) * rings * rings);
  for (int k = 0; k < 6; ++k) {
    d.faces.push_back(0);
    d.faces.push_back(1 + k);
    d.faces.push_back(1 + (k + 1) % 6);
  }
  for (int i = 2; i <= rings; ++i) {
    const int na = 6 * (i - 1), nb = 6 * i, sa = DiskDomain::ring_start(i - 1), sb = DiskDomain::ring_start(i);
    int ia = 0, ib = 0;
    while (ia < na || ib < nb) {
      // Advance on the inner ring when its next vertex comes first in angle, or ties with the
      // outer one (at the sector corners; this picks the shorter diagonal there).
      const bool inner = ib == nb || (ia < na && static_cast<long long>(ia + 1) * nb <=
                                                     static_cast<long long>(ib + 1) * na);
      d.faces.push_back(sa + ia % na);
      d.faces.push_back(sb + ib % nb);
      if (inner) {
        d.faces.push_back(sa + (ia + 1) % na);
        ++ia;
      } else {
        d.faces.push_back(sb + (ib + 1) % nb);
        ++ib;
      }
    }
  }
  if (noise > 0) {
    SplitMix64 rng(seed);
    const double h = 1.0 / rings;
    const int sb = DiskDomain::ring_start(rings);
    for (int v = 0; v < sb; ++v) {
      double dx, dy;
      rng.in_unit_disk(dx, dy);
      d.x[v] += noise * h * dx;
      d.y[v] += noise * h * dy;
    }
    for (int v = sb; v < nv; ++v) {
      const double t = std::atan2(d.y[v], d.x[v]) + noise * h * rng.uniform_pm1();
      d.x[v] = std::cos(t);
      d.y[v] = std::sin(t);
    }
  }
  return d;
}

// ---------------------------------------------------------------------------------------------
// Grid noise helper: per-vertex displacement in a disk of radius `noise` in units of the spacing.

struct GridNoise {
  SplitMix64 rng;
  double noise;
  GridNoise(double n, std::uint64_t seed) : rng(seed), noise(n) {}
  /// Displacement (du, dv) in spacing units; along_only restricts it to the first axis.
  void draw(bool along_only, double& du, double& dv) {
    if (noise <= 0) {
      du = dv = 0;
      return;
    }
    if (along_only) {
      du = noise * rng.uniform_pm1();
      dv = 0;
    } else {
      rng.in_unit_disk(du, dv);
      du *= noise;
      dv *= noise;
    }
  }
};

/// Bryant-Kusner parametrisation of Boy's surface: an immersion of the closed unit disk with
/// antipodal boundary points mapped to the same point.
void boy_surface(double x, double y, double out[3]) {
  const std::complex<double> w(x, y);
  const std::complex<double> w3 = w * w * w, w4 = w3 * w, w6 = w3 * w3;
  const std::complex<double> den = w6 + std::sqrt(5.0) * w3 - 1.0;
  const double g1 = -1.5 * (w * (1.0 - w4) / den).imag();
  const double g2 = -1.5 * (w * (1.0 + w4) / den).real();
  const double g3 = ((1.0 + w6) / den).imag() - 0.5;
  const double g = g1 * g1 + g2 * g2 + g3 * g3;
  out[0] = g1 / g;
  out[1] = g2 / g;
  out[2] = g3 / g;
}

}  // namespace

// =============================================================================================

TriMesh make_icosphere(int subdivisions, double noise, std::uint64_t seed) {
  check_int("make_icosphere", "subdivisions", subdivisions, 0, 10);
  check_real("make_icosphere", "noise", noise, 0.0, 0.5);
  TriMesh m = unit_icosphere(subdivisions);
  if (noise > 0) {
    // Radial moves keep the central projection onto the sphere bijective, so faces stay outward
    // and non-degenerate (radius >= 1 - 0.5 * 1.06 > 0 even at level 0).
    const double amp = noise * mean_edge_length(m);
    SplitMix64 rng(seed);
    for (int v = 0; v < m.num_vertices(); ++v) m.V.row(v) *= 1.0 + amp * rng.uniform_pm1();
  }
  return m;
}

TriMesh make_icosphere_near(int target_vertices, double noise, std::uint64_t seed) {
  check_int("make_icosphere_near", "target_vertices", target_vertices, 1, icosphere_vertex_count(10));
  int s = 0;
  while (icosphere_vertex_count(s) < target_vertices) ++s;
  return make_icosphere(s, noise, seed);
}

TriMesh make_bumpy_blob(int subdivisions, double amplitude, std::uint64_t seed) {
  check_int("make_bumpy_blob", "subdivisions", subdivisions, 0, 10);
  check_real("make_bumpy_blob", "amplitude", amplitude, 0.0, 2.0);
  TriMesh m = unit_icosphere(subdivisions);
  constexpr int kBumps = 5;
  SplitMix64 rng(seed);
  double dir[kBumps][3], width2[kBumps], height[kBumps];
  for (int b = 0; b < kBumps; ++b) {
    double x, y, z, n2;
    do {
      x = rng.uniform_pm1();
      y = rng.uniform_pm1();
      z = rng.uniform_pm1();
      n2 = x * x + y * y + z * z;
    } while (n2 > 1.0 || n2 < 1e-4);
    const double n = std::sqrt(n2);
    dir[b][0] = x / n;
    dir[b][1] = y / n;
    dir[b][2] = z / n;
    const double sigma = 0.35 + 0.35 * rng.uniform01();  // chordal width
    width2[b] = 2.0 * sigma * sigma;
    height[b] = 0.5 + 0.5 * rng.uniform01();
  }
  // Radial height field (>= 1), so the blob stays star-shaped: outward and non-degenerate faces.
  for (int v = 0; v < m.num_vertices(); ++v) {
    double s = 0.0;
    for (int b = 0; b < kBumps; ++b) {
      double c2 = 0.0;
      for (int k = 0; k < 3; ++k) c2 += (m.V(v, k) - dir[b][k]) * (m.V(v, k) - dir[b][k]);
      s += height[b] * std::exp(-c2 / width2[b]);
    }
    m.V.row(v) *= 1.0 + amplitude * s;
  }
  return m;
}

TriMesh make_disk(int rings, double noise, double bump, std::uint64_t seed) {
  check_int("make_disk", "rings", rings, 1, 2000);
  check_real("make_disk", "noise", noise, 0.0, 0.25);
  check_finite("make_disk", "bump", bump);
  const DiskDomain d = disk_domain(rings, noise, seed);
  Builder b;
  b.v.reserve(3 * d.x.size());
  for (std::size_t v = 0; v < d.x.size(); ++v) {
    const double r2 = d.x[v] * d.x[v] + d.y[v] * d.y[v];
    b.add_vertex(d.x[v], d.y[v], bump * (1.0 - r2));
  }
  b.f = d.faces;
  return b.finish();
}

TriMesh make_torus(int n, int m, double R, double r, double noise, std::uint64_t seed) {
  check_int("make_torus", "n", n, 3, 1000000);
  check_int("make_torus", "m", m, 3, 1000000);
  check_size("make_torus", static_cast<long long>(n) * m);
  check_finite("make_torus", "R", R);
  if (!(std::isfinite(r) && r > 0 && r < R))
    throw InputError("make_torus: r must satisfy 0 < r < R (got r = " + str(r) + ", R = " + str(R) + ")");
  check_real("make_torus", "noise", noise, 0.0, 0.25);
  Builder b;
  b.v.reserve(3 * static_cast<std::size_t>(n) * m);
  GridNoise gn(noise, seed);
  const double du = 2.0 * kPi / n, dv = 2.0 * kPi / m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double eu, ev;
      gn.draw(false, eu, ev);
      const double u = (i + eu) * du, v = (j + ev) * dv;
      const double rho = R + r * std::cos(v);
      b.add_vertex(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
    }
  // d/du x d/dv points away from the tube's core, so CCW in (u, v) is outward.
  auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_quad(b, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return b.finish();
}

TriMesh make_annulus(int n, int m, double r0, double r1, double noise, std::uint64_t seed) {
  check_int("make_annulus", "n", n, 3, 1000000);
  check_int("make_annulus", "m", m, 1, 1000000);
  check_size("make_annulus", static_cast<long long>(n) * (m + 1));
  check_finite("make_annulus", "r1", r1);
  if (!(std::isfinite(r0) && r0 > 0 && r0 < r1))
    throw InputError("make_annulus: radii must satisfy 0 < r0 < r1 (got r0 = " + str(r0) +
                     ", r1 = " + str(r1) + ")");
  check_real("make_annulus", "noise", noise, 0.0, 0.25);
  Builder b;
  b.v.reserve(3 * static_cast<std::size_t>(n) * (m + 1));
  GridNoise gn(noise, seed);
  const double dt = 2.0 * kPi / n, dr = (r1 - r0) / m;
  // Vertex (j, i): ring j (radius r0 + j dr), angle i dt.
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      double et, er;
      gn.draw(j == 0 || j == m, et, er);
      const double t = (i + et) * dt, rad = r0 + (j + er) * dr;
      b.add_vertex(rad * std::cos(t), rad * std::sin(t), 0.0);
    }
  // (radius, angle) is a positively oriented frame of the plane: CCW seen from +z.
  auto id = [&](int j, int i) { return j * n + (i % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) add_quad(b, id(j, i), id(j + 1, i), id(j + 1, i + 1), id(j, i + 1));
  return b.finish();
}

TriMesh make_moebius(int n, int m, double noise, std::uint64_t seed) {
  check_int("make_moebius", "n", n, 3, 1000000);
  check_int("make_moebius", "m", m, 1, 1000000);
  check_size("make_moebius", static_cast<long long>(n) * (m + 1));
  check_real("make_moebius", "noise", noise, 0.0, 0.25);
  Builder b;
  b.v.reserve(3 * static_cast<std::size_t>(n) * (m + 1));
  GridNoise gn(noise, seed);
  constexpr double kHalfWidth = 0.4;
  const double du = 2.0 * kPi / n, dw = 2.0 / m;
  // f(u + 2 pi, -w) = f(u, w): the band is the strip [0, 2 pi] x [-1, 1] with that gluing.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= m; ++j) {
      double eu, ew;
      gn.draw(j == 0 || j == m, eu, ew);
      const double u = (i + eu) * du, w = kHalfWidth * (-1.0 + (j + ew) * dw);
      const double rho = 1.0 + w * std::cos(0.5 * u);
      b.add_vertex(rho * std::cos(u), rho * std::sin(u), w * std::sin(0.5 * u));
    }
  auto id = [&](int i, int j) {
    if (i == n) return m - j;  // column 0, flipped across
    return i * (m + 1) + j;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_quad(b, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return b.finish();
}

TriMesh make_klein_bottle(int n, int m, double noise, std::uint64_t seed) {
  check_int("make_klein_bottle", "n", n, 3, 1000000);
  check_int("make_klein_bottle", "m", m, 3, 1000000);
  check_size("make_klein_bottle", static_cast<long long>(n) * m);
  check_real("make_klein_bottle", "noise", noise, 0.0, 0.25);
  Builder b;
  b.v.reserve(3 * static_cast<std::size_t>(n) * m);
  GridNoise gn(noise, seed);
  constexpr double kA = 3.0;
  const double du = 2.0 * kPi / n, dv = 2.0 * kPi / m;
  // Figure-8 immersion: f(u + 2 pi, -v) = f(u, v). The v samples sit at (j + 1/2) dv, so the
  // flip v -> -v is j -> m - 1 - j, and at most one sample per u lies on the self-intersection
  // circle (v = 0 or pi): no two vertices share a position.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double eu, ev;
      gn.draw(false, eu, ev);
      const double u = (i + eu) * du, v = (j + 0.5 + ev) * dv;
      const double cu = std::cos(0.5 * u), su = std::sin(0.5 * u);
      const double rho = kA + cu * std::sin(v) - su * std::sin(2.0 * v);
      b.add_vertex(rho * std::cos(u), rho * std::sin(u), su * std::sin(v) + cu * std::sin(2.0 * v));
    }
  auto id = [&](int i, int j) {
    j %= m;
    if (i == n) return m - 1 - j;
    return i * m + j;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_quad(b, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return b.finish();
}

TriMesh make_projective_plane(int rings, double noise, std::uint64_t seed) {
  check_int("make_projective_plane", "rings", rings, 2, 2000);
  check_real("make_projective_plane", "noise", noise, 0.0, 0.25);
  const DiskDomain d = disk_domain(rings, noise, seed);
  // Glue boundary vertex k + 3 rings to k (the last 3 rings vertices are the dropped ones).
  const int sb = DiskDomain::ring_start(rings), half = 3 * rings;
  const int nv = sb + half;
  Builder b;
  b.v.reserve(3 * static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) {
    double p[3];
    boy_surface(d.x[v], d.y[v], p);
    b.add_vertex(p[0], p[1], p[2]);
  }
  b.f = d.faces;
  for (int& v : b.f)
    if (v >= nv) v -= half;
  return b.finish();
}

// ---------------------------------------------------------------------------------------------
// By name.

namespace {

struct GeneratorSpec {
  std::string name;
  std::vector<std::string> params;
  std::vector<std::string> int_params;  // subset of params that must be integral
  std::function<TriMesh(const std::function<double(const std::string&, double)>&)> make;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

const std::vector<GeneratorSpec>& specs() {
  using Get = std::function<double(const std::string&, double)>;
  auto I = [](const Get& g, const char* k, int def) { return static_cast<int>(g(k, def)); };
  auto S = [](const Get& g) { return static_cast<std::uint64_t>(g("seed", 1)); };
  static const std::vector<GeneratorSpec> table = {
      {"icosphere", {"subdivisions", "noise", "seed"}, {"subdivisions", "seed"},
       [=](const Get& g) { return make_icosphere(I(g, "subdivisions", 3), g("noise", 0), S(g)); }},
      {"icosphere_near", {"target_vertices", "noise", "seed"}, {"target_vertices", "seed"},
       [=](const Get& g) { return make_icosphere_near(I(g, "target_vertices", 642), g("noise", 0), S(g)); }},
      {"bumpy_blob", {"subdivisions", "amplitude", "seed"}, {"subdivisions", "seed"},
       [=](const Get& g) { return make_bumpy_blob(I(g, "subdivisions", 3), g("amplitude", 0.3), S(g)); }},
      {"disk", {"rings", "noise", "bump", "seed"}, {"rings", "seed"},
       [=](const Get& g) { return make_disk(I(g, "rings", 10), g("noise", 0), g("bump", 0), S(g)); }},
      {"torus", {"n", "m", "R", "r", "noise", "seed"}, {"n", "m", "seed"},
       [=](const Get& g) {
         return make_torus(I(g, "n", 32), I(g, "m", 16), g("R", 1.0), g("r", 0.4), g("noise", 0), S(g));
       }},
      {"annulus", {"n", "m", "r0", "r1", "noise", "seed"}, {"n", "m", "seed"},
       [=](const Get& g) {
         return make_annulus(I(g, "n", 32), I(g, "m", 8), g("r0", 0.5), g("r1", 1.0), g("noise", 0), S(g));
       }},
      {"moebius", {"n", "m", "noise", "seed"}, {"n", "m", "seed"},
       [=](const Get& g) { return make_moebius(I(g, "n", 32), I(g, "m", 4), g("noise", 0), S(g)); }},
      {"klein_bottle", {"n", "m", "noise", "seed"}, {"n", "m", "seed"},
       [=](const Get& g) { return make_klein_bottle(I(g, "n", 32), I(g, "m", 16), g("noise", 0), S(g)); }},
      {"projective_plane", {"rings", "noise", "seed"}, {"rings", "seed"},
       [=](const Get& g) { return make_projective_plane(I(g, "rings", 8), g("noise", 0), S(g)); }},
  };
  return table;
}

const GeneratorSpec& find_spec(const std::string& name) {
  for (const auto& s : specs())
    if (s.name == name) return s;
  throw InputError("unknown mesh generator '" + name + "' (valid: " + join(generator_names()) + ")");
}

}  // namespace

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& s : specs()) n.push_back(s.name);
    return n;
  }();
  return names;
}

const std::vector<std::string>& generator_parameters(const std::string& name) {
  return find_spec(name).params;
}

TriMesh make_generated(const std::string& name, const std::map<std::string, double>& params) {
  const GeneratorSpec& spec = find_spec(name);
  for (const auto& kv : params) {
    const std::string& k = kv.first;
    if (std::find(spec.params.begin(), spec.params.end(), k) == spec.params.end())
      throw InputError("generator '" + name + "': unknown parameter '" + k + "' (valid: " +
                       join(spec.params) + ")");
    if (std::find(spec.int_params.begin(), spec.int_params.end(), k) != spec.int_params.end()) {
      const double v = kv.second;
      const double hi = k == "seed" ? 9007199254740992.0 : static_cast<double>(std::numeric_limits<int>::max());
      if (!std::isfinite(v) || v != std::floor(v) || v < (k == "seed" ? 0.0 : -hi) || v > hi)
        throw InputError("generator '" + name + "': parameter '" + k + "' must be " +
                         (k == "seed" ? "a non-negative integer below 2^53" : "an integer") +
                         " (got " + str(v) + ")");
    }
  }
  auto get = [&](const std::string& k, double def) {
    auto it = params.find(k);
    return it == params.end() ? def : it->second;
  };
  return spec.make(get);
}

}  // namespace orb
