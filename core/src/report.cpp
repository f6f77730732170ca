// Mesh report on a face soup (CSR faces), so that it works on non-manifold and non-oriented
// inputs that EdgeTopology would refuse. Linear-time apart from small per-vertex sorts and the
// duplicate-vertex sort: undirected edges come from a bucket sort on the smaller endpoint.
#include "orbifold/core/report.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "edge_sort.h"
#include "huge_pages.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {

constexpr NameEntry<SurfaceType> kSurfaceNames[] = {
    {SurfaceType::Sphere, "sphere"},
    {SurfaceType::Disk, "disk"},
    {SurfaceType::Torus, "torus"},
    {SurfaceType::Annulus, "annulus"},
    {SurfaceType::MobiusBand, "mobius band"},
    {SurfaceType::KleinBottle, "klein bottle"},
    {SurfaceType::ProjectivePlane, "projective plane"},
    {SurfaceType::Other, "other"},
};

constexpr size_t kFirst = 5;  // offending items kept per problem

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(detail::make_huge(n, 0)) {
    for (size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
  }
  int find(int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      int& p = parent[static_cast<size_t>(x)];
      p = parent[static_cast<size_t>(p)];
      x = p;
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent[static_cast<size_t>(a)] = b;  // smaller id becomes the root
  }
};

void keep_first(std::vector<int>& v, int x) {
  if (v.size() < kFirst) v.push_back(x);
}
void keep_first_pair(std::vector<int>& v, int a, int b) {
  if (v.size() < 2 * kFirst) {
    v.push_back(a);
    v.push_back(b);
  }
}

