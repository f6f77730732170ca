#pragma once
// Mesh repairs on request, never silent: every change is logged with its count. Only repairs that
// keep the surface's geometry are done by default; keeping the largest component changes the
// topology and has to be asked for. What cannot be repaired safely (non-manifold edges, pinched
// vertices, NaN coordinates, degenerate faces) is left alone for the mesh report to name.
#include <string>
#include <vector>
#include "orbifold/core/mesh.h"

namespace orb {

struct RepairOptions {
  /// Remove vertices no face uses.
  bool drop_unreferenced = true;
  /// Merge vertices with exactly equal (finite) coordinates, group by group, but only where the
  /// merged vertex is manifold afterwards: every edge at it has at most two faces, its faces form
  /// one fan, none of them uses it twice and no two of them have the same vertex set. Coincident
  /// vertices that would pinch the surface (e.g. two sheets touching at a point) stay apart.
  bool weld_duplicates = true;
  /// Fan-split faces with more than three vertices (triangulate_polygons()), each fan started at
  /// the corner whose diagonals are not edges of the mesh already (else that edge would get a
  /// third face) and, among those, whose flattest triangle is the least flat.
  bool triangulate = true;
  /// Flip faces so that every orientable face patch (faces joined across edges with exactly two
  /// faces) is consistently oriented; in each patch the orientation of the majority of its faces
  /// is kept. Non-orientable patches are left as they are.
  bool orient = true;
  /// Keep only the component (faces connected through shared vertices) with the most faces (ties:
  /// the one holding the lowest face index). Changes the topology, hence off by default.
  bool largest_component = false;
  /// False (with the reason) if no repair is selected.
  bool valid(std::string* why) const;
};

/// What repair() did. `actions` has one line per change, with counts ("welded 403 duplicate
/// vertices"), and one line per repair that was asked for but could not be done completely
/// ("kept 2 coincident vertices apart: welding them would make the surface non-manifold").
struct RepairLog {
  std::vector<std::string> actions;
  int dropped_unreferenced = 0;    ///< vertices no face used in the input
  int welded_vertices = 0;         ///< vertices removed by welding (each merged into another)
  int unwelded_duplicates = 0;     ///< duplicate vertices left apart (welding would be unsafe)
  int triangulated_faces = 0;      ///< polygons (> 3 vertices) split
  int added_triangles = 0;         ///< triangles the split polygons became
  int flipped_faces = 0;           ///< faces whose orientation was reversed
  int non_orientable_patches = 0;  ///< patches left as they were because no orientation exists
  int dropped_components = 0;      ///< components removed by largest_component
  int dropped_faces = 0;           ///< faces removed with them
  int dropped_component_vertices = 0;  ///< vertices removed with them
  /// Input vertex -> output vertex (-1: removed). Welded vertices map to the vertex they were
  /// merged into; ids given for the input (e.g. cones) must go through this map.
  std::vector<int> vertex_map;
  bool changed() const {
    return dropped_unreferenced + welded_vertices + triangulated_faces + flipped_faces + dropped_faces +
               dropped_component_vertices > 0;
  }
  /// The actions, one per line ("nothing to repair" if none).
  std::string text() const;
};

/// Applies the selected repairs in this order: weld, orient, keep the largest component,
/// triangulate, drop unreferenced vertices (vertices freed by welding and by dropped components
/// are always removed). Vertex order is otherwise kept (surviving vertices keep their relative
/// order, faces too), and `source` is copied. The result may still have problems: check it with
/// make_report(). Throws MeshError on an inconsistent face_start or a vertex index out of range,
/// InputError if the options are not valid().
PolyMesh repair(const PolyMesh& mesh, const RepairOptions& options = {}, RepairLog* log = nullptr);

/// Same on a triangle mesh (triangulation has nothing to do).
TriMesh repair(const TriMesh& mesh, const RepairOptions& options = {}, RepairLog* log = nullptr);

}  // namespace orb
