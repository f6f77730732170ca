// orbifold_cgal_peer: the same orbifold-Tutte embedding computed by CGAL's
// Surface_mesh_parameterization::Orbifold_Tutte_parameterizer_3 (Square = 442, Diamond = 333,
// Triangle = 632, Parallelogram = 2222), timed stage by stage, on the same mesh as orbifold_bench
// (an orb-generated icosphere or a mesh file) with the same cones. Optional: built only if CMake
// finds CGAL. Writes one JSON object (--out FILE, else stdout).
//
// CGAL's pipeline: Surface_mesh from the vertex/face arrays; seams = Dijkstra shortest paths between
// consecutive cones (orbifold_shortest_path.h) marked on a Seam_mesh; cones located on the seam
// mesh; parameterize() assembles the KKT system (cotan Laplacian of the cut mesh plus Lagrange
// multipliers for cone positions and seam rotations) and solves it with UMFPACK (64-bit indices;
// --solver umfpack, the default: the fastest solver CGAL's traits can use) or CGAL's default Eigen
// SparseLU (COLAMD ordering; --solver sparselu). A timing wrapper around the solver traits splits
// the linear solve. --obj FILE writes the cut (seam) mesh with its UVs as an OBJ (v, vt, f a/a b/b c/c),
// the same kind of file `orbifold embed` writes, so that process walls compare the same work.
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/orbifold_shortest_path.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <list>
#include <set>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>
#include <nlohmann/json.hpp>

#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> SurfaceMesh;
typedef boost::graph_traits<SurfaceMesh>::edge_descriptor SM_edge_descriptor;
typedef boost::graph_traits<SurfaceMesh>::halfedge_descriptor SM_halfedge_descriptor;
typedef boost::graph_traits<SurfaceMesh>::vertex_descriptor SM_vertex_descriptor;
typedef SurfaceMesh::Property_map<SM_halfedge_descriptor, Point_2> UV_pmap;
typedef SurfaceMesh::Property_map<SM_edge_descriptor, bool> Seam_edge_pmap;
typedef SurfaceMesh::Property_map<SM_vertex_descriptor, bool> Seam_vertex_pmap;
typedef CGAL::Seam_mesh<SurfaceMesh, Seam_edge_pmap, Seam_vertex_pmap> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
namespace SMP = CGAL::Surface_mesh_parameterization;

/// CGAL's default solver (Eigen SparseLU through Eigen_solver_traits) with each step timed.
struct SolveTimes {
  double finalize = 0, analyze = 0, factorize = 0, solve = 0;
  long n = 0, nnz = 0;
};
SolveTimes g_solve;
bool g_umfpack = true;

typedef Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType> LU;
struct Timed_solver_traits : public CGAL::Eigen_solver_traits<LU> {
  typedef CGAL::Eigen_solver_traits<LU> Base;
  typedef Base::Matrix Matrix;
  typedef Base::Vector Vector;
  typedef Base::NT NT;
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    D = 1;
    auto t0 = Clock::now();
    const auto& E = A.eigen_object();  // triplets -> compressed matrix on first access
    g_solve.finalize = since(t0);
    g_solve.n = static_cast<long>(E.rows());
    g_solve.nnz = static_cast<long>(E.nonZeros());
    if (g_umfpack) {
      // UMFPACK with 64-bit indices (umfpack_dl_*), on a long-index copy of the matrix.
      t0 = Clock::now();
      const Eigen::SparseMatrix<double, Eigen::ColMajor, long> EL = E.cast<double>();
      Eigen::UmfPackLU<Eigen::SparseMatrix<double, Eigen::ColMajor, long>> umf;
      umf.analyzePattern(EL);
      g_solve.analyze = since(t0);
      t0 = Clock::now();
      umf.factorize(EL);
      g_solve.factorize = since(t0);
      if (umf.info() != Eigen::Success) return false;
      t0 = Clock::now();
      X = umf.solve(B);
      g_solve.solve = since(t0);
      return umf.info() == Eigen::Success;
    }
    t0 = Clock::now();
    solver().analyzePattern(E);
    g_solve.analyze = since(t0);
    t0 = Clock::now();
    solver().factorize(E);
    g_solve.factorize = since(t0);
    if (solver().info() != Eigen::Success) return false;
    t0 = Clock::now();
    X = solver().solve(B);
    g_solve.solve = since(t0);
    return solver().info() == Eigen::Success;
  }
};

