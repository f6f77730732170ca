#pragma once
// A flat test domain for the plane pictures (tests and benches): the unit square cut into n x n
// cells, two faces per cell, its vertices moved by a smooth warp that keeps the boundary and flips
// no face. Header-only.
#include <cmath>
#include "orbifold/core/mesh.h"

namespace orb {

/// uv: (n+1)^2 by 2; F: 2 n^2 by 3, faces 2k and 2k+1 in cell k = j n + i, whose centre is
/// ((i + 0.5) / n, (j + 0.5) / n) (warped_grid_cell_centre). n >= 1.
inline void make_warped_grid(int n, RowMat2d& uv, RowMat3i& F) {
  const double pi = 3.14159265358979323846;
  uv.resize((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      uv.row(j * (n + 1) + i) << x + 0.1 / (2 * pi) * std::sin(2 * pi * x) * std::sin(pi * y),
          y + 0.1 / (2 * pi) * std::sin(2 * pi * y) * std::sin(pi * x);
    }
  F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      F.row(f++) << a, b, c;
      F.row(f++) << a, c, d;
    }
}

/// The unwarped centre of face f's cell in make_warped_grid(n, ...).
inline Eigen::Vector2d warped_grid_cell_centre(int n, int f) {
  const int k = f / 2;
  return {(k % n + 0.5) / n, (k / n + 0.5) / n};
}

}  // namespace orb
