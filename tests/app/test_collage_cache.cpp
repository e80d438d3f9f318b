// The library's cache of collage pre-processing (schema version 2): rows
// keyed by mesh hash, invalid for other options or a mesh no component has,
// a damaged row recomputed, and version 1 libraries migrated keeping their parts.
#include <gtest/gtest.h>

#include "collage_cache.hpp"
#include "component_library.hpp"
#include "test_support.hpp"

using app::ComponentLibrary;

namespace {

// Small options: these tests also run under the sanitizers.
tools::PreprocessOptions small_options() {
  tools::PreprocessOptions o;
  o.samples = 600;
  o.patch_centres = 20;
  o.patch_radii = {0.1, 0.2};
  o.score_samples = 64;
  o.grid_resolution = 10;
  return o;
}

tools::PolygonMesh box(double w, double h, double d) {
  tools::PolygonMesh m;
  for (int i = 0; i < 8; ++i) m.add_vertex({w * (i & 1), h * ((i >> 1) & 1), d * ((i >> 2) & 1)});
  for (const auto& q : {std::array<tools::PolygonMesh::Index, 4>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3},
                        {0, 4, 6, 2}, {1, 3, 7, 5}})
    m.add_face({q[0], q[1], q[2], q[3]});
  return m;
}

app::NewSourceModel model_of(const std::string& name, std::vector<tools::PolygonMesh> parts) {
  app::NewSourceModel model;
  model.name = name;
  model.source = "test:" + name;
  for (auto& p : parts) {
    model.mesh.append(p);
    app::NewComponent c;
    c.name = name + "-" + std::to_string(model.components.size());
    c.label = c.suggested_label = "central";
    c.mesh = std::move(p);
    model.components.push_back(std::move(c));
  }
  return model;
}

std::int64_t count(ComponentLibrary& lib, const std::string& sql) {
  auto s = lib.database().prepare(sql);
  s.step();
  return s.column_int(0);
}

}  // namespace

TEST(CollageCache, StoredOnFirstUseThenReadBack) {
  const auto dir = testsupport::scratch_dir("collage_cache_roundtrip");
  ComponentLibrary lib(dir / "lib.sqlite");
  lib.add(model_of("m", {box(2, 3, 1), box(1, 1, 4)}));
  const auto parts = lib.list();
  ASSERT_EQ(parts.size(), 2u);
  const auto options = small_options();
  EXPECT_FALSE(lib.cached_collage_element(parts[0].mesh_hash, options));

  app::CollageCacheStats stats;
  const tools::CollageElement computed = app::collage_element_for(lib, parts[0].id, options, {}, &stats);
  EXPECT_EQ(stats.computed, 1u);
  EXPECT_EQ(stats.hits, 0u);
  EXPECT_EQ(count(lib, "SELECT count(*) FROM collage_elements WHERE mesh_hash = '" + parts[0].mesh_hash + "' AND version = " +
                           std::to_string(tools::kCollageElementVersion)),
            1);
  // The cached bytes are what preprocess_element gives now (the oracle: computed afresh).
  const tools::CollageElement again = app::collage_element_for(lib, parts[0].id, options, {}, &stats);
  EXPECT_EQ(stats.hits, 1u);
  EXPECT_EQ(tools::encode_collage_element(again),
            tools::encode_collage_element(tools::preprocess_element(lib.mesh(parts[0].id), options)));
  EXPECT_EQ(tools::encode_collage_element(again), tools::encode_collage_element(computed));

  // Other options: not this row.
  auto other = options;
  other.seed = 99;
  EXPECT_FALSE(lib.cached_collage_element(parts[0].mesh_hash, other));
  other = options;
  other.patch_radii = {0.1, 0.25};
  EXPECT_FALSE(lib.cached_collage_element(parts[0].mesh_hash, other));
  // Another version's row: not used.
  lib.database().exec("UPDATE collage_elements SET version = version + 1");
  EXPECT_FALSE(lib.cached_collage_element(parts[0].mesh_hash, options));
}

TEST(CollageCache, DamagedRowIsRecomputedAndRemovedMeshesAreNotServed) {
  const auto dir = testsupport::scratch_dir("collage_cache_damaged");
  ComponentLibrary lib(dir / "lib.sqlite");
  lib.add(model_of("m", {box(2, 3, 1), box(1, 1, 4)}));
  const auto parts = lib.list();
  const auto options = small_options();
  for (const auto& p : parts) (void)app::collage_element_for(lib, p.id, options);
  EXPECT_EQ(count(lib, "SELECT count(*) FROM collage_elements"), 2);

  lib.database()
      .prepare("UPDATE collage_elements SET data = x'41434300' WHERE mesh_hash = ?")
      .bind(1, parts[1].mesh_hash)
      .run();
  std::string damage;
  EXPECT_FALSE(lib.cached_collage_element(parts[1].mesh_hash, options, &damage));
  EXPECT_FALSE(damage.empty());
  app::CollageCacheStats stats;
  (void)app::collage_element_for(lib, parts[1].id, options, {}, &stats);
  ASSERT_EQ(stats.damaged.size(), 1u);
  EXPECT_NE(stats.damaged[0].find("component " + std::to_string(parts[1].id)), std::string::npos) << stats.damaged[0];
  EXPECT_EQ(stats.computed, 1u);
  EXPECT_TRUE(lib.cached_collage_element(parts[1].mesh_hash, options)) << "the recomputed row was not stored";

  // A removed component's row is not served, and goes.
  lib.remove_component(parts[0].id);
  EXPECT_FALSE(lib.cached_collage_element(parts[0].mesh_hash, options));
  lib.store_collage_element(parts[1].mesh_hash, tools::preprocess_element(lib.mesh(parts[1].id), options));
  EXPECT_EQ(count(lib, "SELECT count(*) FROM collage_elements"), 1);
}

TEST(CollageCache, VersionOneLibrariesAreMigratedKeepingTheirComponents) {
  const auto dir = testsupport::scratch_dir("collage_cache_migrate");
  for (const bool with_application_id : {true, false}) {
    const auto path = dir / (with_application_id ? "v1.sqlite" : "v1-legacy.sqlite");
    {
      ComponentLibrary lib(path);
      lib.add(model_of("old", {box(2, 3, 1), box(1, 1, 4), box(5, 1, 1)}));
    }
    {
      // What version 1 wrote: the same three tables without the cache (and,
      // before the application id, none).
      app::Database db(path, false);
      db.exec("DROP TABLE collage_elements");
      db.exec("PRAGMA user_version = 1");
      if (!with_application_id) db.exec("PRAGMA application_id = 0");
    }
    ComponentLibrary lib(path);
    EXPECT_EQ(count(lib, "PRAGMA user_version"), 2);
    EXPECT_EQ(count(lib, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'collage_elements'"), 1);
    const auto parts = lib.list();
    ASSERT_EQ(parts.size(), 3u);
    EXPECT_EQ(lib.mesh(parts[2].id).bounding_box().max.x, 5.0);
    (void)app::collage_element_for(lib, parts[0].id, small_options());
    EXPECT_TRUE(lib.cached_collage_element(parts[0].mesh_hash, small_options()));
  }
  // A version 2 library opens as it is.
  ComponentLibrary again(dir / "v1.sqlite");
  EXPECT_EQ(again.list().size(), 3u);
}
