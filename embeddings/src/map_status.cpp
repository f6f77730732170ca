#include "orbifold/embeddings/map_status.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
constexpr NameEntry<MapStatus> kStatusNames[] = {{MapStatus::Ok, "ok"},
                                                 {MapStatus::CollapsedFaces, "collapsed-faces"},
                                                 {MapStatus::ExtremeDistortion, "extreme-distortion"},
                                                 {MapStatus::InaccurateSolve, "inaccurate-solve"},
                                                 {MapStatus::FlippedFaces, "flipped-faces"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(MapStatus, "map status", kStatusNames, all_map_statuses)

bool is_warning(MapStatus s) {
  switch (s) {
    case MapStatus::CollapsedFaces:
    case MapStatus::ExtremeDistortion: return true;
    case MapStatus::Ok:
    case MapStatus::InaccurateSolve:
    case MapStatus::FlippedFaces: return false;
  }
  ORB_ASSERT(false, "map status " + std::to_string(static_cast<int>(s)) + " missing from is_warning");
  return false;
}

}  // namespace orb
