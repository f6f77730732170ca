// Safe mesh repairs on request (see repair.h). Every step works on a polygon soup in CSR form and
// logs what it changed; nothing is dropped or merged without a line in the log.
#include "orbifold/core/repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_set>
#include <utility>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"

namespace orb {

namespace {

std::string plural(long long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Faces in CSR form (the working copy).
struct Soup {
  std::vector<int> start{0};
  std::vector<int> index;
  int num_faces() const { return static_cast<int>(start.size()) - 1; }
  int size(int f) const { return start[static_cast<size_t>(f) + 1] - start[static_cast<size_t>(f)]; }
  const int* begin(int f) const { return index.data() + start[static_cast<size_t>(f)]; }
};

void check_input(const PolyMesh& m) {
  const std::string src = m.source.empty() ? std::string("mesh") : m.source;
  if (m.face_start.empty()) throw MeshError(src + ": face_start is empty");
  if (m.face_start[0] != 0) throw MeshError(src + ": face_start[0] is " + std::to_string(m.face_start[0]) + ", expected 0");
  const int nf = m.num_faces();
  for (int f = 0; f < nf; ++f)
    if (m.face_start[static_cast<size_t>(f) + 1] < m.face_start[static_cast<size_t>(f)])
      throw MeshError(src + ": face_start decreases at face " + std::to_string(f));
  if (static_cast<size_t>(m.face_start.back()) > m.face_index.size())
    throw MeshError(src + ": face_start ends at " + std::to_string(m.face_start.back()) + ", past face_index (" +
                    std::to_string(m.face_index.size()) + ")");
  const int nv = static_cast<int>(m.V.rows());
  for (int f = 0; f < nf; ++f)
    for (int c = m.face_start[static_cast<size_t>(f)]; c < m.face_start[static_cast<size_t>(f) + 1]; ++c) {
      const int v = m.face_index[static_cast<size_t>(c)];
      if (v < 0 || v >= nv)
        throw MeshError(src + ": face " + std::to_string(f) + " has vertex index " + std::to_string(v) +
                        " outside 0.." + std::to_string(nv - 1));
    }
}

/// Vertex -> faces incidence (CSR), each face listed once per vertex even if it repeats it.
void vertex_faces(const Soup& s, int nv, std::vector<int>& vstart, std::vector<int>& vface) {
  vstart.assign(static_cast<size_t>(nv) + 1, 0);
  const int nf = s.num_faces();
  for (int f = 0; f < nf; ++f)
    for (int c = s.start[static_cast<size_t>(f)]; c < s.start[static_cast<size_t>(f) + 1]; ++c)
      ++vstart[static_cast<size_t>(s.index[static_cast<size_t>(c)]) + 1];
  for (int v = 0; v < nv; ++v) vstart[static_cast<size_t>(v) + 1] += vstart[static_cast<size_t>(v)];
  vface.assign(static_cast<size_t>(vstart[static_cast<size_t>(nv)]), -1);
  std::vector<int> fill(vstart.begin(), vstart.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int c = s.start[static_cast<size_t>(f)]; c < s.start[static_cast<size_t>(f) + 1]; ++c) {
      const int v = s.index[static_cast<size_t>(c)];
      const int at = fill[static_cast<size_t>(v)];
      if (at > vstart[static_cast<size_t>(v)] && vface[static_cast<size_t>(at) - 1] == f) continue;  // repeated in f
      vface[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] = f;
    }
  // Compact away the slots of repeated corners.
  std::vector<int> ns(static_cast<size_t>(nv) + 1, 0);
  size_t w = 0;
  for (int v = 0; v < nv; ++v) {
    ns[static_cast<size_t>(v)] = static_cast<int>(w);
    for (int i = vstart[static_cast<size_t>(v)]; i < fill[static_cast<size_t>(v)]; ++i) vface[w++] = vface[static_cast<size_t>(i)];
  }
  ns[static_cast<size_t>(nv)] = static_cast<int>(w);
  vface.resize(w);
  vstart.swap(ns);
}

/// Is vertex r manifold in the soup: no face uses it twice, every edge at it has <= 2 faces, its
/// faces form one fan (joined across edges with exactly two faces), no two of them share the
/// same vertex set.
bool manifold_at(const Soup& s, int r, const int* faces, int nfaces) {
  if (nfaces == 0) return true;
  struct Side { int w, f; };
  std::vector<Side> sides;
  sides.reserve(static_cast<size_t>(nfaces) * 2);
  for (int i = 0; i < nfaces; ++i) {
    const int f = faces[i], n = s.size(f);
    const int* v = s.begin(f);
    int uses = 0;
    for (int k = 0; k < n; ++k) {
      if (v[k] != r) continue;
      ++uses;
      const int nx = v[(k + 1) % n], pv = v[(k + n - 1) % n];
      if (nx != r) sides.push_back({nx, f});
      if (pv != r && pv != nx) sides.push_back({pv, f});
    }
    if (uses != 1) return false;
  }
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) { return a.w != b.w ? a.w < b.w : a.f < b.f; });
  // Fans: union faces (by position in `faces`) across edges with exactly two faces.
  std::vector<int> parent(static_cast<size_t>(nfaces));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  auto pos_of = [&](int f) { return static_cast<int>(std::lower_bound(faces, faces + nfaces, f) - faces); };
  int fans = nfaces;
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].w == sides[i].w) ++j;
    if (j - i > 2) return false;
    if (j - i == 2) {
      if (sides[i].f == sides[i + 1].f) return false;  // one face on both sides of the edge
      const int a = find(pos_of(sides[i].f)), b = find(pos_of(sides[i + 1].f));
      if (a != b) { parent[static_cast<size_t>(a)] = b; --fans; }
    }
    i = j;
  }
  if (fans != 1) return false;
  // Duplicate vertex sets among the faces at r.
  std::vector<std::vector<int>> sets(static_cast<size_t>(nfaces));
  for (int i = 0; i < nfaces; ++i) {
    sets[static_cast<size_t>(i)].assign(s.begin(faces[i]), s.begin(faces[i]) + s.size(faces[i]));
    std::sort(sets[static_cast<size_t>(i)].begin(), sets[static_cast<size_t>(i)].end());
  }
  std::sort(sets.begin(), sets.end());
  return std::adjacent_find(sets.begin(), sets.end()) == sets.end();
}