std::string list_items(const std::vector<int>& v, int total) {
  std::string s = " (first: ";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  if (static_cast<size_t>(total) > v.size()) s += ", ...";
  return s + ")";
}
std::string list_pairs(const std::vector<int>& v, int total) {
  std::string s = " (first: ";
  for (size_t i = 0; i + 1 < v.size(); i += 2)
    s += (i ? ", " : "") + std::to_string(v[i]) + "-" + std::to_string(v[i + 1]);
  if (static_cast<size_t>(total) > v.size() / 2) s += ", ...";
  return s + ")";
}
std::string plural(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

MeshReport report_impl(const RowMat3d& V, const int* fstart, const int* fidx, int nf, const std::string& source,
                       EdgeTopology* topology) {
  MeshReport r;
  r.source = source;
  const int nv = static_cast<int>(V.rows());
  r.vertices = nv;
  r.faces = nf;
  const std::string src = source.empty() ? std::string("mesh") : source;
  if (nf > 0 && fstart[0] != 0) throw MeshError(src + ": face_start[0] is " + std::to_string(fstart[0]) + ", expected 0");
  for (int f = 0; f < nf; ++f)
    if (fstart[f + 1] < fstart[f])
      throw MeshError(src + ": face_start decreases at face " + std::to_string(f));
  const int nc = nf > 0 ? fstart[nf] : 0;  // corners (= half-edges)
  for (int f = 0; f < nf; ++f)
    for (int c = fstart[f]; c < fstart[f + 1]; ++c)
      if (fidx[c] < 0 || fidx[c] >= nv)
        throw MeshError(src + ": face " + std::to_string(f) + " has vertex index " + std::to_string(fidx[c]) +
                        " outside 0.." + std::to_string(nv - 1));

  // Vertices: finite, referenced.
  std::vector<char> finite = detail::make_huge<char>(static_cast<size_t>(nv), 1);
  std::vector<char> referenced = detail::make_huge<char>(static_cast<size_t>(nv), 0);
  for (int v = 0; v < nv; ++v)
    if (!(std::isfinite(V(v, 0)) && std::isfinite(V(v, 1)) && std::isfinite(V(v, 2)))) {
      finite[static_cast<size_t>(v)] = 0;
      ++r.nonfinite_vertices;
      keep_first(r.first_nonfinite_vertices, v);
    }
  for (int c = 0; c < nc; ++c) referenced[static_cast<size_t>(fidx[c])] = 1;
  int vref = 0;
  for (int v = 0; v < nv; ++v) {
    if (referenced[static_cast<size_t>(v)]) {
      ++vref;
    } else {
      ++r.unreferenced_vertices;
      keep_first(r.first_unreferenced_vertices, v);
    }
  }
  for (int f = 0; f < nf; ++f)
    if (fstart[f + 1] - fstart[f] != 3) {
      ++r.non_triangle_faces;
      keep_first(r.first_non_triangle_faces, f);
    }
  // Face of each corner: arithmetic for triangle meshes, a table otherwise.
  const bool tri = r.non_triangle_faces == 0;
  std::vector<int> face_of_table;
  if (!tri) {
    face_of_table = detail::make_huge(static_cast<size_t>(nc), 0);
    for (int f = 0; f < nf; ++f)
      for (int c = fstart[f]; c < fstart[f + 1]; ++c) face_of_table[static_cast<size_t>(c)] = f;
  }
  auto face_of = [&](int c) { return tri ? c / 3 : face_of_table[static_cast<size_t>(c)]; };
  auto next = [&](int c) {
    if (tri) return c % 3 == 2 ? c - 2 : c + 1;
    const int f = face_of_table[static_cast<size_t>(c)];
    return c + 1 == fstart[f + 1] ? fstart[f] : c + 1;
  };

  // The checks that do not need the edges: components, degenerate and duplicate faces, duplicate
  // vertices. (Run on a second thread beside the edge sort they were not faster on this project's
  // 2-core VM: 0.21 s either way at 655K under load, and slower on fresh memory, the two threads'
  // page faults contending.)
  UnionFind comp(static_cast<size_t>(nv));
  auto vertex_and_face_checks = [&] {
    // Components through shared vertices.
    for (int f = 0; f < nf; ++f)
      for (int c = fstart[f] + 1; c < fstart[f + 1]; ++c) comp.unite(fidx[fstart[f]], fidx[c]);
    for (int v = 0; v < nv; ++v)
      if (referenced[static_cast<size_t>(v)] && comp.find(v) == v) ++r.components;

    // Degenerate faces: repeated index, or |vector area| <= 1e-14 * (longest side)^2.
    std::vector<int> tmp;
    for (int f = 0; f < nf; ++f) {
      const int b = fstart[f], n = fstart[f + 1] - b;
      bool degenerate = n < 3;
      if (!degenerate && n == 3) {
        degenerate = fidx[b] == fidx[b + 1] || fidx[b] == fidx[b + 2] || fidx[b + 1] == fidx[b + 2];
      } else if (!degenerate) {
        tmp.assign(fidx + b, fidx + b + n);
        std::sort(tmp.begin(), tmp.end());
        degenerate = std::adjacent_find(tmp.begin(), tmp.end()) != tmp.end();
      }
      if (!degenerate) {
        const Eigen::Vector3d p0 = V.row(fidx[b]).transpose();
        Eigen::Vector3d area2 = Eigen::Vector3d::Zero();
        double lmax2 = 0;
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d a = V.row(fidx[b + k]).transpose(), c = V.row(fidx[b + (k + 1) % n]).transpose();
          lmax2 = std::max(lmax2, (c - a).squaredNorm());
          if (k >= 1 && k + 1 < n) area2 += (a - p0).cross(c - p0);
        }
        degenerate = 0.5 * area2.norm() <= 1e-14 * lmax2;  // false if anything is NaN
      }
      if (degenerate) {
        ++r.degenerate_faces;
        keep_first(r.first_degenerate_faces, f);
      }
    }

    // Duplicate faces: same vertex set. Sorted unique sets, bucketed by their smallest vertex.
    {
      std::vector<int> sstart = detail::make_huge(static_cast<size_t>(nf) + 1, 0), sidx;
      detail::reserve_huge(sidx, static_cast<size_t>(nc));
      for (int f = 0; f < nf; ++f) {
        const size_t b = sidx.size();
        if (fstart[f + 1] - fstart[f] == 3) {
          // Triangles: a three-element sorting network.
          int a = fidx[fstart[f]], c = fidx[fstart[f] + 1], d = fidx[fstart[f] + 2];
          if (a > c) std::swap(a, c);
          if (c > d) std::swap(c, d);
          if (a > c) std::swap(a, c);
          sidx.push_back(a);
          if (c != a) sidx.push_back(c);
          if (d != c) sidx.push_back(d);
        } else {
          sidx.insert(sidx.end(), fidx + fstart[f], fidx + fstart[f + 1]);
          std::sort(sidx.begin() + static_cast<long>(b), sidx.end());
          sidx.erase(std::unique(sidx.begin() + static_cast<long>(b), sidx.end()), sidx.end());
        }
        sstart[static_cast<size_t>(f) + 1] = static_cast<int>(sidx.size());
      }
      std::vector<int> fb = detail::make_huge(static_cast<size_t>(nv) + 1, 0);
      std::vector<int> order = detail::make_huge(static_cast<size_t>(nf), 0);
      for (int f = 0; f < nf; ++f)
        if (sstart[static_cast<size_t>(f) + 1] > sstart[static_cast<size_t>(f)])
          ++fb[static_cast<size_t>(sidx[static_cast<size_t>(sstart[static_cast<size_t>(f)])])];
      for (int v = 1; v <= nv; ++v) fb[static_cast<size_t>(v)] += fb[static_cast<size_t>(v) - 1];
      for (int f = nf - 1; f >= 0; --f)
        if (sstart[static_cast<size_t>(f) + 1] > sstart[static_cast<size_t>(f)])
          order[static_cast<size_t>(--fb[static_cast<size_t>(sidx[static_cast<size_t>(sstart[static_cast<size_t>(f)])])])] = f;
      auto set_of = [&](int f) {
        return std::make_pair(sidx.begin() + sstart[static_cast<size_t>(f)], sidx.begin() + sstart[static_cast<size_t>(f) + 1]);
      };
      auto less = [&](int a, int b) {
        auto [a0, a1] = set_of(a);
        auto [b0, b1] = set_of(b);
        if (a1 - a0 != b1 - b0) return a1 - a0 < b1 - b0;
        if (std::lexicographical_compare(a0, a1, b0, b1)) return true;
        if (std::lexicographical_compare(b0, b1, a0, a1)) return false;
        return a < b;
      };
      auto equal = [&](int a, int b) {
        auto [a0, a1] = set_of(a);
        auto [b0, b1] = set_of(b);
        return a1 - a0 == b1 - b0 && std::equal(a0, a1, b0);
      };
      std::vector<int> dups;
      for (int v = 0; v < nv; ++v) {
        const int b = fb[static_cast<size_t>(v)], e = fb[static_cast<size_t>(v) + 1];
        if (e - b < 2) continue;
        std::sort(order.begin() + b, order.begin() + e, less);
        for (int i = b + 1; i < e; ++i)
          if (equal(order[static_cast<size_t>(i) - 1], order[static_cast<size_t>(i)])) dups.push_back(order[static_cast<size_t>(i)]);
      }
      r.duplicate_faces = static_cast<int>(dups.size());
      std::sort(dups.begin(), dups.end());
      for (size_t i = 0; i < dups.size() && i < kFirst; ++i) r.first_duplicate_faces.push_back(dups[i]);
    }

    // Duplicate vertices: exact coordinate equality among finite vertices, by an open-addressing
    // hash of the coordinates (-0 counted equal to 0, as == does): each vertex equal to an earlier
    // one counts once.
    {
      auto bits = [](double x) {
        if (x == 0) x = 0;  // -0 -> +0
        std::uint64_t u;
        std::memcpy(&u, &x, sizeof u);
        return u;
      };
      size_t cap = 16;
      while (cap < 2 * static_cast<size_t>(nv)) cap *= 2;
      std::vector<int> slot = detail::make_huge<int>(cap, -1);
      for (int v = 0; v < nv; ++v) {
        if (!finite[static_cast<size_t>(v)]) continue;
        std::uint64_t h = bits(V(v, 0)) * 0x9E3779B97F4A7C15ull;
        h ^= bits(V(v, 1)) + 0xBF58476D1CE4E5B9ull + (h << 6) + (h >> 2);
        h ^= bits(V(v, 2)) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
        h ^= h >> 31;
        for (size_t q = h & (cap - 1);; q = (q + 1) & (cap - 1)) {
          const int w = slot[q];
          if (w < 0) { slot[q] = v; break; }
          if (V(w, 0) == V(v, 0) && V(w, 1) == V(v, 1) && V(w, 2) == V(v, 2)) { ++r.duplicate_vertices; break; }
        }
      }
    }
  };
  vertex_and_face_checks();

  // Undirected edges: half-edge c goes fidx[c] -> fidx[next(c)]; self-loops (repeated consecutive
  // index) are not edges. Bucket on the smaller endpoint, sort (larger endpoint, half-edge).
  // Counting sort: bstart[v] counts, then holds bucket ends, then (filled backwards) bucket starts.
  std::vector<int> bstart = detail::make_huge(static_cast<size_t>(nv) + 1, 0);
  for (int c = 0; c < nc; ++c) {
    const int u = fidx[c], w = fidx[next(c)];
    if (u != w) ++bstart[static_cast<size_t>(std::min(u, w))];
  }
  for (int v = 1; v <= nv; ++v) bstart[static_cast<size_t>(v)] += bstart[static_cast<size_t>(v) - 1];
  const int nhe = bstart[static_cast<size_t>(nv)];
  std::vector<std::uint64_t> key = detail::make_huge<std::uint64_t>(static_cast<size_t>(nhe), 0);
  for (int c = nc - 1; c >= 0; --c) {
    const int u = fidx[c], w = fidx[next(c)];
    if (u == w) continue;
    key[static_cast<size_t>(--bstart[static_cast<size_t>(std::min(u, w))])] =
        (static_cast<std::uint64_t>(std::max(u, w)) << 32) | static_cast<std::uint32_t>(c);
  }
  std::vector<int> edge_first;  // edge e owns key[edge_first[e] .. edge_first[e+1])
  std::vector<int> edge_lo;     // smaller endpoint of edge e
  {
    // Sort each bucket and count the edges first, so that the edge arrays are allocated once.
    size_t count = 0;
    for (int v = 0; v < nv; ++v) {
      const int b = bstart[static_cast<size_t>(v)], e = bstart[static_cast<size_t>(v) + 1];
      std::sort(key.begin() + b, key.begin() + e);
      for (int i = b; i < e; ++i) count += i == b || (key[static_cast<size_t>(i)] >> 32) != (key[static_cast<size_t>(i) - 1] >> 32);
    }
    detail::reserve_huge(edge_first, count + 1);
    detail::reserve_huge(edge_lo, count);
  }
  for (int v = 0; v < nv; ++v) {
    const int b = bstart[static_cast<size_t>(v)], e = bstart[static_cast<size_t>(v) + 1];
    for (int i = b; i < e;) {
      const std::uint64_t w = key[static_cast<size_t>(i)] >> 32;
      int j = i;
      while (j < e && (key[static_cast<size_t>(j)] >> 32) == w) ++j;
      edge_first.push_back(i);
      edge_lo.push_back(v);
      i = j;
    }
  }
  const int ne = static_cast<int>(edge_first.size());
  edge_first.push_back(nhe);
  r.edges = ne;
  auto he_of = [&](int i) { return static_cast<int>(static_cast<std::uint32_t>(key[static_cast<size_t>(i)])); };
  auto edge_hi = [&](int e) { return static_cast<int>(key[static_cast<size_t>(edge_first[static_cast<size_t>(e)])] >> 32); };
  auto edge_n = [&](int e) { return edge_first[static_cast<size_t>(e) + 1] - edge_first[static_cast<size_t>(e)]; };

  UnionFind loops(static_cast<size_t>(nv));
  std::vector<char> on_boundary = detail::make_huge<char>(static_cast<size_t>(nv), 0);
  for (int e = 0; e < ne; ++e) {
    const int n = edge_n(e), lo = edge_lo[static_cast<size_t>(e)], hi = edge_hi(e);
    if (n == 1) {
      ++r.boundary_edges;
      loops.unite(lo, hi);
      on_boundary[static_cast<size_t>(lo)] = on_boundary[static_cast<size_t>(hi)] = 1;
    } else if (n == 2) {
      const int h1 = he_of(edge_first[static_cast<size_t>(e)]), h2 = he_of(edge_first[static_cast<size_t>(e)] + 1);
      if ((fidx[h1] == lo) == (fidx[h2] == lo)) {
        ++r.misoriented_edges;
        keep_first_pair(r.first_misoriented_edges_v, lo, hi);
      }
    } else {
      ++r.nonmanifold_edges;
      keep_first_pair(r.first_nonmanifold_edges_v, lo, hi);
    }
  }
  r.edge_manifold = r.nonmanifold_edges == 0;
  // A triangle mesh without repeated vertices in a face has no self-loop side (nhe == nc): its
  // sorted sides are exactly those EdgeTopology sorts.
  if (topology && tri && r.edge_manifold && nhe == nc)
    detail::build_edge_topology(*topology, nv, nf, bstart.data(), key.data());
  r.oriented = r.edge_manifold && r.misoriented_edges == 0;
  for (int v = 0; v < nv; ++v)
    if (on_boundary[static_cast<size_t>(v)] && loops.find(v) == v) ++r.boundary_loops;

  // Fans: corners at a vertex joined through edges with exactly two faces.
  {
    UnionFind fan(static_cast<size_t>(nc));
    for (int e = 0; e < ne; ++e) {
      if (edge_n(e) != 2) continue;
      const int h1 = he_of(edge_first[static_cast<size_t>(e)]), h2 = he_of(edge_first[static_cast<size_t>(e)] + 1);
      const int lo = edge_lo[static_cast<size_t>(e)];
      // Corner of half-edge h at its start is h, at its end next(h).
      const int a1 = fidx[h1] == lo ? h1 : next(h1), b1 = fidx[h1] == lo ? next(h1) : h1;
      const int a2 = fidx[h2] == lo ? h2 : next(h2), b2 = fidx[h2] == lo ? next(h2) : h2;
      fan.unite(a1, a2);
      fan.unite(b1, b2);
    }
    std::vector<int> fans = detail::make_huge(static_cast<size_t>(nv), 0);
    for (int c = 0; c < nc; ++c)
      if (fan.find(c) == c) ++fans[static_cast<size_t>(fidx[c])];
    for (int v = 0; v < nv; ++v)
      if (fans[static_cast<size_t>(v)] > 1) {
        ++r.nonmanifold_vertices;
        keep_first(r.first_nonmanifold_vertices, v);
      }
    r.vertex_manifold = r.nonmanifold_vertices == 0;
  }

  // Orientability: propagate a flip bit across two-face edges (flip differs iff the two faces
  // traverse the edge in the same direction). A non-manifold edge cannot be used once in each
  // direction whatever the flips, so such a mesh is not orientable.
  r.orientable = r.edge_manifold;
  if (r.orientable && !r.oriented) {
    std::vector<int> he_edge = detail::make_huge(static_cast<size_t>(nc), -1);  // edge of each half-edge
    for (int e = 0; e < ne; ++e)
      for (int i = edge_first[static_cast<size_t>(e)]; i < edge_first[static_cast<size_t>(e) + 1]; ++i)
        he_edge[static_cast<size_t>(he_of(i))] = e;
    std::vector<signed char> flip = detail::make_huge<signed char>(static_cast<size_t>(nf), -1);
    std::vector<int> stack;
    for (int s = 0; s < nf && r.orientable; ++s) {
      if (flip[static_cast<size_t>(s)] >= 0) continue;
      flip[static_cast<size_t>(s)] = 0;
      stack.push_back(s);
      while (!stack.empty() && r.orientable) {
        const int f = stack.back();
        stack.pop_back();
        for (int c = fstart[f]; c < fstart[f + 1]; ++c) {
          const int e = he_edge[static_cast<size_t>(c)];
          if (e < 0 || edge_n(e) != 2) continue;
          const int h1 = he_of(edge_first[static_cast<size_t>(e)]), h2 = he_of(edge_first[static_cast<size_t>(e)] + 1);
          const int other = h1 == c ? h2 : h1;
          const int g = face_of(other);
          const bool same_dir = fidx[c] == fidx[other];
          const signed char want = static_cast<signed char>(flip[static_cast<size_t>(f)] ^ (same_dir ? 1 : 0));
          if (flip[static_cast<size_t>(g)] < 0) {
            flip[static_cast<size_t>(g)] = want;
            stack.push_back(g);
          } else if (flip[static_cast<size_t>(g)] != want) {
            r.orientable = false;
            break;
          }
        }
      }
      stack.clear();
    }
  }

  r.euler_characteristic = vref - ne + nf;

  // Genus and surface type (manifold only).
  if (r.edge_manifold && r.vertex_manifold && r.components >= 1) {
    if (r.components == 1) {
      const int d = 2 - r.euler_characteristic - r.boundary_loops;
      r.genus = r.orientable ? d / 2 : d;
    } else if (r.orientable) {
      // Per component: chi_i and b_i, keyed by the component root of each vertex.
      std::vector<int> chi = detail::make_huge(static_cast<size_t>(nv), 0);
      std::vector<int> b = detail::make_huge(static_cast<size_t>(nv), 0);
      for (int v = 0; v < nv; ++v) {
        if (!referenced[static_cast<size_t>(v)]) continue;
        const int root = comp.find(v);
        ++chi[static_cast<size_t>(root)];
        if (on_boundary[static_cast<size_t>(v)] && loops.find(v) == v) ++b[static_cast<size_t>(root)];
      }
      for (int e = 0; e < ne; ++e) --chi[static_cast<size_t>(comp.find(edge_lo[static_cast<size_t>(e)]))];
      for (int f = 0; f < nf; ++f)
        if (fstart[f + 1] > fstart[f]) ++chi[static_cast<size_t>(comp.find(fidx[fstart[f]]))];
      int g = 0;
      for (int v = 0; v < nv; ++v)
        if (referenced[static_cast<size_t>(v)] && comp.find(v) == v)
          g += (2 - chi[static_cast<size_t>(v)] - b[static_cast<size_t>(v)]) / 2;
      r.genus = g;
    }
    if (r.components == 1) {
      const int chi = r.euler_characteristic, nb = r.boundary_loops;
      const bool closed = nb == 0;
      SurfaceType t = SurfaceType::Other;
      if (r.orientable) {
        if (closed && chi == 2) t = SurfaceType::Sphere;
        else if (chi == 1 && nb == 1) t = SurfaceType::Disk;
        else if (closed && chi == 0) t = SurfaceType::Torus;
        else if (chi == 0 && nb == 2) t = SurfaceType::Annulus;
      } else {
        if (chi == 0 && nb == 1) t = SurfaceType::MobiusBand;
        else if (closed && chi == 0) t = SurfaceType::KleinBottle;
        else if (closed && chi == 1) t = SurfaceType::ProjectivePlane;
      }
      r.surface = t;
    }
  }
  return r;
}

}  // namespace

