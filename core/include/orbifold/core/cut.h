#pragma once
// Cutting primitives: shortest paths on the edge graph and cutting a mesh along a set of edges.
// What to cut for which orbifold lives in embeddings/ (core knows nothing of groups).
#include <vector>
#include "orbifold/core/mesh.h"

namespace orb {

/// Dijkstra on edge lengths from `sources`, never entering a vertex with blocked[v] != 0 (sources
/// and targets excepted). Returns the vertex path (source ... target) to the nearest target,
/// or an empty vector if none is reachable. blocked_edges (optional, by edge id) are never used;
/// edge_length (optional, by edge id) replaces the Euclidean edge lengths.
std::vector<int> shortest_path(const TriMesh& m, const EdgeTopology& topo, const std::vector<int>& sources,
                               const std::vector<char>& is_target, const std::vector<char>& blocked,
                               const std::vector<char>* blocked_edges = nullptr,
                               const std::vector<double>* edge_length = nullptr);

/// Dijkstra from `sources` on Euclidean edge lengths over the whole mesh: distance, parent vertex
/// and parent edge per vertex (-1 for sources and unreachable vertices).
struct ShortestPathTree {
  std::vector<double> dist;
  std::vector<int> parent, parent_edge;
};
ShortestPathTree shortest_path_tree(const TriMesh& m, const EdgeTopology& topo, const std::vector<int>& sources);

/// A mesh cut open along edges. Every vertex splits into one copy per fan ("wedge") of faces
/// connected across uncut interior edges. If `orient` is set, faces are re-oriented consistently
/// (possible when the cut result is orientable, e.g. a disk); flipped[f] says which were reversed.
struct CutMesh {
  RowMat3i F;                 ///< #F by 3 cut-vertex ids (rows possibly reversed, see flipped)
  std::vector<int> orig;      ///< #Vc: original vertex of each cut vertex
  std::vector<char> flipped;  ///< #F: 1 if face f's orientation was reversed
  /// Boundary loops as cut-vertex lists, interior on the left (CCW for a disk); only if oriented.
  std::vector<std::vector<int>> boundary_loops;
  int num_vertices() const { return static_cast<int>(orig.size()); }
  int euler_characteristic() const;
};

/// Cuts along edges with is_cut[e] != 0 (boundary edges are boundary anyway).
/// Throws MeshError if orient is requested and the cut surface is not orientable.
CutMesh cut_along_edges(const TriMesh& m, const EdgeTopology& topo, const std::vector<char>& is_cut, bool orient);

/// The orientation double cover: two sheets of faces, glued across every interior edge so that
/// the result is oriented (sheet 1 faces reversed). For an orientable input it is two disjoint
/// copies. base_vertex maps cover vertices to input vertices.
struct DoubleCover {
  TriMesh mesh;
  std::vector<int> base_vertex;
};
DoubleCover orientation_double_cover(const TriMesh& m, const EdgeTopology& topo);

/// Non-separating cycles from a tree-cotree decomposition rooted at `root` (shortest-path tree by
/// edge length): one simple closed vertex loop per edge outside both trees that is not a boundary
/// edge (2g of them on a closed orientable genus-g surface, k on a closed surface with k crosscaps).
std::vector<std::vector<int>> homology_cycles(const TriMesh& m, const EdgeTopology& topo, int root);

/// Vertex sets of the boundary loops (components of the boundary-edge graph), each sorted.
std::vector<std::vector<int>> boundary_vertex_sets(const TriMesh& m, const EdgeTopology& topo);

/// The cut mesh as a plain triangle mesh (vertex c at the position of orig[c]).
TriMesh to_trimesh(const CutMesh& c, const TriMesh& original);

}  // namespace orb
