#include "orbifold/embeddings/map_quality.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace orb {

namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}
std::string point(const Eigen::Vector3d& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ")"; }

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

constexpr size_t kListedFaces = 10;
constexpr size_t kListedRegions = 5;

}  // namespace

nlohmann::json FaceRegion::to_json() const {
  return {{"faces", faces},
          {"first_faces", first_faces},
          {"vertex_range", {min_vertex, max_vertex}},
          {"center_vertex", center_vertex},
          {"box", {{"min", {box_min.x(), box_min.y(), box_min.z()}}, {"max", {box_max.x(), box_max.y(), box_max.z()}}}},
          {"nearest_mark", {{"mark", nearest_mark}, {"vertex", nearest_mark_vertex}, {"distance", nearest_mark_distance}}}};
}

std::string FaceRegion::text() const {
  std::ostringstream s;
  s << "face" << (faces > 1 ? "s " : " ");
  for (size_t i = 0; i < first_faces.size(); ++i) s << (i ? ", " : "") << first_faces[i];
  if (static_cast<size_t>(faces) > first_faces.size()) s << ", ... (" << faces << ")";
  s << " around vertex " << center_vertex << " (vertices " << min_vertex << ".." << max_vertex << ", box "
    << point(box_min) << " - " << point(box_max) << ")";
  if (nearest_mark >= 0)
    s << ", nearest mark " << nearest_mark << " (vertex " << nearest_mark_vertex << ") at 3D distance "
      << num(nearest_mark_distance);
  return s.str();
}

std::vector<FaceRegion> face_regions(const RowMat3d& V, const RowMat3i& F3, const std::vector<int>& faces,
                                     const std::vector<int>& marks, double unit, const Eigen::Vector3d& center) {
  // Union-find over the given faces, joined through shared mesh vertices.
  const int n = static_cast<int>(faces.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<int, int> first_face_of_vertex;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const auto [it, fresh] = first_face_of_vertex.emplace(F3(faces[i], k), i);
      if (!fresh) parent[find_root(parent, i)] = find_root(parent, it->second);
    }
  std::unordered_map<int, std::vector<int>> members;  // root -> face indices
  for (int i = 0; i < n; ++i) members[find_root(parent, i)].push_back(i);
  auto position = [&](int v) { return Eigen::Vector3d(V.row(v).transpose() * unit + center); };
  std::vector<FaceRegion> out;
  for (auto& [root, idx] : members) {
    FaceRegion r;
    r.faces = static_cast<int>(idx.size());
    std::vector<int> ids;
    for (int i : idx) ids.push_back(faces[i]);
    std::sort(ids.begin(), ids.end());
    r.first_faces.assign(ids.begin(), ids.begin() + static_cast<long>(std::min(ids.size(), kListedFaces)));
    std::vector<int> verts;
    for (int f : ids)
      for (int k = 0; k < 3; ++k) verts.push_back(F3(f, k));
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    r.min_vertex = verts.front();
    r.max_vertex = verts.back();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    r.box_min = r.box_max = position(verts.front());
    for (int v : verts) {
      const Eigen::Vector3d p = position(v);
      sum += p;
      r.box_min = r.box_min.cwiseMin(p);
      r.box_max = r.box_max.cwiseMax(p);
    }
    const Eigen::Vector3d centroid = sum / static_cast<double>(verts.size());
    double best = std::numeric_limits<double>::infinity();
    for (int v : verts) {
      const double d = (position(v) - centroid).norm();
      if (d < best) { best = d; r.center_vertex = v; }
    }
    best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < marks.size(); ++k) {
      if (marks[k] < 0 || marks[k] >= V.rows()) continue;
      const double d = (position(marks[k]) - position(r.center_vertex)).norm();
      if (d < best) {
        best = d;
        r.nearest_mark = static_cast<int>(k);
        r.nearest_mark_vertex = marks[k];
        r.nearest_mark_distance = d;
      }
    }
    out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const FaceRegion& a, const FaceRegion& b) {
    return a.faces != b.faces ? a.faces > b.faces : a.first_faces.front() < b.first_faces.front();
  });
  return out;
}

nlohmann::json MapWarning::to_json() const {
  nlohmann::json regs = nlohmann::json::array();
  for (const auto& r : regions) regs.push_back(r.to_json());
  nlohmann::json j = {{"kind", kind}, {"faces", faces}, {"regions", regs}, {"more_regions", more_regions},
                      {"message", message}};
  if (kind == "extreme-distortion") j["max_distortion"] = max_distortion;
  return j;
}

