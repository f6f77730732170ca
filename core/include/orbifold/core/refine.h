#pragma once
// Local refinement the orbifold embedding needs on meshes with boundary (mirrors).
#include "orbifold/core/mesh.h"

namespace orb {

/// Splits, at its midpoint, every interior edge whose two endpoints are boundary vertices (a
/// "chord"). On a mirror such an edge would be forced onto the mirror line and flatten its
/// triangles. New vertices are appended (existing ids stay valid); faces keep their orientation.
/// Returns the number of vertices added.
int split_boundary_chords(TriMesh& m);

}  // namespace orb
