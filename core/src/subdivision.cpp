#include "orbifold/core/subdivision.h"
#include <cmath>
#include "orbifold/core/errors.h"
#include "orbifold/core/name_table.h"

namespace orb {

namespace {
constexpr NameEntry<Subdivision> kNames[] = {{Subdivision::Midpoint, "midpoint"}, {Subdivision::Loop, "loop"}};
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ORB_DEFINE_NAME_TABLE(Subdivision, "subdivision", kNames, all_subdivisions)
Subdivision subdivision_from_string(const std::string& s) { return value_of<Subdivision>(s); }

Subdivided subdivide(const TriMesh& m, Subdivision s) {
  const EdgeTopology t(m);  // throws MeshError for a non-manifold edge
  const int nv = m.num_vertices(), nf = m.num_faces(), ne = t.num_edges();
  Subdivided out;
  out.mesh.V.resize(nv + ne, 3);
  out.mesh.F.resize(4 * nf, 3);
  out.edge_parents.resize(ne);
  // Opposite vertex of edge e in face f.
  auto opposite = [&](int f, int e) {
    for (int k = 0; k < 3; ++k)
      if (t.face_edge[3 * f + k] == e) return m.F(f, (k + 2) % 3);
    ORB_ASSERT(false, "edge not on its face");
  };
  for (int e = 0; e < ne; ++e) {
    const int a = t.edge_v[e][0], b = t.edge_v[e][1];
    out.edge_parents[e] = {a, b};
    if (s == Subdivision::Loop && !t.is_boundary(e)) {
      const int c = opposite(t.edge_face[e][0], e), d = opposite(t.edge_face[e][1], e);
      out.mesh.V.row(nv + e) = 0.375 * (m.V.row(a) + m.V.row(b)) + 0.125 * (m.V.row(c) + m.V.row(d));
    } else {
      out.mesh.V.row(nv + e) = 0.5 * (m.V.row(a) + m.V.row(b));
    }
  }
  if (s == Subdivision::Midpoint) {
    out.mesh.V.topRows(nv) = m.V;
  } else {
    for (int v = 0; v < nv; ++v) {
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero(), bsum = Eigen::RowVector3d::Zero();
      int n = 0, nb = 0;
      for (int i = t.vert_edge_start[v]; i < t.vert_edge_start[v + 1]; ++i) {
        const int e = t.vert_edge[i];
        const int w = t.edge_v[e][0] == v ? t.edge_v[e][1] : t.edge_v[e][0];
        sum += m.V.row(w);
        ++n;
        if (t.is_boundary(e)) bsum += m.V.row(w), ++nb;
      }
      if (nb == 2) {
        out.mesh.V.row(v) = 0.75 * m.V.row(v) + 0.125 * bsum;
      } else if (nb > 0 || n < 3) {
        out.mesh.V.row(v) = m.V.row(v);  // a boundary vertex where loops touch: kept (a crease corner)
      } else {
        const double c = 0.375 + 0.25 * std::cos(2 * kPi / n);
        const double beta = (0.625 - c * c) / n;
        out.mesh.V.row(v) = (1 - n * beta) * m.V.row(v) + beta * sum;
      }
    }
  }
  for (int f = 0; f < nf; ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = nv + t.face_edge[3 * f], bc = nv + t.face_edge[3 * f + 1], ca = nv + t.face_edge[3 * f + 2];
    out.mesh.F.row(4 * f) << a, ab, ca;
    out.mesh.F.row(4 * f + 1) << ab, b, bc;
    out.mesh.F.row(4 * f + 2) << ca, bc, c;
    out.mesh.F.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

}  // namespace orb
