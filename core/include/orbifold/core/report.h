#pragma once
// Mesh report: every entry point uses it to reject what it cannot take, naming what it found.
#include <string>
#include <vector>
#include "orbifold/core/mesh.h"
#include "orbifold/core/name_table.h"

namespace orb {

enum class SurfaceType { Sphere, Disk, Torus, Annulus, MobiusBand, KleinBottle, ProjectivePlane, Other };
/// "sphere", "disk", "torus", "annulus", "mobius band", "klein bottle", "projective plane", "other".
const char* to_string(SurfaceType t);
/// Inverse of to_string(SurfaceType); throws InputError "unknown topology ..." listing the names.
SurfaceType surface_type_from_string(const std::string& s);
/// All values, for tests and listings.
const std::vector<SurfaceType>& all_surface_types();
template <> const NameTable<SurfaceType>& name_table<SurfaceType>();  ///< core/name_table.h

struct MeshReport {
  std::string source;            ///< PolyMesh::source, for messages (empty for a TriMesh)
  int vertices = 0, faces = 0, edges = 0;
  int unreferenced_vertices = 0;
  int non_triangle_faces = 0;
  int components = 0;
  int boundary_loops = 0;
  int boundary_edges = 0;
  int euler_characteristic = 0;  ///< V_referenced - E + F
  bool edge_manifold = true;     ///< every edge has <= 2 faces
  bool vertex_manifold = true;   ///< one fan per vertex
  bool oriented = true;          ///< every interior edge used once in each direction
  bool orientable = true;        ///< could be oriented consistently
  int misoriented_edges = 0;     ///< interior edges whose two faces traverse them in the same direction
  /// Repeated vertex index in a face, or zero area: |vector area| <= 1e-14 * (longest side)^2 of
  /// that face (scale-invariant; rounding alone gives about 1e-16 * L^2 for collinear points).
  int degenerate_faces = 0;
  int duplicate_faces = 0;       ///< faces with the same vertex set as an earlier face
  int nonfinite_vertices = 0;    ///< NaN or Inf coordinates
  int duplicate_vertices = 0;    ///< exact duplicate coordinates
  int nonmanifold_edges = 0, nonmanifold_vertices = 0;
  int genus = -1;                ///< orientable genus, or crosscap count if non-orientable; -1 if NA
  SurfaceType surface = SurfaceType::Other;  ///< only for one clean manifold component
  /// First few offending indices per problem, for messages.
  std::vector<int> first_nonmanifold_edges_v;  ///< pairs of vertex ids
  std::vector<int> first_nonmanifold_vertices, first_degenerate_faces, first_nonfinite_vertices,
      first_unreferenced_vertices, first_non_triangle_faces, first_misoriented_edges_v,
      first_duplicate_faces;

  /// True if problems() is empty: faces present, all triangles, one component, edge- and
  /// vertex-manifold, no degenerate or duplicate faces, no NaN/Inf, no unreferenced vertices,
  /// and consistently oriented unless the surface is non-orientable (duplicate vertex positions
  /// are reported in text() but are not a problem).
  bool clean() const;
  /// One line per problem found ("3 non-manifold edges (first: 4-7, 8-9)"); empty if clean.
  std::vector<std::string> problems() const;
  /// Human-readable multi-line summary.
  std::string text() const;
  /// Short topology description, e.g. "sphere (chi=2, 0 boundary loops)".
  std::string topology_string() const;
};

/// Works on any face soup (non-manifold, non-oriented, polygons). Components are connected
/// through shared vertices; a fan is a set of faces around a vertex connected through edges with
/// exactly two faces, so a vertex on a non-manifold edge is non-manifold; a mesh with a
/// non-manifold edge is neither oriented nor orientable. genus: one component -> (2-chi-b)/2
/// (orientable) or 2-chi-b (non-orientable); several orientable components -> sum of theirs;
/// -1 if not edge- and vertex-manifold (or several components, non-orientable).
/// Throws MeshError on vertex indices out of range or an inconsistent face_start.
MeshReport make_report(const PolyMesh& m);
MeshReport make_report(const TriMesh& m);
/// The same report; also sets *topology (if given) to EdgeTopology(m), built from the report's own
/// edge sort, when m is edge-manifold and no face repeats a vertex (what EdgeTopology needs);
/// otherwise *topology is left as it was.
MeshReport make_report(const TriMesh& m, EdgeTopology* topology);

/// Throws MeshError with the first problem of the report (one line), if any. `what` names the caller.
void require_clean(const MeshReport& r, const std::string& what);

}  // namespace orb
