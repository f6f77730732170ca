#pragma once
// Private to mesh.cpp and report.cpp: EdgeTopology from the sides of a triangle mesh bucket-sorted
// by their smaller endpoint, so that the mesh report and EdgeTopology share one sort.
#include <cstdint>

#include "orbifold/core/mesh.h"

namespace orb::detail {

/// Fills t (empty before) for a triangle mesh with nv vertices and nf faces whose 3 nf sides
/// (side c = 3f + k runs F(f,k) -> F(f,(k+1)%3), no side with equal endpoints) are sorted:
/// key[start[v] .. start[v+1]) holds (larger endpoint << 32 | c) for the sides whose smaller
/// endpoint is v, in increasing order. Throws MeshError naming the first edge with more than two
/// faces (as EdgeTopology(m) does).
void build_edge_topology(EdgeTopology& t, int nv, int nf, const int* start, const std::uint64_t* key);

}  // namespace orb::detail
