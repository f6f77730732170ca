// orbifold_io_bench: throughput of the output writers (embedding.obj with per-corner UVs, ascii
// and binary PLY, OFF, the per-face measures as faces.csv and faces.ply) on noisy icospheres, each
// as MB/s and as a ratio to the raw write of a buffer of the same size in the same run (the disk
// and page-cache floor). Also reads every file back and checks that the numbers are bit-equal.
// Prints a markdown table: median of --reps writes after one warm-up, wall and CPU seconds; then
// the readers (read_mesh of OBJ, OFF, binary PLY; read_uv_obj of embedding.obj) as MB/s against a
// raw read of the same file into memory in the same run.
// Usage: orbifold_io_bench [--sizes 40000,160000,655362] [--reps 3] [--dir /tmp]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>
#include <unistd.h>

#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/analysis/face_ply.h"
#include "orbifold/analysis/layout_measure.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/uv_obj.h"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall = 0, cpu = 0;
};

Timing median_of(int reps, const std::function<void()>& fn) {
  fn();  // warm-up
  std::vector<Timing> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    fn();
    t.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), cpu_seconds() - c0});
  }
  std::sort(t.begin(), t.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
  return t[t.size() / 2];
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  std::vector<int> sizes = {40000, 160000, 655362};
  int reps = 3;
  std::string base = std::filesystem::temp_directory_path().string();
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--dir")) base = argv[++i];
    else if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      for (std::string x; std::getline(ss, x, ',');) sizes.push_back(std::atoi(x.c_str()));
    }
  }
  const std::string dir = base + "/orbifold_io_bench_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::printf("| vertices | file | MB | wall s | CPU s | MB/s (wall) | MB/s (CPU) | raw write MB/s | / raw | exact |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    const orb::TriMesh m = orb::make_icosphere_near(n, 0.2, 1);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    orb::RowMat2d uv(m.num_vertices(), 2);
    for (Eigen::Index i = 0; i < uv.rows(); ++i) uv.row(i) << u(rng), u(rng);
    const orb::FaceMeasures fm = orb::face_measures(m.V, m.F, uv, m.F);
    const orb::LayoutMeasurement lm = orb::measure_layout(m.V, m.F, uv, m.F);
    struct Case {
      std::string name, file;
      std::function<void(const std::string&)> write;
      std::function<bool(const std::string&)> exact;
    };
    auto mesh_exact = [&m](const std::string& p) {
      const orb::TriMesh b = orb::read_mesh(p);
      return same_bits(b.V, m.V) && b.F == m.F;
    };
    std::vector<Case> cases = {
        {"embedding.obj (v, vt, f v/vt)", "out.obj", [&](const std::string& p) { orb::write_obj(p, m, &uv, &m.F); },
         [&](const std::string& p) {
           const orb::UvObj o = orb::read_uv_obj(p);
           return same_bits(o.V, m.V) && same_bits(o.uv, uv) && o.F == m.F;
         }},
        {"mesh.ply (binary)", "out.ply", [&](const std::string& p) { orb::write_ply(p, m, true); }, mesh_exact},
        {"mesh.ply (ascii)", "out.ply", [&](const std::string& p) { orb::write_ply(p, m, false); }, mesh_exact},
        {"mesh.off", "out.off", [&](const std::string& p) { orb::write_off(p, m); }, mesh_exact},
        {"faces.csv", "faces.csv", [&](const std::string& p) { orb::write_text_file_atomic(p, lm.faces_csv()); },
         [&](const std::string& p) {
           std::FILE* f = std::fopen(p.c_str(), "r");
           char line[4096];
           if (!f || !std::fgets(line, sizeof line, f)) return false;
           bool ok = true;
           auto eq = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
           for (int face = 0; ok && std::fgets(line, sizeof line, f); ++face) {
             char* q = std::strchr(line, ',');
             ok = q && eq(std::strtod(q + 1, &q), fm.area3d[face]);
             for (const Eigen::VectorXd& v : fm.values) ok = ok && *q == ',' && eq(std::strtod(q + 1, &q), v[face]);
           }
           std::fclose(f);
           return ok;
         }},
        {"faces.ply (ascii, measures)", "faces.ply",
         [&](const std::string& p) { orb::write_text_file_atomic(p, orb::face_measures_ply(m.V, m.F, fm, &uv)); },
         nullptr},
    };
    for (const Case& c : cases) {
      const std::string path = dir + "/" + c.file;
      const Timing t = median_of(reps, [&] { c.write(path); });
      const double mb = std::filesystem::file_size(path) / 1e6;
      const std::string exact = c.exact ? (c.exact(path) ? "bit-equal" : "DIFFERS") : "-";
      // The floor: a buffer of the same size written the same way (atomic temp file + rename).
      const std::string bytes(static_cast<size_t>(mb * 1e6), 'x');
      const Timing raw = median_of(reps, [&] { orb::write_binary_file_atomic(path, bytes); });
      std::printf("| %d | %s | %.1f | %.3f | %.3f | %.0f | %.0f | %.0f | %.2f | %s |\n", m.num_vertices(), c.name.c_str(), mb,
                  t.wall, t.cpu, mb / t.wall, mb / std::max(t.cpu, 1e-9), mb / raw.wall, raw.wall / t.wall, exact.c_str());
      std::fflush(stdout);
    }
  }
  // Readers: the mesh formats `orbifold embed` reads, and embedding.obj (read_uv_obj).
  std::printf("\n| vertices | reader | MB | wall s | CPU s | MB/s (wall) | MB/s (CPU) | raw read MB/s (wall) | / raw | exact |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    const orb::TriMesh m = orb::make_icosphere_near(n, 0.2, 1);
    orb::RowMat2d uv(m.num_vertices(), 2);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Index i = 0; i < uv.rows(); ++i) uv.row(i) << u(rng), u(rng);
    struct Reader {
      std::string name, file;
      std::function<void(const std::string&)> write;
      std::function<bool(const std::string&)> read_exact;
    };
    auto mesh_read = [&m](const std::string& p) {
      const orb::TriMesh b = orb::read_mesh(p);
      return same_bits(b.V, m.V) && b.F == m.F;
    };
    const std::vector<Reader> readers = {
        {"read_mesh OBJ (v, f)", "in.obj", [&](const std::string& p) { orb::write_obj(p, m); }, mesh_read},
        {"read_mesh OFF", "in.off", [&](const std::string& p) { orb::write_off(p, m); }, mesh_read},
        {"read_mesh PLY (binary)", "in.ply", [&](const std::string& p) { orb::write_ply(p, m, true); }, mesh_read},
        {"read_uv_obj embedding.obj", "emb.obj", [&](const std::string& p) { orb::write_obj(p, m, &uv, &m.F); },
         [&](const std::string& p) {
           const orb::UvObj o = orb::read_uv_obj(p);
           return same_bits(o.V, m.V) && same_bits(o.uv, uv) && o.F == m.F;
         }},
    };
    for (const Reader& rd : readers) {
      const std::string path = dir + "/" + rd.file;
      rd.write(path);
      const double mb = std::filesystem::file_size(path) / 1e6;
      bool exact = true;
      const Timing t = median_of(reps, [&] { exact = rd.read_exact(path) && exact; });
      // The floor: the same file read into memory in one piece.
      const Timing raw = median_of(reps, [&] {
        std::ifstream in(path, std::ios::binary);
        std::string bytes(static_cast<size_t>(mb * 1e6) + 1, '\0');
        in.read(&bytes[0], static_cast<std::streamsize>(bytes.size()));
        if (in.gcount() <= 0) std::abort();
      });
      std::printf("| %d | %s | %.1f | %.3f | %.3f | %.0f | %.0f | %.0f | %.2f | %s |\n", m.num_vertices(), rd.name.c_str(), mb,
                  t.wall, t.cpu, mb / t.wall, mb / std::max(t.cpu, 1e-9), mb / raw.wall, raw.wall / t.wall,
                  exact ? "bit-equal" : "DIFFERS");
      std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
