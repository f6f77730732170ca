#pragma once
// Mesh file readers and writers: OBJ, OFF, PLY (ascii, binary little/big endian).
// Readers never trust counts in a header for allocation beyond what the file can hold, and throw
// IOError("file:line: what was expected, what was found") (byte offset for binary PLY).
#include <cstdio>
#include <string>
#include <string_view>
#include "orbifold/core/mesh.h"

namespace orb {

/// Reads a polygon mesh; the format is chosen by extension (.obj .off .ply, case-insensitive).
/// Throws IOError on unreadable/malformed files, out-of-range indices, non-finite coordinates,
/// faces with fewer than 3 vertices, or no faces at all.
/// OBJ: v and f lines (v, v/vt, v//vn, v/vt/vn, negative = relative); other statements ignored.
/// OFF: optional comments, [C|N|ST...]OFF header (optional), counts, extra values per line ignored.
/// PLY: ascii / binary_little_endian / binary_big_endian; vertex x, y, z of any scalar type among
/// other properties; face list vertex_indices or vertex_index of integer type; other elements skipped.
PolyMesh read_poly_mesh(const std::string& path);
PolyMesh read_obj(const std::string& path);
PolyMesh read_off(const std::string& path);
PolyMesh read_ply(const std::string& path);
/// The same readers on a file's bytes already in memory; `name` stands for the file in messages
/// (the file readers above load the whole file and call these). Used by the fuzz targets.
PolyMesh read_obj_buffer(std::string_view bytes, const std::string& name);
/// read_obj_buffer in `pieces` parts split at line starts, each on its own thread (1..16; 1 =
/// one pass on this thread; files from 2 GB on are read as one piece). The mesh and every error
/// message are those of pieces = 1; the overload above reads in one piece.
PolyMesh read_obj_buffer(std::string_view bytes, const std::string& name, int pieces);
PolyMesh read_off_buffer(std::string_view bytes, const std::string& name);
PolyMesh read_ply_buffer(std::string_view bytes, const std::string& name);

/// Triangle mesh from a polygon mesh. Throws MeshError naming the first non-triangle face
/// (use triangulate_polygons() to fan-split them on request).
TriMesh to_trimesh(const PolyMesh& p);
/// Fan-triangulates every polygon (no-op for triangles).
PolyMesh triangulate_polygons(const PolyMesh& p);
/// read_poly_mesh + to_trimesh.
TriMesh read_mesh(const std::string& path);

/// Writes OBJ; if uv is given, writes `vt` per row of uv and faces as f v/vt.
/// uv: #UV by 2, uv_index: #F by 3 into uv (if uv_index is null, uv must be #V by 2, one per
/// vertex). Throws InputError on mismatched shapes or indices. Coordinates are written in the
/// shortest form that reads back to the same double. Writes to path.tmp and renames on success.
void write_obj(const std::string& path, const TriMesh& m, const RowMat2d* uv = nullptr,
               const RowMat3i* uv_index = nullptr);
void write_off(const std::string& path, const TriMesh& m);
/// binary little-endian if binary, else ascii; coordinates as `double` (exact round trip), faces
/// as `list uchar int vertex_indices`.
void write_ply(const std::string& path, const TriMesh& m, bool binary = true);
/// By extension.
void write_mesh(const std::string& path, const TriMesh& m);

/// Writes text atomically: to "<path>.tmp" then rename. Throws IOError.
void write_text_file_atomic(const std::string& path, const std::string& content);
/// Same for arbitrary bytes. Throws IOError if the folder does not exist or writing fails; no
/// partial file is left under the final name.
void write_binary_file_atomic(const std::string& path, const std::string& bytes);

/// A file written in pieces under "<path>.tmp" and renamed onto path by commit(), so that a large
/// output is formatted in a small reused buffer instead of one string of the whole file. Destroyed
/// without commit() (an exception while writing), the ".tmp" it made is removed and path untouched.
/// Throws IOError if the folder does not exist or a write fails.
class AtomicFileWriter {
public:
  explicit AtomicFileWriter(const std::string& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void write(const char* data, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  /// Writes s once it holds at least `chunk` bytes and clears it (keeping its capacity).
  void write_if_full(std::string& s, size_t chunk = kChunk) {
    if (s.size() >= chunk) {
      write(s);
      s.clear();
    }
  }
  void commit();
  static constexpr size_t kChunk = size_t(1) << 20;  ///< 1 MB: the buffer stays in cache

private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace orb
