#pragma once
// Uniform 1-to-4 refinement of a triangle mesh for convergence studies. Vertex ids are kept: the
// input's vertices stay vertices 0..#V-1 (so marks stay valid), and one vertex per edge follows
// in edge order (EdgeTopology's edge ids). Each face (a, b, c) becomes (a, ab, ca), (ab, b, bc),
// (ca, bc, c), (ab, bc, ca): orientation is kept.
#include <string>
#include <vector>
#include <array>
#include "orbifold/core/mesh.h"
#include "orbifold/core/name_table.h"

namespace orb {

/// Midpoint: new vertices at edge midpoints, old ones stay (the piecewise-flat surface is kept).
/// Loop (Loop 1987): new and old vertices moved by Loop's masks (old: weight beta(n) of Loop's
/// original rule per neighbour; boundary edges and vertices by the 1/2-1/2 and 1/8-3/4-1/8 curve
/// masks), approximating a smooth surface; marks stay the same vertices at moved positions.
enum class Subdivision { Midpoint, Loop };
const char* to_string(Subdivision s);  ///< "midpoint", "loop"
Subdivision subdivision_from_string(const std::string& s);  ///< throws InputError listing the names
const std::vector<Subdivision>& all_subdivisions();
template <> const NameTable<Subdivision>& name_table<Subdivision>();  ///< core/name_table.h

struct Subdivided {
  TriMesh mesh;
  /// Per new vertex (mesh vertex #V_in + i): the two input vertices of the edge it splits.
  std::vector<std::array<int, 2>> edge_parents;
};

/// One level of refinement. Precondition: an edge-manifold triangle mesh (EdgeTopology's);
/// throws MeshError for a non-manifold edge.
Subdivided subdivide(const TriMesh& m, Subdivision s);

}  // namespace orb
