#include "orbifold/groups/mark_label.h"

namespace orb {

std::string mark_label(const Role& role) {
  if (role.kind != RoleKind::Cone && role.kind != RoleKind::Corner) return role.name;
  return std::to_string(role.mark_index + 1) + " " + role.name + ": " + to_string(role.kind) + " " +
         std::to_string(role.order);
}

}  // namespace orb
