#pragma once
// Whether a map is usable, as one status shared by every parameterization method.
#include <vector>
#include "orbifold/core/name_table.h"

namespace orb {

/// Ok: usable; CollapsedFaces (warning): bijective, but some faces collapsed below double
/// precision (map_quality.h); ExtremeDistortion (warning): bijective, but max K over 1e3;
/// InaccurateSolve: residual too large (or not finite); FlippedFaces: solved, but some faces are
/// flipped or have zero area (not bijective).
enum class MapStatus { Ok, CollapsedFaces, ExtremeDistortion, InaccurateSolve, FlippedFaces };
/// "ok", "collapsed-faces", "extreme-distortion", "inaccurate-solve", "flipped-faces"
const char* to_string(MapStatus s);
const std::vector<MapStatus>& all_map_statuses();
template <> const NameTable<MapStatus>& name_table<MapStatus>();  ///< core/name_table.h
/// The map is usable but poor (exit 0, stderr and summary.json say why): CollapsedFaces, ExtremeDistortion.
bool is_warning(MapStatus s);
/// Ok or a warning.
inline bool is_usable(MapStatus s) { return s == MapStatus::Ok || is_warning(s); }

}  // namespace orb
