#pragma once
// The cut a group asks for, and the match of the cut disk's boundary to the group's tile.
// Every copy of a vertex gets the group element relating it to its vertex's reference copy;
// the seams are pairs of boundary segments with the isometry that maps one onto the other.
#include <map>
#include <string>
#include <vector>
#include "orbifold/core/cut.h"
#include "orbifold/core/mesh.h"
#include "orbifold/groups/group.h"
#include "orbifold/core/name_table.h"

namespace orb {

/// How a mesh vertex enters the solve.
enum class VertexKind { Free, Sliding, Fixed };
const char* to_string(VertexKind k);  ///< "free", "sliding", "fixed"
const std::vector<VertexKind>& all_vertex_kinds();
template <> const NameTable<VertexKind>& name_table<VertexKind>();  ///< core/name_table.h

/// One pair of twin boundary segments: u(b[i]) = g(u(a[i])) for cut vertices a[i], b[i].
struct SeamPair {
  int side = -1, twin = -1;  ///< tile side indices
  Isometry g;                ///< maps side onto twin
  std::vector<int> a, b;     ///< cut-vertex ids, paired index by index
};

/// A mirror boundary segment: its cut vertices lie on the line through `point` along `dir`.
struct MirrorSide {
  int side = -1;
  Eigen::Vector2d point, dir;
  std::vector<int> vertices;
};

struct OrbifoldCut {
  CutMesh cut;                           ///< the disk (faces oriented consistently)
  std::vector<char> is_cut_edge;         ///< #E
  std::map<std::string, int> role_vertex;  ///< role name -> mesh vertex (marks and chosen points)
  std::vector<std::string> mark_roles;   ///< role of the user's k-th mark (group.marks() order)
  int tile_index = 0;                    ///< which of group.tiles matched
  /// The cut disk's faces were reversed to follow the tile's boundary order (the map then
  /// reverses the mesh's orientation; cut.flipped records it per face). Tile and role points
  /// are always the table's: no tile is mirrored, so every mark sits on its own role's point.
  bool orientation_reversed = false;
  Tile tile;                             ///< the tile used (group.tiles[tile_index])
  std::vector<int> corner_position;      ///< boundary-loop index of tile vertex i
  std::vector<SeamPair> seams;
  std::vector<MirrorSide> mirrors;
  // Per mesh vertex (#V):
  std::vector<VertexKind> kind;
  std::vector<int> reference_copy;       ///< cut-vertex id of the reference copy
  // Per cut vertex (#Vc):
  std::vector<Isometry> copy_map;        ///< u_c = copy_map[c](u_reference)
  std::vector<int> tile_vertex;          ///< tile vertex index if the copy sits at one, else -1
  std::vector<int> mirror_side_of;       ///< a mirror side (index into mirrors) the copy lies on, else -1
};

/// Cuts `m` as group.cut prescribes through the user's marks (vertex ids in the group's mark
/// order), then matches the cut disk to one of the group's tiles by role name (the k-th mark
/// goes to the k-th role of group.marks()), reversing the disk's orientation if needed.
/// Throws InputError (bad mark list: count, range, repeats, a cone on the boundary, a corner in
/// the interior, adjacent marks blocking a path, corners not in boundary order) and MeshError
/// (topology not the group's).
/// cut_seed != 0 perturbs the edge lengths of the mark-to-mark path search (each by a factor in
/// [1, 2)) to get a different cut through the same marks (cut-independence studies).
OrbifoldCut make_orbifold_cut(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                              const std::vector<int>& marks, unsigned cut_seed = 0);

/// Checks the mark list against the group and the mesh; throws InputError naming the problem.
void validate_marks(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                    const std::vector<int>& marks);

}  // namespace orb
