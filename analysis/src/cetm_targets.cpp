#include "orbifold/analysis/cetm_targets.h"
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

Eigen::VectorXd cetm_target_angles(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                                   const OrbifoldCut& oc) {
  constexpr double kPi = 3.14159265358979323846;
  const int nv = m.num_vertices();
  Eigen::VectorXd t = Eigen::VectorXd::Constant(nv, 2 * kPi);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e))
      for (int v : topo.edge_v[e]) t[v] = kPi;
  for (const auto& [name, v] : oc.role_vertex) {
    const Role& r = group.role(name);
    ORB_ASSERT(v >= 0 && v < nv, "CETM targets: role vertex out of range");
    if (r.kind == RoleKind::Cone) t[v] = 2 * kPi / r.order;
    else if (r.kind == RoleKind::Corner) t[v] = kPi / r.order;
  }
  const double sum = t.sum(), want = kPi * m.num_faces();
  if (std::abs(sum - want) > 1e-9 * want) {
    std::ostringstream s;
    s.precision(12);
    s << "CETM: the target angles of group " << group.conway << " sum to " << sum << " but a mesh with "
      << m.num_faces() << " faces needs pi #F = " << want << " (Gauss-Bonnet)";
    throw InputError(s.str());
  }
  return t;
}

}  // namespace orb
