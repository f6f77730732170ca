#pragma once
// Local refinement the orbifold embedding needs on meshes with boundary (mirrors).
#include <array>
#include <vector>
#include "orbifold/core/mesh.h"

namespace orb {

/// Splits, at its midpoint, every interior edge whose two endpoints are boundary vertices (a
/// "chord"). On a mirror such an edge would be forced onto the mirror line and flatten its
/// triangles. New vertices are appended (existing ids stay valid); faces keep their orientation.
/// Returns the number of vertices added. parent_face (optional): #F after, the face of the input
/// each face lies in (ids of the input; a split face keeps its id, its second half is appended).
/// split_edge (optional): per added vertex, the input vertices (a, b) it is the midpoint of.
int split_boundary_chords(TriMesh& m, std::vector<int>* parent_face = nullptr,
                          std::vector<std::array<int, 2>>* split_edge = nullptr);

}  // namespace orb
