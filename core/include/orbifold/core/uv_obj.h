#pragma once
// Reading a UV layout from an OBJ: `v` positions, `vt` texture coordinates and triangle faces
// with a texture index at every corner (`f v/vt` or `f v/vt/vn`), as UV tools write them.
#include <string>
#include <string_view>
#include "orbifold/core/mesh.h"

namespace orb {

/// The layout as read. V: #V by 3; uv: #UV by 2; F: #F by 3 into V; Fuv: #F by 3 into uv
/// (row f of both is the file's f-th face, corners in file order).
struct UvObj {
  RowMat3d V;
  RowMat2d uv;
  RowMat3i F, Fuv;
  std::string source;
};

/// Throws IOError ("file:line: expected ..., found ...") on an unreadable file, a malformed line,
/// a non-finite v or vt value, a face that is not a triangle, a corner without a vt index, an
/// index out of range, and on a file with no vt lines or no faces. `w` values of vt are ignored.
UvObj read_uv_obj(const std::string& path);
UvObj read_uv_obj_buffer(std::string_view bytes, const std::string& name);

}  // namespace orb