struct WeldGroup {
  int rep;                    // the smallest vertex id of the group
  std::vector<int> members;   // all ids, ascending (members[0] == rep)
  bool active = true;
};

/// Welds exact duplicates where safe; `map` gets the vertex each vertex is merged into.
void weld(const RowMat3d& V, const std::vector<char>& referenced, Soup& soup, std::vector<int>& map,
          RepairLog& log) {
  const int nv = static_cast<int>(V.rows());
  map.resize(static_cast<size_t>(nv));
  std::iota(map.begin(), map.end(), 0);
  std::vector<int> order;
  order.reserve(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v)
    if (referenced[static_cast<size_t>(v)] && std::isfinite(V(v, 0)) && std::isfinite(V(v, 1)) && std::isfinite(V(v, 2)))
      order.push_back(v);
  auto less = [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (V(a, k) != V(b, k)) return V(a, k) < V(b, k);
    return a < b;
  };
  auto same = [&](int a, int b) { return V(a, 0) == V(b, 0) && V(a, 1) == V(b, 1) && V(a, 2) == V(b, 2); };
  std::sort(order.begin(), order.end(), less);
  std::vector<WeldGroup> groups;
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (j < order.size() && same(order[i], order[j])) ++j;
    if (j - i > 1) {
      WeldGroup g;
      g.members.assign(order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(j));
      g.rep = g.members.front();
      groups.push_back(std::move(g));
    }
    i = j;
  }
  if (groups.empty()) return;

  const Soup original = soup;
  auto apply = [&]() {
    std::iota(map.begin(), map.end(), 0);
    for (const WeldGroup& g : groups)
      if (g.active)
        for (int v : g.members) map[static_cast<size_t>(v)] = g.rep;
    for (size_t c = 0; c < soup.index.size(); ++c) soup.index[c] = map[static_cast<size_t>(original.index[c])];
  };
  // Undoing an unsafe group can split a fan of a neighbouring welded vertex, so recheck until stable.
  std::vector<int> vstart, vface;
  for (bool changed = true; changed;) {
    changed = false;
    apply();
    vertex_faces(soup, nv, vstart, vface);
    for (WeldGroup& g : groups) {
      if (!g.active) continue;
      const int b = vstart[static_cast<size_t>(g.rep)], e = vstart[static_cast<size_t>(g.rep) + 1];
      if (!manifold_at(soup, g.rep, vface.data() + b, e - b)) {
        g.active = false;
        changed = true;
      }
    }
  }
  int welded = 0, positions = 0, kept = 0, kept_positions = 0;
  std::string first_kept;
  for (const WeldGroup& g : groups) {
    const int extra = static_cast<int>(g.members.size()) - 1;
    if (g.active) {
      welded += extra;
      ++positions;
    } else {
      kept += extra;
      if (kept_positions++ < 3) {
        std::string ids;
        for (size_t i = 0; i < g.members.size() && i < 4; ++i) ids += (i ? "/" : "") + std::to_string(g.members[i]);
        if (g.members.size() > 4) ids += "/...";
        first_kept += (first_kept.empty() ? "" : ", ") + ids;
      }
    }
  }
  log.welded_vertices = welded;
  log.unwelded_duplicates = kept;
  if (welded > 0)
    log.actions.push_back("welded " + plural(welded, "duplicate vertex", "duplicate vertices") + " (at " +
                          plural(positions, "position", "positions") + ")");
  if (kept > 0)
    log.actions.push_back("kept " + plural(kept, "duplicate vertex", "duplicate vertices") +
                          " apart: welding would make the surface non-manifold there (first: " + first_kept +
                          (kept_positions > 3 ? ", ..." : "") + ")");
}

