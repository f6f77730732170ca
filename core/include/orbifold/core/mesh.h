#pragma once
// Triangle mesh and its edge connectivity.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace orb {

using RowMat3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMat3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMat2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// A triangle mesh: V is #V by 3 positions, F is #F by 3 vertex indices (0-based).
/// Orientation is whatever the file had; non-orientable surfaces are allowed here.
struct TriMesh {
  RowMat3d V;
  RowMat3i F;
  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
};

/// A polygon mesh as read from a file, before triangulation: faces in CSR form
/// (face f has vertices face_index[face_start[f] .. face_start[f+1]-1]).
struct PolyMesh {
  RowMat3d V;
  std::vector<int> face_start{0};
  std::vector<int> face_index;
  std::string source;  ///< file name (for messages), or "generated:<name>"
  int num_faces() const { return static_cast<int>(face_start.size()) - 1; }
  int face_size(int f) const { return face_start[f + 1] - face_start[f]; }
};

/// Undirected edge connectivity of a triangle mesh, independent of orientation.
/// Corner (f,k) is the k-th vertex of face f; the edge "of" corner (f,k) is F(f,k)->F(f,(k+1)%3).
/// Throws MeshError if an edge has more than two faces (names the edge).
struct EdgeTopology {
  EdgeTopology() = default;  ///< no mesh (0 edges); see make_report(const TriMesh&, EdgeTopology*)
  explicit EdgeTopology(const TriMesh& m);
  int num_edges() const { return static_cast<int>(edge_v.size()); }
  std::vector<std::array<int, 2>> edge_v;     ///< #E: endpoints, edge_v[e][0] < edge_v[e][1]
  std::vector<std::array<int, 2>> edge_face;  ///< #E: faces on the edge (second is -1 on the boundary)
  std::vector<int> face_edge;                 ///< 3*#F: edge of side k of face f at [3f+k]
  bool is_boundary(int e) const { return edge_face[e][1] < 0; }
  /// Edge index between u and v, or -1 (O(deg)).
  int find_edge(int u, int v) const;
  std::vector<int> vert_edge_start, vert_edge;  ///< CSR: edges around each vertex
};

}  // namespace orb