/// The seam edges (mesh vertex pairs) of orbifold's cut, read from `orbifold embed` outputs: the
/// boundary edges of the cut mesh (embedding.obj's faces over cut vertices) mapped to mesh vertices
/// through cut_vertices.csv, each seam edge once. Edges at vertices the chord splitter added are not
/// mesh edges: then the cut cannot be used (throws).
std::vector<std::pair<long, long>> seams_of_orbifold_output(const std::string& obj, const std::string& csv) {
  const orb::TriMesh cut = orb::read_mesh(obj);
  std::vector<long> orig(static_cast<size_t>(cut.num_vertices()), -1);
  std::vector<char> added(orig.size(), 0);
  {
    std::ifstream in(csv);
    if (!in) throw std::runtime_error("cannot read " + csv);
    std::string line;
    std::getline(in, line);  // header
    long c, v, a;
    char k1, k2;
    while (in >> c >> k1 >> v >> k2 >> a) {
      if (c < 0 || c >= static_cast<long>(orig.size())) throw std::runtime_error(csv + ": bad cut vertex");
      orig[static_cast<size_t>(c)] = v;
      added[static_cast<size_t>(c)] = a != 0;
    }
  }
  std::set<std::pair<int, int>> half;
  for (int f = 0; f < cut.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) half.insert({cut.F(f, k), cut.F(f, (k + 1) % 3)});
  std::set<std::pair<long, long>> seams;
  for (const auto& [a, b] : half) {
    if (half.count({b, a})) continue;  // interior edge of the cut mesh
    if (added[static_cast<size_t>(a)] || added[static_cast<size_t>(b)])
      throw std::runtime_error("orbifold's cut splits edges (added vertices): not a cut of the input mesh");
    const long u = orig[static_cast<size_t>(a)], v = orig[static_cast<size_t>(b)];
    seams.insert({std::min(u, v), std::max(u, v)});
  }
  return {seams.begin(), seams.end()};
}

