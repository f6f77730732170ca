#pragma once
// The parameterization methods `orbifold compare` puts side by side, as one table: a name, a line
// of help and a function returning the project's ParameterizationResult. Every method maps the
// same cut disk (the orbifold run's cut through the marks), so their per-face measures refer to
// the same faces. Adding a method: one entry in comparison_methods() (src/comparison_methods.cpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/tutte_fixed_boundary.h"

namespace orb {

/// What a method gets: the mesh and marks as given, the group and the run options (weights,
/// solver, ...), and the orbifold result on them (computed first: its cut, cut_mesh and tile).
struct MethodInput {
  const TriMesh& mesh;
  const WallpaperGroup& group;
  const std::vector<int>& marks;
  const EmbedOptions& options;
  const EmbedResult& orbifold;
  const TriMesh& cut_mesh;  ///< the orbifold cut as a disk mesh (cut vertex c at its mesh vertex's position)
};

/// A method's result as its own type (EmbedResult, CetmResult, ...), so that its to_json() keeps
/// the method's own record (CETM: converged, angle error, iterations). The "orbifold" method's
/// points at MethodInput::orbifold and is valid while that object lives.
using MethodResult = std::shared_ptr<const ParameterizationResult>;

struct ComparisonMethod {
  std::string name;         ///< "orbifold", "fixed-square", ...
  std::string description;  ///< one line
  /// uv / uv_faces of the result index the cut mesh's faces (row f = face f of cut_mesh).
  std::function<MethodResult(const MethodInput&)> run;
  /// The domain's outline in the UV plane for pictures (the tile, the square, ...); may be empty.
  std::function<std::vector<Eigen::Vector2d>(const MethodInput&, const ParameterizationResult&)> outline;
};

/// Every method, in table order.
const std::vector<ComparisonMethod>& comparison_methods();
/// The methods compared when none are named (kind "compare", orbifold.compare): Fig 8's three.
const std::vector<std::string>& default_comparison_methods();
/// Throws InputError listing the names.
const ComparisonMethod& find_comparison_method(const std::string& name);

/// The cut disk of an orbifold result as a mesh: vertex c at the position of mesh vertex orig[c]
/// of r.mesh(input) (the refined mesh if boundary chords were split), faces r.cut.cut.F.
TriMesh cut_disk_mesh(const TriMesh& input, const EmbedResult& r);

/// The cut-vertex ids of the tile's vertices on the cut disk's boundary, in tile order (for 442:
/// the two order-4 cones and the two copies of the order-2 cone).
std::vector<int> tile_corner_vertices(const EmbedResult& r);

/// Fixed-boundary Tutte options with the run's weights and solver settings.
TutteOptions tutte_options_like(const EmbedOptions& o, BoundaryShape b);

}  // namespace orb