/// Consistent orientation per face patch (faces joined across edges with exactly two faces).
void orient(Soup& soup, RepairLog& log) {
  const int nf = soup.num_faces();
  // Half-edges keyed by (min, max) endpoint.
  struct HE { int lo, hi, c, f; };
  std::vector<HE> he;
  he.reserve(soup.index.size());
  for (int f = 0; f < nf; ++f) {
    const int n = soup.size(f);
    const int* v = soup.begin(f);
    for (int k = 0; k < n; ++k) {
      const int a = v[k], b = v[(k + 1) % n];
      if (a == b) continue;
      he.push_back({std::min(a, b), std::max(a, b), soup.start[static_cast<size_t>(f)] + k, f});
    }
  }
  std::sort(he.begin(), he.end(), [](const HE& x, const HE& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.c < y.c;
  });
  // Adjacency across edges with exactly two half-edges in different faces: (face, other face, same direction).
  struct Adj { int g; bool same_dir; };
  std::vector<int> astart(static_cast<size_t>(nf) + 1, 0);
  std::vector<std::pair<int, int>> pairs;  // indices into he
  for (size_t i = 0; i < he.size();) {
    size_t j = i + 1;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi) ++j;
    if (j - i == 2 && he[i].f != he[i + 1].f) {
      pairs.emplace_back(static_cast<int>(i), static_cast<int>(i + 1));
      ++astart[static_cast<size_t>(he[i].f) + 1];
      ++astart[static_cast<size_t>(he[i + 1].f) + 1];
    }
    i = j;
  }
  for (int f = 0; f < nf; ++f) astart[static_cast<size_t>(f) + 1] += astart[static_cast<size_t>(f)];
  std::vector<Adj> adj(static_cast<size_t>(astart[static_cast<size_t>(nf)]));
  {
    std::vector<int> fill(astart.begin(), astart.end() - 1);
    for (const auto& [i, j] : pairs) {
      const HE &x = he[static_cast<size_t>(i)], &y = he[static_cast<size_t>(j)];
      const bool same = soup.index[static_cast<size_t>(x.c)] == soup.index[static_cast<size_t>(y.c)];
      adj[static_cast<size_t>(fill[static_cast<size_t>(x.f)]++)] = {y.f, same};
      adj[static_cast<size_t>(fill[static_cast<size_t>(y.f)]++)] = {x.f, same};
    }
  }
  std::vector<signed char> flip(static_cast<size_t>(nf), -1);
  std::vector<int> patch, stack;
  int flipped = 0, patches_fixed = 0, bad = 0, bad_faces = 0;
  for (int s = 0; s < nf; ++s) {
    if (flip[static_cast<size_t>(s)] >= 0) continue;
    patch.clear();
    flip[static_cast<size_t>(s)] = 0;
    stack.push_back(s);
    bool ok = true;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      patch.push_back(f);
      for (int a = astart[static_cast<size_t>(f)]; a < astart[static_cast<size_t>(f) + 1]; ++a) {
        const int g = adj[static_cast<size_t>(a)].g;
        const signed char want = static_cast<signed char>(flip[static_cast<size_t>(f)] ^ (adj[static_cast<size_t>(a)].same_dir ? 1 : 0));
        if (flip[static_cast<size_t>(g)] < 0) {
          flip[static_cast<size_t>(g)] = want;
          stack.push_back(g);
        } else if (flip[static_cast<size_t>(g)] != want) {
          ok = false;
        }
      }
    }
    if (!ok) {
      ++bad;
      bad_faces += static_cast<int>(patch.size());
      for (int f : patch) flip[static_cast<size_t>(f)] = 0;
      continue;
    }
    int ones = 0;
    for (int f : patch) ones += flip[static_cast<size_t>(f)];
    if (2 * ones > static_cast<int>(patch.size()))
      for (int f : patch) flip[static_cast<size_t>(f)] ^= 1;
    const int n = 2 * ones > static_cast<int>(patch.size()) ? static_cast<int>(patch.size()) - ones : ones;
    if (n > 0) {
      flipped += n;
      ++patches_fixed;
    }
  }
  for (int f = 0; f < nf; ++f)
    if (flip[static_cast<size_t>(f)] == 1) {
      // Reverse, keeping the first vertex: (a, b, c, d) -> (a, d, c, b).
      int* v = soup.index.data() + soup.start[static_cast<size_t>(f)];
      std::reverse(v + 1, v + soup.size(f));
    }
  log.flipped_faces = flipped;
  log.non_orientable_patches = bad;
  if (flipped > 0)
    log.actions.push_back("flipped " + plural(flipped, "face", "faces") + " to orient " +
                          plural(patches_fixed, "face patch", "face patches") + " consistently");
  if (bad > 0)
    log.actions.push_back("left the orientation of " + plural(bad, "non-orientable face patch", "non-orientable face patches") +
                          " (" + plural(bad_faces, "face", "faces") + ") as it was");
}