ORB_DEFINE_NAME_TABLE(SurfaceType, "topology", kSurfaceNames, all_surface_types)
SurfaceType surface_type_from_string(const std::string& s) { return value_of<SurfaceType>(s); }

MeshReport make_report(const PolyMesh& m) {
  if (m.face_start.empty()) throw MeshError((m.source.empty() ? "mesh" : m.source) + ": face_start is empty");
  const int nf = m.num_faces();
  if (static_cast<size_t>(m.face_start.back()) > m.face_index.size())
    throw MeshError((m.source.empty() ? "mesh" : m.source) + ": face_start ends at " +
                    std::to_string(m.face_start.back()) + ", past face_index (" +
                    std::to_string(m.face_index.size()) + ")");
  return report_impl(m.V, m.face_start.data(), m.face_index.data(), nf, m.source, nullptr);
}

MeshReport make_report(const TriMesh& m) { return make_report(m, nullptr); }

MeshReport make_report(const TriMesh& m, EdgeTopology* topology) {
  const int nf = m.num_faces();
  std::vector<int> fs = detail::make_huge(static_cast<size_t>(nf) + 1, 0);
  for (int f = 0; f <= nf; ++f) fs[static_cast<size_t>(f)] = 3 * f;
  return report_impl(m.V, fs.data(), m.F.data(), nf, "", topology);
}

