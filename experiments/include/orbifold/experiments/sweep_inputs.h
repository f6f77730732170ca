#pragma once
// The inputs of a dataset sweep: which mesh files a folder, a glob or a list file names, the
// shard (a deterministic 1/n of them by a hash of the mesh path) and the content hash that keys
// a finished row. Pure listing and hashing; nothing here reads a mesh.
#include <cstdint>
#include <string>
#include <vector>

namespace orb {

/// 64-bit FNV-1a of the bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);
/// The 16 lower-case hex digits of h.
std::string hex64(std::uint64_t h);
/// fnv1a64 of a file's bytes as hex, or "" if the file cannot be read (its row then has the
/// reader's error).
std::string file_content_hash(const std::string& path);

/// .obj, .off, .ply (case-insensitive): the names a folder listing takes.
bool is_mesh_file_name(const std::string& path);

/// What the input specs name. `meshes` in order: each spec's files sorted by path, specs in the
/// order given, each path once (later repeats are counted in `duplicates`).
struct SweepInputList {
  std::vector<std::string> meshes;   ///< paths (lexically normal), as the table's `mesh` column
  std::vector<std::string> ignored;  ///< files in listed folders that are not meshes (by name)
  int duplicates = 0;
};

/// Each spec is a folder (every mesh file under it, recursively), a glob pattern (* ? [...]), a
/// mesh file, or a list file (any other file: one path per line, `#` comments and blank lines
/// skipped, relative paths against the list's folder; entries are kept even if missing, so they
/// get their error row). Relative specs resolve against base_dir ("" = the working folder);
/// "shared:" as in resolve_path. Throws InputError for a spec that names nothing (no such path,
/// a glob without matches, a folder without meshes) or an unreadable list file.
SweepInputList list_sweep_inputs(const std::vector<std::string>& specs, const std::string& base_dir);

/// Shard k of n (1 <= k <= n): the meshes whose path hash is k - 1 modulo n.
struct ShardSpec {
  int index = 1, count = 1;
  bool valid(std::string* why) const;
  std::string to_string() const;  ///< "k/n"
};
/// Parses "k/n" (Slurm: $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT with --array=1-n).
/// Throws InputError naming the text.
ShardSpec parse_shard(const std::string& text);
/// The shard (1..n) of a mesh path: 1 + fnv1a64(path) mod n. Depends on the path only.
int shard_of(const std::string& mesh_path, int count);
/// The meshes of `all` in shard s, in their order.
std::vector<std::string> shard_meshes(const std::vector<std::string>& all, const ShardSpec& s);

}  // namespace orb
