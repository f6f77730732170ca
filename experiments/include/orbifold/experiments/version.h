#pragma once
#include <string>
namespace orb {
/// Git revision the binary was configured from ("unknown" outside a git checkout).
std::string git_revision();
/// Library version string.
std::string version_string();
}  // namespace orb
