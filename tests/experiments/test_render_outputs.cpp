// The 3D renders among an embedding's outputs (render.png, render_uv.png within the face budget)
// and the tile's cone angles in summary.json.
#include <gtest/gtest.h>
#include <cairo.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/outputs.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
int png_width(const fs::path& p) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(p.string().c_str());
  const int w = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS ? cairo_image_surface_get_width(s) : -1;
  cairo_surface_destroy(s);
  return w;
}
}  // namespace

TEST(RenderOutputs, RendersWithinTheFaceBudgetElseSaysWhy) {
  const TriMesh m = make_bumpy_blob(2, 0.3);
  const WallpaperGroup& g = find_group("442");
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{});
  for (int budget : {m.num_faces() - 1, m.num_faces()}) {
    const test::TempDir d("orb_render_out", false);
    OutputOptions oo;
    oo.svg = oo.obj = false;
    oo.image_width = 160;
    oo.render_face_budget = budget;
    write_embedding_outputs(d.path().string(), m, g, r, EmbedOptions{}, oo);
    const json s = json::parse(std::ifstream(d.path() / "summary.json"));
    const bool within = budget >= m.num_faces();
    for (const char* f : {"render.png", "render_uv.png"}) {
      EXPECT_EQ(fs::exists(d.path() / f), within) << f << " budget " << budget;
      EXPECT_EQ(s["outputs"]["skipped"].contains(f), !within) << s["outputs"].dump();
      if (within) {
        EXPECT_EQ(png_width(d.path() / f), 160);
        EXPECT_NE(std::find(s["outputs"]["written"].begin(), s["outputs"]["written"].end(), f), s["outputs"]["written"].end());
      } else {
        EXPECT_NE(s["outputs"]["skipped"][f].get<std::string>().find("render_face_budget"), std::string::npos);
      }
    }
  }
  // Off, or with PNGs off: no render.
  const test::TempDir d("orb_render_off", false);
  OutputOptions oo;
  oo.svg = oo.obj = false;
  oo.png = false;
  write_embedding_outputs(d.path().string(), m, g, r, EmbedOptions{}, oo);
  EXPECT_FALSE(fs::exists(d.path() / "render.png"));
}

TEST(RenderOutputs, SummaryGivesTheTileAngleAtEveryCone) {
  const TriMesh m = make_icosphere(2);
  for (const char* name : {"442", "333", "632", "2222"}) {
    const WallpaperGroup& g = find_group(name);
    const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{});
    const test::TempDir d("orb_angles", false);
    OutputOptions oo;
    oo.png = oo.svg = oo.obj = false;
    write_embedding_outputs(d.path().string(), m, g, r, EmbedOptions{}, oo);
    const json s = json::parse(std::ifstream(d.path() / "summary.json"));
    const json& a = s.at("tile_angles_deg");
    int cones = 0;
    for (const Role& role : g.roles) {
      if (role.kind != RoleKind::Cone) continue;
      ++cones;
      ASSERT_TRUE(a.contains(role.name)) << name << " " << a.dump();
      EXPECT_NEAR(a[role.name].get<double>(), 360.0 / role.order, 1e-9) << name << " " << role.name;
    }
    EXPECT_EQ(cones, static_cast<int>(g.marks().size())) << name;
  }
}