std::vector<std::string> MeshReport::problems() const {
  std::vector<std::string> p;
  if (faces == 0) p.push_back("mesh has no faces");
  if (nonfinite_vertices > 0)
    p.push_back(plural(nonfinite_vertices, "vertex", "vertices") + " with NaN/Inf coordinates" +
                list_items(first_nonfinite_vertices, nonfinite_vertices));
  if (non_triangle_faces > 0)
    p.push_back(plural(non_triangle_faces, "non-triangle face", "non-triangle faces") +
                list_items(first_non_triangle_faces, non_triangle_faces));
  if (components > 1) p.push_back(std::to_string(components) + " components");
  if (nonmanifold_edges > 0)
    p.push_back(plural(nonmanifold_edges, "non-manifold edge", "non-manifold edges") +
                list_pairs(first_nonmanifold_edges_v, nonmanifold_edges));
  if (nonmanifold_vertices > 0)
    p.push_back(plural(nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                list_items(first_nonmanifold_vertices, nonmanifold_vertices));
  if (degenerate_faces > 0)
    p.push_back(plural(degenerate_faces, "degenerate face", "degenerate faces") +
                list_items(first_degenerate_faces, degenerate_faces));
  if (duplicate_faces > 0)
    p.push_back(plural(duplicate_faces, "duplicate face", "duplicate faces") +
                list_items(first_duplicate_faces, duplicate_faces));
  if (unreferenced_vertices > 0)
    p.push_back("mesh has " + plural(unreferenced_vertices, "unreferenced vertex", "unreferenced vertices") +
                list_items(first_unreferenced_vertices, unreferenced_vertices));
  if (orientable && !oriented)
    p.push_back("not consistently oriented: " +
                plural(misoriented_edges, "edge is", "edges are") + " used twice in the same direction" +
                list_pairs(first_misoriented_edges_v, misoriented_edges));
  return p;
}

bool MeshReport::clean() const { return problems().empty(); }

std::string MeshReport::topology_string() const {
  std::string s = std::string(to_string(surface)) + " (chi=" + std::to_string(euler_characteristic) + ", " +
                  plural(boundary_loops, "boundary loop", "boundary loops");
  if (surface == SurfaceType::Other) {
    if (components != 1) s += ", " + plural(components, "component", "components");
    if (!edge_manifold || !vertex_manifold) {
      s += ", non-manifold";
    } else if (genus >= 0) {
      s += orientable ? ", genus " + std::to_string(genus) : ", " + plural(genus, "crosscap", "crosscaps");
    }
  }
  if (!orientable && edge_manifold) s += ", non-orientable";
  return s + ")";
}

std::string MeshReport::text() const {
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  std::ostringstream s;
  s << "mesh" << (source.empty() ? "" : " " + source) << ": " << vertices << " vertices, " << faces << " faces, "
    << edges << " edges\n";
  s << "  topology: " << topology_string() << "\n";
  s << "  " << plural(components, "component", "components") << ", boundary: "
    << plural(boundary_edges, "edge", "edges") << " in " << plural(boundary_loops, "loop", "loops") << ", "
    << (orientable ? "genus " : "crosscaps ") << (genus >= 0 ? std::to_string(genus) : std::string("n/a")) << "\n";
  s << "  edge-manifold " << yes(edge_manifold) << ", vertex-manifold " << yes(vertex_manifold) << ", oriented "
    << yes(oriented) << ", orientable " << yes(orientable) << "\n";
  s << "  non-triangle faces " << non_triangle_faces << ", degenerate faces " << degenerate_faces
    << ", duplicate faces " << duplicate_faces << "\n";
  s << "  unreferenced vertices " << unreferenced_vertices << ", duplicate vertex positions " << duplicate_vertices
    << ", NaN/Inf vertices " << nonfinite_vertices << "\n";
  const auto p = problems();
  if (p.empty()) {
    s << "  clean\n";
  } else {
    s << "  problems:\n";
    for (const auto& line : p) s << "    - " << line << "\n";
  }
  return s.str();
}

void require_clean(const MeshReport& r, const std::string& what) {
  const auto p = r.problems();
  if (p.empty()) return;
  std::string msg = what + ": ";
  if (!r.source.empty()) msg += r.source + ": ";
  for (size_t i = 0; i < p.size(); ++i) msg += (i ? "; " : "") + p[i];
  throw MeshError(msg);
}

}  // namespace orb
