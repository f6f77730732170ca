#pragma once
// Shared body of the mesh-reader fuzz targets: parse the bytes, and if they are accepted check
// the reader's guarantees and run everything downstream that takes a PolyMesh (report, text,
// triangulation, to_trimesh, EdgeTopology). Only orb::IOError (and the MeshErrors documented for
// non-triangle or non-manifold meshes) may come out; anything else escapes and libFuzzer reports
// it, as it does every sanitizer finding, hang (-timeout) and oversized allocation (-rss_limit_mb).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/report.h"

namespace orb::fuzz {

[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

template <class Parse>
void exercise(Parse parse) {
  PolyMesh m;
  try {
    m = parse();
  } catch (const IOError&) {
    return;  // rejected with a message: fine
  }
  if (m.face_start.empty() || m.face_start[0] != 0) broken("face_start");
  if (static_cast<size_t>(m.face_start.back()) != m.face_index.size()) broken("face_start end");
  if (m.num_faces() < 1) broken("accepted a mesh without faces");
  for (int f = 0; f < m.num_faces(); ++f) {
    if (m.face_size(f) < 3) broken("face with fewer than 3 vertices");
    for (int c = m.face_start[f]; c < m.face_start[f + 1]; ++c)
      if (m.face_index[static_cast<size_t>(c)] < 0 || m.face_index[static_cast<size_t>(c)] >= m.V.rows())
        broken("vertex index out of range");
  }
  if (!m.V.allFinite()) broken("non-finite coordinate accepted");
  const MeshReport r = make_report(m);
  (void)r.text();
  (void)r.problems();
  if (r.faces != m.num_faces() || r.vertices != m.V.rows()) broken("report counts");
  const PolyMesh t = triangulate_polygons(m);
  const TriMesh tm = to_trimesh(t);
  const MeshReport rt = make_report(tm);
  if (rt.non_triangle_faces != 0) broken("triangulation left polygons");
  try {
    const EdgeTopology topo(tm);
    if (topo.num_edges() != rt.edges && rt.degenerate_faces == 0) broken("EdgeTopology and report disagree on #E");
  } catch (const MeshError&) {
    if (rt.edge_manifold && rt.degenerate_faces == 0) broken("EdgeTopology rejected an edge-manifold mesh");
  }
}

}  // namespace orb::fuzz