/// Keeps the component with the most faces.
void keep_largest(int nv, Soup& soup, RepairLog& log) {
  const int nf = soup.num_faces();
  std::vector<int> parent(static_cast<size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  for (int f = 0; f < nf; ++f) {
    const int* v = soup.begin(f);
    for (int k = 1; k < soup.size(f); ++k) {
      const int a = find(v[0]), b = find(v[k]);
      if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
  }
  std::vector<int> count(static_cast<size_t>(nv), 0), first_face(static_cast<size_t>(nv), -1);
  for (int f = 0; f < nf; ++f) {
    if (soup.size(f) == 0) continue;
    const int r = find(soup.begin(f)[0]);
    if (count[static_cast<size_t>(r)]++ == 0) first_face[static_cast<size_t>(r)] = f;
  }
  int best = -1, ncomp = 0;
  for (int v = 0; v < nv; ++v) {
    if (count[static_cast<size_t>(v)] == 0) continue;
    ++ncomp;
    if (best < 0 || count[static_cast<size_t>(v)] > count[static_cast<size_t>(best)] ||
        (count[static_cast<size_t>(v)] == count[static_cast<size_t>(best)] &&
         first_face[static_cast<size_t>(v)] < first_face[static_cast<size_t>(best)]))
      best = v;
  }
  const int empty_faces = nf - std::accumulate(count.begin(), count.end(), 0);
  if (ncomp <= 1 && empty_faces == 0) return;
  Soup out;
  out.index.reserve(soup.index.size());
  for (int f = 0; f < nf; ++f) {
    if (soup.size(f) == 0 || find(soup.begin(f)[0]) != best) continue;
    out.index.insert(out.index.end(), soup.begin(f), soup.begin(f) + soup.size(f));
    out.start.push_back(static_cast<int>(out.index.size()));
  }
  std::vector<char> used(static_cast<size_t>(nv), 0), kept(static_cast<size_t>(nv), 0);
  for (int v : soup.index) used[static_cast<size_t>(v)] = 1;
  for (int v : out.index) kept[static_cast<size_t>(v)] = 1;
  int dropped_vertices = 0;
  for (int v = 0; v < nv; ++v) dropped_vertices += used[static_cast<size_t>(v)] && !kept[static_cast<size_t>(v)];
  log.dropped_components = ncomp - 1;
  log.dropped_faces = nf - out.num_faces();
  log.dropped_component_vertices = dropped_vertices;
  log.actions.push_back("kept the largest of " + plural(ncomp, "component", "components") + " (" +
                        std::to_string(out.num_faces()) + " of " + std::to_string(nf) + " faces): dropped " +
                        plural(log.dropped_faces, "face", "faces") + " and " +
                        plural(dropped_vertices, "vertex", "vertices"));
  soup = std::move(out);
}

/// Fan-splits polygons with triangulate_polygons(), after rotating each polygon so that the fan
/// starts at the corner whose diagonals are not edges of the mesh yet (a diagonal along an
/// existing edge would make that edge non-manifold) and, among those, whose worst triangle is
/// the least flat.
void triangulate(const RowMat3d& V, Soup& soup, RepairLog& log) {
  const int nf = soup.num_faces();
  int polys = 0, tris = 0;
  for (int f = 0; f < nf; ++f)
    if (soup.size(f) > 3) {
      ++polys;
      tris += soup.size(f) - 2;
    }
  if (polys == 0) return;
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  std::unordered_set<std::uint64_t> edges;
  edges.reserve(soup.index.size() * 2);
  for (int f = 0; f < nf; ++f) {
    const int n = soup.size(f);
    const int* v = soup.begin(f);
    for (int k = 0; k < n; ++k) edges.insert(key(v[k], v[(k + 1) % n]));
  }
  auto quality = [&](int a, int b, int c) {  // |area| / longest side^2; 0 if flat, NaN-safe
    const Eigen::Vector3d pa = V.row(a).transpose(), pb = V.row(b).transpose(), pc = V.row(c).transpose();
    const double l2 = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
    const double q = 0.5 * (pb - pa).cross(pc - pa).norm() / l2;
    return std::isfinite(q) ? q : 0.0;
  };
  int forced = 0, first_forced = -1;
  for (int f = 0; f < nf; ++f) {
    const int n = soup.size(f);
    if (n <= 3) continue;
    int* v = soup.index.data() + soup.start[static_cast<size_t>(f)];
    int best = 0;
    bool best_free = false;
    double best_q = -1;
    for (int r = 0; r < std::min(n, 16); ++r) {
      bool free_diagonals = true;
      double q = std::numeric_limits<double>::infinity();
      for (int k = 1; k + 1 < n; ++k) {
        const int a = v[r], b = v[(r + k) % n], c = v[(r + k + 1) % n];
        if (k + 1 < n - 1 && (a == c || edges.count(key(a, c)))) free_diagonals = false;
        q = std::min(q, quality(a, b, c));
      }
      if ((free_diagonals && !best_free) || (free_diagonals == best_free && q > best_q)) {
        best = r;
        best_free = free_diagonals;
        best_q = q;
      }
    }
    if (!best_free && forced++ == 0) first_forced = f;
    std::rotate(v, v + best, v + n);
    for (int k = 2; k + 1 < n; ++k) edges.insert(key(v[0], v[k]));
  }
  PolyMesh tmp_mesh;
  tmp_mesh.V = V;
  tmp_mesh.face_start = std::move(soup.start);
  tmp_mesh.face_index = std::move(soup.index);
  PolyMesh t = triangulate_polygons(tmp_mesh);
  soup.start = std::move(t.face_start);
  soup.index = std::move(t.face_index);
  log.triangulated_faces = polys;
  log.added_triangles = tris;
  log.actions.push_back("triangulated " + plural(polys, "polygon", "polygons") + " into " +
                        plural(tris, "triangle", "triangles"));
  if (forced > 0)
    log.actions.push_back(plural(forced, "polygon", "polygons") +
                          " could only be split along an existing edge (first: face " + std::to_string(first_forced) + ")");
}

}  // namespace

bool RepairOptions::valid(std::string* why) const {
  if (!(drop_unreferenced || weld_duplicates || triangulate || orient || largest_component)) {
    if (why) *why = "no repair selected";
    return false;
  }
  return true;
}

std::string RepairLog::text() const {
  if (actions.empty()) return "nothing to repair\n";
  std::string s;
  for (const auto& a : actions) s += a + "\n";
  return s;
}

PolyMesh repair(const PolyMesh& mesh, const RepairOptions& options, RepairLog* log_out) {
  std::string why;
  if (!options.valid(&why)) throw InputError("repair options: " + why);
  check_input(mesh);
  RepairLog log;
  const int nv = static_cast<int>(mesh.V.rows());
  Soup soup;
  soup.start.assign(mesh.face_start.begin(), mesh.face_start.end());
  soup.index.assign(mesh.face_index.begin(), mesh.face_index.begin() + mesh.face_start.back());
  std::vector<char> referenced(static_cast<size_t>(nv), 0);
  for (int v : soup.index) referenced[static_cast<size_t>(v)] = 1;

  std::vector<int> map(static_cast<size_t>(nv));
  std::iota(map.begin(), map.end(), 0);
  if (options.weld_duplicates) weld(mesh.V, referenced, soup, map, log);
  if (options.orient) orient(soup, log);
  if (options.largest_component) keep_largest(nv, soup, log);

  PolyMesh out;
  out.source = mesh.source;
  if (options.triangulate) triangulate(mesh.V, soup, log);

  // Compact: a vertex survives if a face uses it, or if it was unreferenced in the input and
  // unreferenced vertices are to be kept.
  std::vector<char> used(static_cast<size_t>(nv), 0);
  for (int v : soup.index) used[static_cast<size_t>(v)] = 1;
  std::vector<int> newid(static_cast<size_t>(nv), -1);
  int kept = 0, dropped_unref = 0;
  for (int v = 0; v < nv; ++v) {
    bool keep = used[static_cast<size_t>(v)] != 0;
    if (!keep) {
      // Unreferenced in the input: dropped only on request. Otherwise it was welded into another
      // vertex or belonged to a dropped component (both logged already).
      if (!referenced[static_cast<size_t>(v)]) {
        if (options.drop_unreferenced) ++dropped_unref;
        else keep = true;
      }
    }
    if (keep) newid[static_cast<size_t>(v)] = kept++;
  }
  out.V.resize(kept, 3);
  for (int v = 0; v < nv; ++v)
    if (newid[static_cast<size_t>(v)] >= 0) out.V.row(newid[static_cast<size_t>(v)]) = mesh.V.row(v);
  out.face_start = std::move(soup.start);
  out.face_index = std::move(soup.index);
  for (int& v : out.face_index) v = newid[static_cast<size_t>(v)];
  log.vertex_map.resize(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) log.vertex_map[static_cast<size_t>(v)] = newid[static_cast<size_t>(map[static_cast<size_t>(v)])];

  if (dropped_unref > 0) {
    log.dropped_unreferenced = dropped_unref;
    log.actions.push_back("dropped " + plural(dropped_unref, "unreferenced vertex", "unreferenced vertices"));
  }
  if (log_out) *log_out = std::move(log);
  return out;
}

TriMesh repair(const TriMesh& mesh, const RepairOptions& options, RepairLog* log) {
  PolyMesh p;
  p.V = mesh.V;
  const int nf = mesh.num_faces();
  p.face_start.resize(static_cast<size_t>(nf) + 1);
  for (int f = 0; f <= nf; ++f) p.face_start[static_cast<size_t>(f)] = 3 * f;
  p.face_index.resize(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) p.face_index[3 * static_cast<size_t>(f) + static_cast<size_t>(k)] = mesh.F(f, k);
  const PolyMesh r = repair(p, options, log);
  TriMesh out;
  out.V = r.V;
  out.F.resize(r.num_faces(), 3);
  for (int f = 0; f < r.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) out.F(f, k) = r.face_index[3 * static_cast<size_t>(f) + static_cast<size_t>(k)];
  return out;
}

}  // namespace orb
