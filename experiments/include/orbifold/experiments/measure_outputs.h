#pragma once
// `orbifold measure`: scoring a UV layout OBJ against its 3D mesh and writing the results.
// Which 3D geometry is measured: with a mesh, the mesh's faces and positions (face f of the OBJ is
// face f of the mesh, and the OBJ's own corner positions must agree with the mesh's); without
// one, the OBJ's own `v` lines and faces.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/layout_measure.h"
#include "orbifold/core/uv_obj.h"

namespace orb {

/// Measures `layout` against `mesh` (or against the layout's own positions if mesh is null).
/// Throws InputError (face count mismatch; a corner of the OBJ farther than 1e-6 of the mesh's
/// bounding-box diagonal from the mesh's vertex: another face order or another mesh) and what
/// measure_layout throws.
LayoutMeasurement measure_uv_layout(const TriMesh* mesh, const UvObj& layout);

/// Writes into `dir` (created if missing): summary.json (status, faces, flips, the `distortion`
/// block of embed's summary.json, every measure's statistics under `measures`, `extra`'s keys),
/// faces.csv and faces.ply (every measure per face; the PLY on the OBJ's own v lines and faces),
/// conformal_histogram.csv (40 bins of K from 1 to the largest finite K, faces and 3D-area
/// fraction per bin) and .png (the face counts) and layout.png (the layout coloured by K).
/// Throws IOError.
void write_measure_outputs(const std::string& dir, const LayoutMeasurement& m, const UvObj& layout,
                           const nlohmann::json& extra = nlohmann::json::object());

/// "flipped-faces" when a UV face has exactly negative signed area, else "collapsed-faces" when one
/// is collapsed below the layout's resolution, else "ok" (the numbers are written in every case).
std::string measure_status(const LayoutMeasurement& m);

}  // namespace orb
