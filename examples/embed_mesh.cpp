// The C++ API in one program (the README's "C++ API" section quotes the block between the
// markers): embed a mesh onto a wallpaper orbifold and report the result.
// usage: embed_mesh [MESH [GROUP]]   (no MESH: a generated bumpy sphere; GROUP defaults to 442)
#include <exception>
#include <iostream>

#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

int main(int argc, char** argv) {
  try {
    // [readme]
    orb::TriMesh mesh = argc > 1 ? orb::read_mesh(argv[1]) : orb::make_bumpy_blob(4, 0.3);
    const orb::WallpaperGroup& g = orb::find_group(argc > 2 ? argv[2] : "442");
    // Marks: vertex ids in Conway-symbol order (442: the two order-4 cones, then the order-2 cone).
    const std::vector<int> marks = orb::suggest_marks(mesh, g);
    orb::EmbedOptions opt;  // defaults: cotan weights, solver auto, shape fix on
    opt.weights = orb::WeightType::MeanValue;  // positive weights: a guaranteed bijection
    const orb::EmbedResult r = orb::embed(mesh, g, marks, opt);
    // r.uv (#cut-vertices x 2; corner (f,k) has r.uv.row(r.cut.cut.F(f,k))), r.status, r.message,
    // r.flipped_faces, r.distortion (per face), r.distortion_mean, r.cut.seams ...
    std::cout << g.conway << ": " << to_string(r.status) << ", " << r.uv.rows() << " UVs, "
              << r.flipped_faces << " flipped faces, mean conformal distortion " << r.distortion_mean << "\n";

    orb::OrbifoldSolver solver(mesh, g, marks, opt);  // factors once; solve() and
    const orb::EmbedResult again = solver.solve();     // solve_with_shape(D) re-use the factor
    // [readme end]
    if ((again.uv - r.uv).cwiseAbs().maxCoeff() > 1e-9) {
      std::cerr << "embed_mesh: the solver object and orb::embed disagree\n";
      return 1;
    }
    return r.usable() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "embed_mesh: " << e.what() << "\n";
    return 2;
  }
}