[[noreturn]] void usage(const std::string& err) {
  std::fprintf(stderr, "orbifold_cgal_peer: %s\n", err.c_str());
  std::fprintf(stderr,
               "usage: orbifold_cgal_peer (--size N [--noise 0.2] [--seed 1] | --mesh FILE) --cones a,b,c[,d]\n"
               "                          [--type square|diamond|triangle|parallelogram] [--weights cotan|mvc]\n"
               "                          [--seams FILE | --seams-from EMBEDDING.obj CUT_VERTICES.csv]\n"
               "                          [--solver umfpack|sparselu] [--obj FILE] [--out FILE]\n"
               "  cones: 0-based vertex ids in the order the seam visits them (square: order-4, order-2, order-4)\n"
               "  seams: 'u v' vertex pairs of a cut through the cones, used if CGAL's own paths overlap\n"
               "  seams-from: the same cut read from `orbifold embed` outputs (its cut mesh's boundary edges)\n"
               "  obj: the seam mesh with the UVs (one v and one vt line per seam-mesh vertex, f a/a b/b c/c)\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);  // re-executes once with allocator tunables (process_tuning.h)
  int size = 0;
  double noise = 0.2;
  std::uint64_t seed = 1;
  std::string mesh_file, out_file, obj_file, seams_file, seams_obj, seams_csv, type = "square", weights = "cotan";
  std::vector<int> cones;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage("missing value after " + a);
      return argv[++i];
    };
    if (a == "--size") size = std::atoi(next().c_str());
    else if (a == "--noise") noise = std::atof(next().c_str());
    else if (a == "--seed") seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--mesh") mesh_file = next();
    else if (a == "--out") out_file = next();
    else if (a == "--obj") obj_file = next();
    else if (a == "--seams") seams_file = next();
    else if (a == "--seams-from") {
      // orbifold embed's output folder files: embedding.obj (cut faces) and cut_vertices.csv
      seams_obj = next();
      if (i + 1 >= argc) usage("--seams-from needs EMBEDDING.obj CUT_VERTICES.csv");
      seams_csv = argv[++i];
    }
    else if (a == "--type") type = next();
    else if (a == "--weights") weights = next();
    else if (a == "--solver") {
      const std::string v = next();
      if (v != "umfpack" && v != "sparselu") usage("--solver must be umfpack or sparselu");
      g_umfpack = v == "umfpack";
    }
    else if (a == "--cones") {
      std::stringstream ss(next());
      std::string item;
      while (std::getline(ss, item, ',')) cones.push_back(std::atoi(item.c_str()));
    } else usage("unknown argument '" + a + "'");
  }
  SMP::Orbifold_type otype;
  if (type == "square") otype = SMP::Square;
  else if (type == "diamond") otype = SMP::Diamond;
  else if (type == "triangle") otype = SMP::Triangle;
  else if (type == "parallelogram") otype = SMP::Parallelogram;
  else usage("unknown --type " + type);
  const size_t want = otype == SMP::Parallelogram ? 4 : 3;
  if (cones.size() != want) usage("--type " + type + " needs " + std::to_string(want) + " cones");
  if (weights != "cotan" && weights != "mvc") usage("--weights must be cotan or mvc");
  if ((size > 0) == !mesh_file.empty()) usage("give exactly one of --size and --mesh");

  nlohmann::json out;
  out["type"] = type;
  out["weights"] = weights;
  out["cones"] = cones;
  out["solver"] = g_umfpack ? "UMFPACK LU (64-bit indices) via Eigen::UmfPackLU" : "Eigen SparseLU (COLAMD), CGAL default";
  out["solver_option"] = g_umfpack ? "umfpack" : "sparselu";
  try {
    auto t0 = Clock::now();
    const orb::TriMesh tm = size > 0 ? orb::make_icosphere_near(size, noise, seed) : orb::read_mesh(mesh_file);
    out["load"] = since(t0);
    out["vertices"] = tm.num_vertices();
    for (int c : cones)
      if (c < 0 || c >= tm.num_vertices()) throw std::runtime_error("cone id out of range");

    // Surface_mesh from the arrays.
    t0 = Clock::now();
    SurfaceMesh sm;
    sm.reserve(tm.num_vertices(), 3 * tm.num_faces() / 2, tm.num_faces());
    for (int v = 0; v < tm.num_vertices(); ++v) sm.add_vertex(Point_3(tm.V(v, 0), tm.V(v, 1), tm.V(v, 2)));
    for (int f = 0; f < tm.num_faces(); ++f) {
      const auto fd = sm.add_face(SM_vertex_descriptor(tm.F(f, 0)), SM_vertex_descriptor(tm.F(f, 1)),
                                  SM_vertex_descriptor(tm.F(f, 2)));
      if (fd == SurfaceMesh::null_face()) throw std::runtime_error("Surface_mesh rejected face " + std::to_string(f));
    }
    out["convert"] = since(t0);

    // Seams: shortest paths between consecutive cones (CGAL's own cut), marked on a Seam_mesh.
    // CGAL does not keep the second path from touching the first; if they overlap the cones cannot
    // be located on the seam, and with --seams FILE we fall back to orbifold's cut of the same cones.
    t0 = Clock::now();
    std::vector<SM_vertex_descriptor> cone_sm_vds;
    for (int c : cones) cone_sm_vds.push_back(SM_vertex_descriptor(c));
    std::vector<std::pair<SM_vertex_descriptor, SM_vertex_descriptor>> seam_pairs;
    {
      std::list<SM_edge_descriptor> seam_edges;
      // compute_shortest_paths_between_cones reports its early Dijkstra exit on std::cerr; mute it.
      std::streambuf* old = std::cerr.rdbuf(nullptr);
      SMP::compute_shortest_paths_between_cones(sm, cone_sm_vds.begin(), cone_sm_vds.end(), seam_edges);
      std::cerr.rdbuf(old);
      for (SM_edge_descriptor e : seam_edges) seam_pairs.emplace_back(source(e, sm), target(e, sm));
    }
    out["seams"] = since(t0);
    out["seam_source"] = "cgal shortest paths";

    typedef std::unordered_map<vertex_descriptor, int> Indices;
    std::unique_ptr<Mesh> mesh;
    Indices indices;
    std::unordered_map<vertex_descriptor, SMP::Cone_type> cmap;
    int counter = 0;
    auto build_seam_mesh = [&](const std::string& tag) {
      // Vertex indices on the seam mesh and cone location (as in CGAL's orbifold example).
      Seam_edge_pmap sep = sm.add_property_map<SM_edge_descriptor, bool>("e:on_seam" + tag, false).first;
      Seam_vertex_pmap svp = sm.add_property_map<SM_vertex_descriptor, bool>("v:on_seam" + tag, false).first;
      mesh = std::make_unique<Mesh>(sm, sep, svp);
      for (const auto& p : seam_pairs) mesh->add_seam(p.first, p.second);
      indices.clear();
      cmap.clear();
      boost::associative_property_map<Indices> vimap(indices);
      counter = 0;
      for (vertex_descriptor vd : vertices(*mesh)) put(vimap, vd, counter++);
      std::streambuf* old = std::cerr.rdbuf(nullptr);
      const bool ok = SMP::locate_cones(*mesh, cone_sm_vds.begin(), cone_sm_vds.end(), cmap);
      std::cerr.rdbuf(old);
      return ok;
    };
    t0 = Clock::now();
    bool located = build_seam_mesh("");
    out["seam_mesh"] = since(t0);
    if (!located) {
      if (seams_file.empty() && seams_obj.empty())
        throw std::runtime_error("CGAL locate_cones: invalid cone placement (overlapping seam paths)");
      seam_pairs.clear();
      std::vector<std::pair<long, long>> edges;
      if (!seams_file.empty()) {
        std::ifstream in(seams_file);
        if (!in) throw std::runtime_error("cannot read " + seams_file);
        long u, v;
        while (in >> u >> v) edges.emplace_back(u, v);
      } else {
        edges = seams_of_orbifold_output(seams_obj, seams_csv);
      }
      for (const auto& [u, v] : edges) {
        if (u < 0 || v < 0 || u >= tm.num_vertices() || v >= tm.num_vertices()) throw std::runtime_error("bad seam edge");
        seam_pairs.emplace_back(SM_vertex_descriptor(static_cast<SM_vertex_descriptor::size_type>(u)),
                                SM_vertex_descriptor(static_cast<SM_vertex_descriptor::size_type>(v)));
      }
      out["seam_source"] = "orbifold cut (CGAL's shortest paths overlap)";
      t0 = Clock::now();
      located = build_seam_mesh("_orb");
      out["seam_mesh"] = since(t0);
      if (!located) throw std::runtime_error("CGAL locate_cones: invalid cone placement, also on orbifold's cut");
    }
    boost::associative_property_map<Indices> vimap(indices);
    UV_pmap uvmap = sm.add_property_map<SM_halfedge_descriptor, Point_2>("h:uv").first;
    out["seam_edges"] = static_cast<long>(mesh->number_of_seam_edges());
    out["seam_mesh_vertices"] = counter;

    // Parameterize: assembly (triplets) + linear solve.
    t0 = Clock::now();
    typedef SMP::Orbifold_Tutte_parameterizer_3<Mesh, Timed_solver_traits> Parameterizer;
    Parameterizer parameterizer(otype, weights == "cotan" ? SMP::Cotangent : SMP::Mean_value);
    const SMP::Error_code err = parameterizer.parameterize(*mesh, halfedge_descriptor(), cmap, uvmap, vimap);
    const double t_param = since(t0);
    if (err != SMP::OK) throw std::runtime_error(std::string("CGAL parameterize failed: ") + SMP::get_error_message(err));
    const double t_linear = g_solve.finalize + g_solve.analyze + g_solve.factorize + g_solve.solve;
    out["parameterize"] = t_param;
    out["assemble"] = t_param - t_linear;
    out["finalize"] = g_solve.finalize;
    out["lu_analyze"] = g_solve.analyze;
    out["lu_factorize"] = g_solve.factorize;
    out["lu_solve"] = g_solve.solve;
    out["solve"] = t_linear;
    out["system_size"] = g_solve.n;
    out["system_nnz"] = g_solve.nnz;

    // Read the UVs back and count inverted faces (sanity check of the result).
    t0 = Clock::now();
    long flipped = 0, nonfinite = 0;
    double area = 0;
    const Mesh& sm_seam = *mesh;
    for (face_descriptor fd : faces(sm_seam)) {
      const halfedge_descriptor h = halfedge(fd, sm_seam);
      const Point_2 a = get(uvmap, target(h, sm_seam)), b = get(uvmap, target(next(h, sm_seam), sm_seam)),
                    c = get(uvmap, target(next(next(h, sm_seam), sm_seam), sm_seam));
      const double ar = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
      if (!std::isfinite(ar)) ++nonfinite;
      area += ar;
      if (ar < 0) ++flipped;
    }
    out["uv_out"] = since(t0);
    // Orientation of the whole map is a convention; count the minority sign as flipped.
    const long nfaces = static_cast<long>(num_faces(*mesh));
    out["flipped_faces"] = area >= 0 ? flipped : nfaces - flipped;
    out["nonfinite_faces"] = nonfinite;
    out["total"] = out["convert"].get<double>() + out["seams"].get<double>() + out["seam_mesh"].get<double>() +
                   t_param + out["uv_out"].get<double>();
    if (!obj_file.empty()) {
      // The seam mesh with UVs as an OBJ: what a CGAL user writes after parameterize() (%.17g round-trips).
      t0 = Clock::now();
      std::FILE* f = std::fopen(obj_file.c_str(), "w");
      if (!f) throw std::runtime_error("cannot write " + obj_file);
      std::vector<char> buf(1 << 20);
      std::setvbuf(f, buf.data(), _IOFBF, buf.size());
      std::vector<vertex_descriptor> by_index(static_cast<size_t>(counter));
      for (vertex_descriptor vd : vertices(sm_seam)) by_index[static_cast<size_t>(indices.at(vd))] = vd;
      const auto points = get(CGAL::vertex_point, sm_seam);
      for (vertex_descriptor vd : by_index) {
        const Point_3& p = get(points, vd);
        std::fprintf(f, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      }
      for (vertex_descriptor vd : by_index) {
        const Point_2 q = get(uvmap, vd);
        std::fprintf(f, "vt %.17g %.17g\n", q.x(), q.y());
      }
      for (face_descriptor fd : faces(sm_seam)) {
        const halfedge_descriptor h = halfedge(fd, sm_seam);
        const int a = indices.at(target(h, sm_seam)) + 1, b = indices.at(target(next(h, sm_seam), sm_seam)) + 1,
                  c = indices.at(target(next(next(h, sm_seam), sm_seam), sm_seam)) + 1;
        std::fprintf(f, "f %d/%d %d/%d %d/%d\n", a, a, b, b, c, c);
      }
      const bool ok = std::fflush(f) == 0 && !std::ferror(f);
      if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error writing " + obj_file);
      out["write_obj"] = since(t0);
      out["obj_file"] = obj_file;
    }
    out["peak_rss_kb"] = orb::process_status_kb("VmHWM");
  } catch (const std::exception& e) {
    out["error"] = e.what();
  }
  const std::string s = out.dump(2) + "\n";
  if (out_file.empty()) std::fputs(s.c_str(), stdout);
  else {
    std::ofstream f(out_file);
    f << s;
    if (!f) { std::fprintf(stderr, "orbifold_cgal_peer: cannot write %s\n", out_file.c_str()); return 1; }
  }
  return out.contains("error") ? 1 : 0;
}
