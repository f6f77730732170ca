// Marks and seams of a cut as spheres/tubes (3D) and polylines (tile picture), in shared colours.
#include "orbifold/analysis/cut_decorations.h"

#include <algorithm>
#include <string>
#include "orbifold/core/errors.h"

namespace orb {

CutDecorations3d cut_decorations_3d(const RowMat3d& V, const OrbifoldCut& cut, double mark_radius, double tube_radius) {
  CutDecorations3d out;
  if (V.rows() == 0) return out;
  const double diag = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const double scale = diag > 0 ? diag : 1.0;
  auto pos = [&](int c) {
    const int v = cut.cut.orig.at(static_cast<size_t>(c));
    if (v < 0 || v >= V.rows())
      throw InputError("cut decorations: cut vertex " + std::to_string(c) + " copies vertex " + std::to_string(v) +
                       ", the mesh has " + std::to_string(V.rows()));
    return Eigen::Vector3d(V.row(v).transpose());
  };
  for (size_t k = 0; k < cut.mark_roles.size(); ++k) {
    const auto it = cut.role_vertex.find(cut.mark_roles[k]);
    if (it == cut.role_vertex.end() || it->second < 0 || it->second >= V.rows()) continue;
    out.spheres.push_back({Eigen::Vector3d(V.row(it->second).transpose()), mark_radius * scale,
                           mark_colour(static_cast<int>(k))});
  }
  auto tube = [&](const std::vector<int>& cs, const Rgb& colour) {
    if (cs.size() < 2) return;
    Tube3 t;
    t.radius = tube_radius * scale;
    t.colour = colour;
    for (int c : cs) t.points.push_back(pos(c));
    out.tubes.push_back(std::move(t));
  };
  for (size_t i = 0; i < cut.seams.size(); ++i) tube(cut.seams[i].a, seam_colour(static_cast<int>(i)));
  for (const MirrorSide& m : cut.mirrors) tube(m.vertices, mirror_colour());
  return out;
}

Eigen::Vector3d view_towards(const CutDecorations3d& deco, const RowMat3d& V, UpAxis up_axis) {
  const Eigen::Matrix3d frame = up_frame(up_axis);
  const Eigen::Vector3d up = frame.row(1).transpose(), front = frame.row(2).transpose();
  if (V.rows() == 0) return front;
  const Eigen::Vector3d c = 0.5 * (V.colwise().maxCoeff() + V.colwise().minCoeff()).transpose();
  std::vector<Eigen::Vector3d> marks, cut;
  for (const auto& s : deco.spheres)
    if ((s.centre - c).norm() > 0) marks.push_back((s.centre - c).normalized());
  for (const auto& t : deco.tubes)
    for (const auto& p : t.points)
      if ((p - c).norm() > 0) cut.push_back((p - c).normalized());
  if (marks.empty() && cut.empty()) return front;
  // A flat mesh (bounding box thinner than 15 % of its largest side) is seen face on.
  const Eigen::Vector3d e = (V.colwise().maxCoeff() - V.colwise().minCoeff()).transpose();
  int thin = 0;
  e.minCoeff(&thin);
  const bool flat = e[thin] < 0.15 * e.maxCoeff();
  Eigen::Vector3d best = front;
  double best_score = -1;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Eigen::Vector3d d = Eigen::Vector3d(x, y, z).normalized();
        if (flat && std::abs(d[thin]) < 0.99) continue;
        // What faces the camera (in-plane points count half).
        double score = 0.05 * (1 - std::abs(d.dot(up)));  // ties: from the side
        for (const auto& m : marks) score += 3.0 * (0.5 + 0.5 * m.dot(d)) / marks.size();
        for (const auto& p : cut) score += (0.5 + 0.5 * p.dot(d)) / cut.size();
        if (score > best_score + 1e-12) {
          best_score = score;
          best = d;
        }
      }
  return best;
}

std::vector<Polyline2> seam_polylines(const OrbifoldCut& cut, const RowMat2d& uv) {
  if (uv.rows() < cut.cut.num_vertices())
    throw InputError("seam polylines: uv has " + std::to_string(uv.rows()) + " rows for " +
                     std::to_string(cut.cut.num_vertices()) + " cut vertices");
  std::vector<Polyline2> out;
  auto line = [&](const std::vector<int>& cs, const Rgb& colour) {
    if (cs.size() < 2) return;
    Polyline2 p;
    p.colour = colour;
    for (int c : cs) p.points.emplace_back(uv(c, 0), uv(c, 1));
    out.push_back(std::move(p));
  };
  for (size_t i = 0; i < cut.seams.size(); ++i) {
    line(cut.seams[i].a, seam_colour(static_cast<int>(i)));
    line(cut.seams[i].b, seam_colour(static_cast<int>(i)));
  }
  for (const MirrorSide& m : cut.mirrors) line(m.vertices, mirror_colour());
  return out;
}

}  // namespace orb
