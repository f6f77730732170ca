#pragma once
// Edge-length graph distances for suggest_marks: the vertex graph of a triangle mesh with its
// edge lengths (vertices renumbered by their first appearance in the faces, so that neighbours
// sit close in memory) and the exact multi-source lowering d <- min(d, distance to a source set).
#include <cstdint>
#include <utility>
#include <vector>
#include "orbifold/core/mesh.h"

namespace orb {

/// One arc of the graph: the neighbour (graph id) and the edge length, packed to 12 bytes so a
/// settled vertex reads one run of memory.
#pragma pack(push, 4)
struct LengthArc {
  int to;
  double length;
};
#pragma pack(pop)
static_assert(sizeof(LengthArc) == 12, "LengthArc is packed to 12 bytes");

/// CSR vertex graph. Graph ids are a permutation of the mesh's vertex ids (mesh_vertex /
/// graph_vertex); every mesh edge appears once in each direction, length
/// (V.row(a) - V.row(b)).norm() as shortest_path_tree measures it.
struct EdgeLengthGraph {
  std::vector<int> start;         ///< #V + 1: the arcs of v are arc[start[v], start[v + 1])
  std::vector<LengthArc> arc;     ///< one per directed edge (self-loops of degenerate faces kept)
  std::vector<int> mesh_vertex;   ///< #V: mesh vertex id of graph vertex v
  std::vector<int> graph_vertex;  ///< #V: graph id of mesh vertex v
  std::vector<char> on_boundary;  ///< #V (graph ids): 1 on the vertices of edges with a single face
  /// Buckets of the exact bucket queue (width half the shortest arc, see lower_to_distance), or 0
  /// when the arc lengths are too uneven (or zero) for it and a radix heap is used instead.
  int bucket_count = 0;
  double inverse_bucket_width = 0;
  int num_vertices() const { return static_cast<int>(mesh_vertex.size()); }
};

/// The graph of m's faces (no EdgeTopology). Throws MeshError for a face index outside [0, #V).
EdgeLengthGraph edge_length_graph(const TriMesh& m);

/// The graph of explicit undirected edges {a, b, length} on num_vertices vertices, identity
/// numbering, no boundary (for tests of the lowering on arbitrary graphs). Lengths >= 0.
EdgeLengthGraph edge_length_graph(int num_vertices, const std::vector<std::pair<std::pair<int, int>, double>>& edges);

/// Reusable queue state for lower_to_distance (its buckets keep their memory between calls).
class DistanceLowering {
public:
  /// d <- min(d, edge-length distance to the nearest source), sources and d over graph ids (d is
  /// #V, >= 0 or +inf, itself a minimum of such distances or all +inf), visiting only the vertices
  /// where d drops. Exact: the same doubles as a full Dijkstra from the sources followed by the
  /// min. A source outside [0, #V) is an InternalError (ORB_ASSERT).
  void lower_to_distance(const EdgeLengthGraph& g, const std::vector<int>& sources, std::vector<double>& d);
  /// The same from a field of +inf: #V distances to the nearest source (+inf where unreached).
  std::vector<double> distances(const EdgeLengthGraph& g, const std::vector<int>& sources);

private:
  void lower(const EdgeLengthGraph& g, const std::vector<int>& sources, std::vector<double>& d, bool fresh);
  template <bool kFresh>
  void lower_buckets(const EdgeLengthGraph& g, std::vector<double>& d);
  void lower_radix(const EdgeLengthGraph& g, std::vector<double>& d);
  std::vector<std::vector<int>> bucket_;
  std::vector<std::pair<std::uint64_t, int>> radix_[65];
  std::vector<int> reached_;  // run number in which a vertex was last lowered
  int run_ = 0;
};

}  // namespace orb
