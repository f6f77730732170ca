// The tile picture of an embedding (embedding_picture.h), as orbifold embed and draw_tile draw it:
// every mark sits on a tile vertex of its role with its role's label and its sphere's colour,
// the faces and values are the result's, the tiling has the group's images and no marks.
#include <gtest/gtest.h>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/embedding_picture.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/mark_label.h"

using namespace orb;

TEST(EmbeddingPicture, MarksSitOnTheirTileVerticesInTheirSpheresColours) {
  for (const char* name : {"442", "632", "*442"}) {
    const WallpaperGroup& g = find_group(name);
    const TriMesh mesh = g.topology == SurfaceType::Disk ? make_disk(6) : make_bumpy_blob(2, 0.3);
    EmbedOptions eo;
    const EmbedResult r = embed(mesh, g, suggest_marks(mesh, g), eo);
    ASSERT_TRUE(r.usable()) << name << ": " << r.message;
    const EmbeddingPicture ep = embedding_picture(r, g, eo, false, 640, 2.5);
    const Picture& pic = ep.picture;
    EXPECT_EQ(pic.uv, &r.uv);
    EXPECT_EQ(pic.F, &r.cut.cut.F);
    EXPECT_EQ(pic.face_value, r.distortion);
    EXPECT_EQ(pic.tile.size(), r.tile.vertices.size());
    EXPECT_TRUE(pic.elements.empty());
    EXPECT_EQ(ep.options.width, 640);
    EXPECT_EQ(ep.options.distortion_cap, 2.5);
    EXPECT_NE(ep.options.title.find(g.conway + " (" + g.iuc + "), cotan weights"), std::string::npos) << ep.options.title;
    ASSERT_EQ(pic.mark_colours.size(), pic.marks.size());
    // One mark per cut copy of each cone and corner vertex.
    size_t expected = 0;
    for (const auto& [role, v] : r.cut.role_vertex) {
      const RoleKind k = g.role(role).kind;
      if (k != RoleKind::Cone && k != RoleKind::Corner) continue;
      for (int c = 0; c < r.cut.cut.num_vertices(); ++c) expected += r.cut.cut.orig[c] == v;
    }
    EXPECT_EQ(pic.marks.size(), expected) << name;
    EXPECT_GT(pic.marks.size(), 0u);
    for (size_t m = 0; m < pic.marks.size(); ++m) {
      // The tile vertex it sits on has a role with this label, and the mark's colour is the
      // colour of that role's sphere in render.png (its index among the user's marks).
      bool on_vertex = false;
      for (const TileVertex& tv : r.tile.vertices) {
        if ((tv.pos - pic.marks[m].first).norm() > 1e-7) continue;
        if (mark_label(g.role(tv.role)) != pic.marks[m].second) continue;
        on_vertex = true;
        int k = mark_colour_count() - 1;
        for (size_t i = 0; i < r.cut.mark_roles.size(); ++i)
          if (r.cut.mark_roles[i] == tv.role) k = static_cast<int>(i);
        const Rgb want = mark_colour(k), got = pic.mark_colours[m];
        EXPECT_TRUE(want.r == got.r && want.g == got.g && want.b == got.b) << name << " mark " << m;
      }
      EXPECT_TRUE(on_vertex) << name << " mark " << m << " (" << pic.marks[m].second << ") is on no tile vertex of its role";
    }
    const EmbeddingPicture tiling = embedding_picture(r, g, eo, true);
    EXPECT_TRUE(tiling.picture.marks.empty());
    EXPECT_GT(tiling.picture.elements.size(), 4u);
    EXPECT_EQ(tiling.picture.seams.size(), pic.seams.size());
    EXPECT_NE(tiling.options.title.find(std::to_string(tiling.picture.elements.size()) + " images"), std::string::npos);
  }
}

TEST(EmbeddingPicture, AResultWhoseUvsDoNotMatchItsCutIsAnInputError) {
  const WallpaperGroup& g = find_group("442");
  const TriMesh mesh = make_bumpy_blob(2, 0.3);
  EmbedResult r = embed(mesh, g, suggest_marks(mesh, g), EmbedOptions{});
  r.uv.conservativeResize(r.uv.rows() - 1, 2);
  EXPECT_THROW(embedding_picture(r, g, EmbedOptions{}, false), InputError);
}
