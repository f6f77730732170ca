#pragma once
// The group x mesh-family matrix every group test iterates. Nothing here names a group: the groups
// are builtin_groups(), every JSON file in groups/data/ and every registered group (registry.h);
// the families are one generated mesh per topology (mesh_of) plus families with boundary chords.
// Adding a group (a table entry, a JSON file in groups/data/, or register_group before main) adds
// its cases here with no other edit.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>
#include "orbifold/core/mesh.h"
#include "orbifold/core/report.h"
#include "orbifold/core/weights.h"
#include "orbifold/groups/group.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/registry.h"
#include "mesh_fixtures.h"

namespace orb::test {

/// A family of generated meshes of one topology (seed -> mesh).
struct MeshFamily {
  std::string name;
  SurfaceType topology;
  bool boundary_chords = false;  ///< every member has interior edges joining two boundary vertices
  std::function<TriMesh(std::uint64_t)> make;
};

/// One family per wallpaper-quotient topology, plus the boundary-chord families (a notched disk,
/// a one-ring annulus and a one-ring Moebius band: on the last two every face has a chord).
inline const std::vector<MeshFamily>& mesh_families() {
  static const std::vector<MeshFamily> fams = [] {
    std::vector<MeshFamily> v;
    for (SurfaceType t : all_surface_types()) {
      if (mesh_of(t, 1).num_faces() == 0) continue;
      std::string n = to_string(t);
      std::replace(n.begin(), n.end(), ' ', '_');
      v.push_back({n, t, false, [t](std::uint64_t s) { return mesh_of(t, s); }});
    }
    v.push_back({"disk_chords", SurfaceType::Disk, true, [](std::uint64_t s) { return disk_with_chords(s); }});
    v.push_back({"annulus_chords", SurfaceType::Annulus, true,
                 [](std::uint64_t s) { return make_annulus(24, 1, 0.5, 1.0, 0.05, s); }});
    v.push_back({"moebius_chords", SurfaceType::MobiusBand, true,
                 [](std::uint64_t s) { return make_moebius(30, 1, 0.02, s); }});
    return v;
  }();
  return fams;
}

/// A group the kit runs: its label (Conway symbol, "file_<stem>" or the registered IUC name),
/// the group, or the error that kept a group file from loading (the test then fails with it).
struct KitGroup {
  std::string label;
  const WallpaperGroup* group = nullptr;
  std::string load_error;
};

/// builtin_groups(), then every groups/data/*.json (loaded and verified once), then the
/// registered groups.
inline std::vector<KitGroup> kit_groups() {
  static const std::vector<std::pair<std::string, std::pair<WallpaperGroup, std::string>>> files = [] {
    std::vector<std::pair<std::string, std::pair<WallpaperGroup, std::string>>> v;
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(std::string(ORB_SOURCE_DIR) + "/groups/data"))
      if (e.path().extension() == ".json") paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      try {
        v.push_back({"file_" + p.stem().string(), {load_group_file(p.string()), ""}});
      } catch (const std::exception& e) {
        v.push_back({"file_" + p.stem().string(), {WallpaperGroup{}, e.what()}});
      }
    }
    return v;
  }();
  std::vector<KitGroup> out;
  for (const WallpaperGroup& g : builtin_groups()) out.push_back({g.conway, &g, ""});
  for (const auto& [label, f] : files) out.push_back({label, f.second.empty() ? &f.first : nullptr, f.second});
  for (const WallpaperGroup* g : registered_groups()) out.push_back({g->iuc, g, ""});
  return out;
}

/// One case of the matrix: a kit group, a mesh family of its topology, a weight type.
struct GroupCase {
  KitGroup group;
  std::string family;
  WeightType weights;
};

/// Every kit group x every family of its topology (x every weight type when `weights` is empty).
/// A group whose topology has no family gets one case with family "" (the test fails on it).
inline std::vector<GroupCase> group_cases(std::vector<WeightType> weights = {}) {
  if (weights.empty()) weights = all_weight_types();
  std::vector<GroupCase> v;
  for (const KitGroup& g : kit_groups()) {
    bool any = false;
    for (const MeshFamily& f : mesh_families())
      if (g.group && f.topology == g.group->topology) {
        any = true;
        for (WeightType w : weights) v.push_back({g, f.name, w});
      }
    if (!any)
      for (WeightType w : weights) v.push_back({g, "", w});
  }
  return v;
}

inline const MeshFamily* find_family(const std::string& name) {
  for (const MeshFamily& f : mesh_families())
    if (f.name == name) return &f;
  return nullptr;
}

/// A copy of `g` under another IUC name, every role renamed to prefix + old name, and the tile
/// moved by `shift` (side maps conjugated: t -> t + shift - A shift). Still a valid group.
inline WallpaperGroup relabelled_copy(const WallpaperGroup& g, const std::string& iuc, const std::string& prefix,
                                      const Eigen::Vector2d& shift) {
  WallpaperGroup h = g;
  h.iuc = iuc;
  h.description = "relabelled copy of " + g.conway + " (" + g.iuc + ") for tests";
  for (Role& r : h.roles) r.name = prefix + r.name;
  for (std::string& r : h.cut.path) r = prefix + r;
  for (Tile& t : h.tiles) {
    t.name = prefix + t.name;
    for (TileVertex& v : t.vertices) {
      v.role = prefix + v.role;
      v.pos += shift;
    }
    for (TileSide& sd : t.sides) sd.g.t += shift - sd.g.A * shift;
    for (Pin& p : t.pins) p.role = prefix + p.role;
  }
  return h;
}

/// A gtest-safe name: '*' -> 's', other non-alphanumerics -> '_'.
inline std::string test_name(std::string n) {
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = c == '*' ? 's' : '_';
  return n;
}

/// gtest prints parameters with this (instead of their bytes).
inline void PrintTo(const GroupCase& c, std::ostream* os) {
  *os << c.group.label << " on " << (c.family.empty() ? "no family" : c.family) << ", " << to_string(c.weights) << " weights";
}

inline std::string case_name(const GroupCase& c) {
  return test_name(c.group.label + "_" + (c.family.empty() ? "nofamily" : c.family) + "_" + to_string(c.weights));
}

}  // namespace orb::test
