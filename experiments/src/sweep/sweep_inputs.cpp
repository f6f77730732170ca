// Sweep inputs: folder / glob / list-file listing, path-hash shards, content hashes.
#include "orbifold/experiments/sweep_inputs.h"
#include <glob.h>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"

namespace fs = std::filesystem;

namespace orb {

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<size_t>(i)] = digits[h & 15];
  return s;
}

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::string buf(1 << 16, '\0');
  while (in) {
    in.read(&buf[0], static_cast<std::streamsize>(buf.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buf[static_cast<size_t>(i)]);
      h *= 0x100000001b3ULL;
    }
  }
  if (in.bad()) return "";
  return hex64(h);
}

bool is_mesh_file_name(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

namespace {

bool has_glob_chars(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

/// Every regular file under a folder, sorted; mesh names into `meshes`, others into `ignored`.
void list_folder(const fs::path& dir, std::vector<std::string>& meshes, std::vector<std::string>& ignored) {
  std::vector<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw InputError(dir.string() + ": cannot list folder (" + ec.message() + ")");
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(dir.string() + ": cannot list folder (" + ec.message() + ")");
    if (it->is_regular_file(ec)) files.push_back(it->path().lexically_normal().string());
  }
  std::sort(files.begin(), files.end());
  for (auto& f : files) (is_mesh_file_name(f) ? meshes : ignored).push_back(f);
}

}  // namespace

SweepInputList list_sweep_inputs(const std::vector<std::string>& specs, const std::string& base_dir) {
  if (specs.empty()) throw InputError("sweep: no inputs (expected a folder, a glob, a mesh file or a list file)");
  SweepInputList out;
  std::set<std::string> seen;
  auto add = [&](const std::string& p) {
    if (seen.insert(p).second) out.meshes.push_back(p);
    else ++out.duplicates;
  };
  for (const auto& spec : specs) {
    if (spec.empty()) throw InputError("sweep: empty input name");
    const std::string path = resolve_path(spec, base_dir);
    std::vector<std::string> meshes;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      list_folder(path, meshes, out.ignored);
      if (meshes.empty())
        throw InputError(spec + ": folder holds no mesh files (.obj, .off, .ply)" +
                         (out.ignored.empty() ? std::string() : " among its files"));
    } else if (fs::is_regular_file(path, ec) && is_mesh_file_name(path)) {
      meshes.push_back(fs::path(path).lexically_normal().string());
    } else if (fs::is_regular_file(path, ec)) {
      // A list file: one path per line.
      std::ifstream in(path);
      if (!in) throw InputError(spec + ": cannot read list file");
      const std::string dir = fs::path(path).parent_path().string();
      std::string line;
      while (std::getline(in, line)) {
        const auto b = line.find_first_not_of(" \t\r");
        if (b == std::string::npos || line[b] == '#') continue;
        const auto e = line.find_last_not_of(" \t\r");
        meshes.push_back(resolve_path(line.substr(b, e - b + 1), dir));
      }
      if (meshes.empty()) throw InputError(spec + ": list file names no meshes (one path per line expected)");
    } else if (has_glob_chars(spec)) {
      glob_t g{};
      const int rc = ::glob(path.c_str(), 0, nullptr, &g);
      std::vector<std::string> matches;
      if (rc == 0)
        for (size_t i = 0; i < g.gl_pathc; ++i) matches.push_back(g.gl_pathv[i]);
      ::globfree(&g);
      if (matches.empty()) throw InputError(spec + ": no file matches the pattern");
      for (const auto& m : matches) {
        if (fs::is_directory(m, ec)) list_folder(m, meshes, out.ignored);
        else if (is_mesh_file_name(m)) meshes.push_back(fs::path(m).lexically_normal().string());
        else out.ignored.push_back(m);
      }
      if (meshes.empty()) throw InputError(spec + ": the pattern matches no mesh files (.obj, .off, .ply)");
    } else {
      throw InputError(spec + ": no such file or folder");
    }
    for (const auto& m : meshes) add(m);
  }
  return out;
}

bool ShardSpec::valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (count < 1) return fail("shard: the shard count must be at least 1 (found " + std::to_string(count) + ")");
  if (index < 1 || index > count)
    return fail("shard: the shard number must be 1.." + std::to_string(count) + " (found " + std::to_string(index) +
                "; Slurm: --array=1-" + std::to_string(count) + ")");
  return true;
}

std::string ShardSpec::to_string() const { return std::to_string(index) + "/" + std::to_string(count); }

ShardSpec parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) {
    size_t used = 0;
    long v = -1;
    try {
      v = std::stol(s, &used);
    } catch (...) {
      used = 0;
    }
    if (s.empty() || used != s.size() || !std::isdigit(static_cast<unsigned char>(s[0])) || v > 1000000000)
      throw InputError("--shard " + text + ": expected k/n with whole numbers, 1 <= k <= n (e.g. 2/8)");
    return static_cast<int>(v);
  };
  if (slash == std::string::npos) throw InputError("--shard " + text + ": expected k/n, 1 <= k <= n (e.g. 2/8)");
  ShardSpec s;
  s.index = number(text.substr(0, slash));
  s.count = number(text.substr(slash + 1));
  std::string why;
  if (!s.valid(&why)) throw InputError("--shard " + text + ": " + why);
  return s;
}

int shard_of(const std::string& mesh_path, int count) {
  ORB_ASSERT(count >= 1, "shard_of: count < 1");
  return 1 + static_cast<int>(fnv1a64(mesh_path) % static_cast<std::uint64_t>(count));
}

std::vector<std::string> shard_meshes(const std::vector<std::string>& all, const ShardSpec& s) {
  std::string why;
  if (!s.valid(&why)) throw InputError(why);
  std::vector<std::string> out;
  for (const auto& m : all)
    if (shard_of(m, s.count) == s.index) out.push_back(m);
  return out;
}

}  // namespace orb