FaceVerdict face_verdict(const FaceOrientation& o, const Eigen::VectorXd& K, const MapQualityInput& in) {
  FaceVerdict v;
  auto finding = [&](const std::string& kind, const std::vector<int>& faces) {
    MapWarning w;
    w.kind = kind;
    w.faces = static_cast<int>(faces.size());
    if (in.V && in.F3 && !faces.empty()) {
      std::vector<FaceRegion> regs = face_regions(*in.V, *in.F3, faces, in.marks, in.unit, in.center);
      w.more_regions = static_cast<int>(regs.size() > kListedRegions ? regs.size() - kListedRegions : 0);
      if (regs.size() > kListedRegions) regs.resize(kListedRegions);
      w.regions = std::move(regs);
    }
    return w;
  };
  auto where = [](const MapWarning& w) {
    if (w.regions.empty()) return std::string();
    std::string s = ": " + w.regions.front().text();
    const int others = static_cast<int>(w.regions.size()) - 1 + w.more_regions;
    if (others > 0) s += "; and " + std::to_string(others) + " more region" + (others > 1 ? "s" : "");
    return s;
  };
  auto hint_vertex = [](const MapWarning& w) {
    return w.regions.empty() ? std::string() : " (e.g. vertex " + std::to_string(w.regions.front().center_vertex) + ")";
  };
  if (o.flipped > 0) {
    MapWarning w = finding("flipped-faces", o.flipped_ids);
    w.message = std::to_string(o.flipped) + " flipped face" + (o.flipped > 1 ? "s" : "") +
                " (exactly negative signed area): not a bijective map" + where(w);
    v.findings.push_back(std::move(w));
  }
  if (o.degenerate > 0) {
    MapWarning w = finding("degenerate-faces", o.degenerate_ids);
    w.message = std::to_string(o.degenerate) + " face" + (o.degenerate > 1 ? "s" : "") +
                " with exactly zero area (corners collinear or rounded onto each other): not a bijective map" +
                where(w) + "; try --cones auto, or a mark nearer this region" + hint_vertex(w);
    v.findings.push_back(std::move(w));
  }
  if (o.collapsed > 0) {
    MapWarning w = finding("collapsed-faces", o.collapsed_ids);
    w.message = std::to_string(o.collapsed) + " face" + (o.collapsed > 1 ? "s" : "") +
                " collapsed below double precision (positive, not flipped, but too small to resolve their shape)" +
                where(w) +
                "; a harmonic map shrinks regions far from every mark exponentially: try --cones auto, or a mark "
                "nearer this region" + hint_vertex(w);
    v.findings.push_back(std::move(w));
  }
  {
    // Extreme distortion among the faces whose shape is resolved.
    std::vector<char> excluded(static_cast<size_t>(K.size()), 0);
    for (const auto* ids : {&o.flipped_ids, &o.degenerate_ids, &o.collapsed_ids})
      for (int f : *ids) if (f < K.size()) excluded[f] = 1;
    std::vector<int> extreme;
    double kmax = 0;
    for (Eigen::Index f = 0; f < K.size(); ++f) {
      if (excluded[f] || !(K[f] > kExtremeDistortion)) continue;
      extreme.push_back(static_cast<int>(f));
      kmax = std::max(kmax, K[f]);
    }
    if (!extreme.empty()) {
      MapWarning w = finding("extreme-distortion", extreme);
      w.max_distortion = kmax;
      w.message = std::to_string(extreme.size()) + " face" + (extreme.size() > 1 ? "s" : "") +
                  " with conformal distortion over " + num(kExtremeDistortion) + " (max " + num(kmax) + ")" + where(w) +
                  "; cause: " +
                  (in.distortion_cause.empty()
                       ? "regions far from every mark are stretched by the harmonic map; try --cones auto, or a mark "
                         "nearer this region" + hint_vertex(w)
                       : in.distortion_cause);
      v.findings.push_back(std::move(w));
    }
  }
  for (const auto& w : v.findings) v.message += (v.message.empty() ? "" : "; ") + w.message;
  if (o.flipped + o.degenerate > 0) v.status = MapStatus::FlippedFaces;
  else if (o.collapsed > 0) v.status = MapStatus::CollapsedFaces;
  else if (!v.findings.empty()) v.status = MapStatus::ExtremeDistortion;
  return v;
}

}  // namespace orb
