#include "component_library.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <iomanip>
#include <sstream>
#include <system_error>

#include <glm/vector_relational.hpp>

#include "tools/mesh_blob.hpp"

namespace app {

namespace {

// 2 added collage_elements (issue 16's cache of collage pre-processing).
constexpr int kSchemaVersion = 2;

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS source_models (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL,
  source      TEXT NOT NULL,
  attribution TEXT NOT NULL DEFAULT '',
  mesh        BLOB NOT NULL,
  added_at    TEXT NOT NULL DEFAULT (datetime('now'))
);
CREATE TABLE IF NOT EXISTS components (
  id              INTEGER PRIMARY KEY,
  model_id        INTEGER NOT NULL REFERENCES source_models(id) ON DELETE CASCADE,
  name            TEXT NOT NULL,
  label           TEXT NOT NULL CHECK (label IN ('top', 'central', 'bottom', 'side')),
  suggested_label TEXT NOT NULL,
  placement       TEXT NOT NULL,
  vertex_count    INTEGER NOT NULL,
  face_count      INTEGER NOT NULL,
  triangle_count  INTEGER NOT NULL,
  normal_count    INTEGER NOT NULL,
  region_count    INTEGER NOT NULL,
  mesh            BLOB NOT NULL,
  mesh_hash       TEXT NOT NULL,
  metadata        TEXT NOT NULL,
  thumbnail       BLOB
);
CREATE INDEX IF NOT EXISTS components_by_label ON components(label);
CREATE INDEX IF NOT EXISTS components_by_model ON components(model_id);
CREATE TABLE IF NOT EXISTS textures (
  id       INTEGER PRIMARY KEY,
  model_id INTEGER NOT NULL REFERENCES source_models(id) ON DELETE CASCADE,
  name     TEXT NOT NULL,
  data     BLOB NOT NULL
);
)sql";

// Version 2: the collage pre-processing of each component, keyed by its mesh
// hash (not its id, so a component added twice shares one row), with the
// encoding version and the options it was computed with.
const char* kSchemaV2 = R"sql(
CREATE TABLE IF NOT EXISTS collage_elements (
  mesh_hash TEXT PRIMARY KEY,
  version   INTEGER NOT NULL,
  options   TEXT NOT NULL,
  data      BLOB NOT NULL
);
)sql";

const char* kSummaryColumns =
    "c.id, c.model_id, m.name, c.name, c.label, c.suggested_label, c.vertex_count, c.face_count, "
    "c.triangle_count, c.normal_count, c.region_count, c.mesh_hash, c.thumbnail IS NOT NULL, "
    "CASE WHEN json_valid(c.placement) THEN json_extract(c.placement, '$.bbox.min') END, "
    "CASE WHEN json_valid(c.placement) THEN json_extract(c.placement, '$.bbox.max') END, "
    "CASE WHEN json_valid(c.placement) THEN json_type(c.placement, '$.units') IS NOT NULL ELSE 0 END";

// A box corner as the placement stores it ("[x,y,z]"), or nothing if it is not one.
std::optional<tools::Vec3> parse_corner(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  tools::Vec3 p;
  for (int i = 0; i < 3; ++i) {
    if (!j[std::size_t(i)].is_number()) return std::nullopt;
    p[i] = j[std::size_t(i)].get<double>();
  }
  return p;
}

ComponentSummary read_summary(const Statement& s) {
  ComponentSummary c;
  c.id = s.column_int(0);
  c.model_id = s.column_int(1);
  c.model_name = s.column_text(2);
  c.name = s.column_text(3);
  c.label = s.column_text(4);
  c.suggested_label = s.column_text(5);
  c.vertices = s.column_int(6);
  c.faces = s.column_int(7);
  c.triangles = s.column_int(8);
  c.normals = s.column_int(9);
  c.regions = s.column_int(10);
  c.mesh_hash = s.column_text(11);
  c.has_thumbnail = s.column_int(12) != 0;
  const auto lo = parse_corner(s.column_text(13)), hi = parse_corner(s.column_text(14));
  if (lo && hi && glm::all(glm::lessThanEqual(*lo, *hi))) c.size = *hi - *lo;
  c.size_in_metres = s.column_int(15) != 0;
  return c;
}

[[noreturn]] void no_component(std::int64_t id) {
  throw std::out_of_range("no component with id " + std::to_string(id) + " in the library");
}

std::filesystem::path checked_library_path(const std::filesystem::path& path) {
  // SQLite takes "" for a temporary database that vanishes on close.
  if (path.empty()) throw DatabaseError("no library file given (the path is empty)");
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  return path;
}

// "ARCL" in SQLite's application_id header field: what marks a file as ours.
constexpr std::int64_t kApplicationId = 0x4152434C;

std::int64_t pragma_int(Database& db, const char* name) {
  auto s = db.prepare(std::string("PRAGMA ") + name);
  s.step();
  return s.column_int(0);
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void check_label(const std::string& label) {
  const auto& all = component_labels();
  if (std::find(all.begin(), all.end(), label) == all.end())
    throw std::invalid_argument("'" + label + "' is not a component label (use top, central, bottom or side)");
}

ComponentLibrary::ComponentLibrary(const std::filesystem::path& path) : db_(checked_library_path(path), true) {
  // Everything is checked before anything is written: a file that is not
  // ours is refused untouched.
  const std::int64_t app_id = pragma_int(db_, "application_id");
  const std::int64_t v = pragma_int(db_, "user_version");
  std::vector<std::string> tables, triggers;
  {
    auto s = db_.prepare("SELECT type, name FROM sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY name");
    while (s.step()) {
      const std::string type = s.column_text(0), name = s.column_text(1);
      if (type == "table") tables.push_back(name);
      if (type == "trigger" || type == "view") triggers.push_back(name);
    }
  }
  // A library never holds triggers or views: SQL stored in a file someone
  // sent could delete or rewrite components on the next add.
  if (!triggers.empty())
    throw DatabaseError(path.string() + ": holds SQL triggers or views (" + join(triggers) +
                        "), which an archcollage library never has; not opened (the file may have been tampered with)");
  const bool ours = app_id == kApplicationId;
  const bool empty_file = app_id == 0 && tables.empty() && v == 0;
  // Libraries written before the application id was set: our tables and nothing else.
  const bool legacy_ours = app_id == 0 && v == 1 && tables == std::vector<std::string>{"components", "source_models", "textures"};
  if (!ours && !empty_file && !legacy_ours)
    throw DatabaseError(path.string() + ": is not an archcollage library (another program's SQLite file: application id " +
                        std::to_string(app_id) + ", tables " + (tables.empty() ? std::string("none") : join(tables)) +
                        "); not changed");
  if (v < 0 || v > kSchemaVersion || (ours && v == 0))
    throw DatabaseError(path.string() + ": the library has schema version " + std::to_string(v) +
                        (v > kSchemaVersion ? ", written by a newer archcollage" : ", which no archcollage writes") +
                        " (this build knows " + std::to_string(kSchemaVersion) + ")");
  if (v < kSchemaVersion || !ours) {
    Transaction t(db_);
    db_.exec(kSchema);
    db_.exec(kSchemaV2);
    db_.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
    db_.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    t.commit();
  }
}

std::int64_t ComponentLibrary::add(const NewSourceModel& model) {
  for (const NewComponent& c : model.components) {
    check_label(c.label);
    check_label(c.suggested_label);
  }
  Transaction t(db_);
  db_.prepare("INSERT INTO source_models(name, source, attribution, mesh) VALUES (?, ?, ?, ?)")
      .bind(1, model.name)
      .bind(2, model.source)
      .bind(3, model.attribution)
      .bind(4, tools::encode_mesh_blob(model.mesh))
      .run();
  const std::int64_t model_id = db_.last_insert_id();

  auto insert = db_.prepare(
      "INSERT INTO components(model_id, name, label, suggested_label, placement, vertex_count, face_count, "
      "triangle_count, normal_count, region_count, mesh, mesh_hash, metadata, thumbnail) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const NewComponent& c : model.components) {
    const auto blob = tools::encode_mesh_blob(c.mesh);
    const auto count = [&](const char* key) -> std::int64_t {
      return c.metadata.contains(key) ? c.metadata[key].size() : 0;
    };
    insert.bind(1, model_id)
        .bind(2, c.name)
        .bind(3, c.label)
        .bind(4, c.suggested_label)
        .bind(5, c.placement.dump())
        .bind(6, std::int64_t(c.mesh.vertex_count()))
        .bind(7, std::int64_t(c.mesh.face_count()))
        .bind(8, std::int64_t(c.mesh.triangle_count()))
        .bind(9, count("normals"))
        .bind(10, count("regions"))
        .bind(11, blob)
        .bind(12, tools::content_hash(blob))
        .bind(13, c.metadata.dump());
    if (c.thumbnail_png.empty())
      insert.bind_null(14);
    else
      insert.bind(14, c.thumbnail_png);
    insert.run();
    insert.reset();
  }
  auto texture = db_.prepare("INSERT INTO textures(model_id, name, data) VALUES (?, ?, ?)");
  for (const NewTexture& tex : model.textures) {
    texture.bind(1, model_id).bind(2, tex.name).bind(3, tex.data).run();
    texture.reset();
  }
  t.commit();
  return model_id;
}

std::vector<ComponentSummary> ComponentLibrary::list(const std::optional<std::string>& label) {
  if (label) check_label(*label);
  auto s = db_.prepare(std::string("SELECT ") + kSummaryColumns +
                       " FROM components c JOIN source_models m ON m.id = c.model_id" +
                       (label ? " WHERE c.label = ?" : "") + " ORDER BY c.id");
  if (label) s.bind(1, *label);
  std::vector<ComponentSummary> out;
  while (s.step()) out.push_back(read_summary(s));
  return out;
}

std::vector<ModelSummary> ComponentLibrary::models() {
  auto s = db_.prepare(
      "SELECT m.id, m.name, m.source, m.attribution, (SELECT count(*) FROM components c WHERE c.model_id = m.id) "
      "FROM source_models m ORDER BY m.id");
  std::vector<ModelSummary> out;
  while (s.step()) out.push_back({s.column_int(0), s.column_text(1), s.column_text(2), s.column_text(3), s.column_int(4)});
  return out;
}

ComponentSummary ComponentLibrary::summary(std::int64_t id) {
  auto s = db_.prepare(std::string("SELECT ") + kSummaryColumns +
                       " FROM components c JOIN source_models m ON m.id = c.model_id WHERE c.id = ?");
  s.bind(1, id);
  if (!s.step()) no_component(id);
  return read_summary(s);
}

bool ComponentLibrary::same_source_model(std::int64_t a, std::int64_t b) {
  auto s = db_.prepare("SELECT COUNT(DISTINCT model_id), COUNT(*) FROM components WHERE id IN (?, ?)");
  s.bind(1, a);
  s.bind(2, b);
  if (!s.step()) return false;
  return s.column_int(0) == 1 && s.column_int(1) == (a == b ? 1 : 2);
}

tools::PolygonMesh ComponentLibrary::mesh(std::int64_t id) {
  auto s = db_.prepare("SELECT mesh, mesh_hash FROM components WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) no_component(id);
  const std::vector<std::uint8_t> blob = s.column_blob(0);
  if (!tools::matches_content_hash(blob, s.column_text(1)))
    throw DatabaseError(path().string() + ": component " + std::to_string(id) +
                        ": its mesh does not match its stored hash (the library is damaged)");
  try {
    return tools::decode_mesh_blob(blob);
  } catch (const tools::MeshBlobError& e) {
    throw DatabaseError(path().string() + ": component " + std::to_string(id) + ": " + e.what());
  }
}

nlohmann::json ComponentLibrary::placement(std::int64_t id) {
  auto s = db_.prepare("SELECT placement FROM components WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) no_component(id);
  auto j = nlohmann::json::parse(s.column_text(0), nullptr, false);
  if (j.is_discarded())
    throw DatabaseError(path().string() + ": component " + std::to_string(id) +
                        ": its placement is not valid JSON (the library is damaged; remove the component with "
                        "'library remove " + std::to_string(id) + "' or add its model again)");
  return j;
}

nlohmann::json ComponentLibrary::metadata(std::int64_t id) {
  auto s = db_.prepare("SELECT metadata FROM components WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) no_component(id);
  auto j = nlohmann::json::parse(s.column_text(0), nullptr, false);
  if (j.is_discarded())
    throw DatabaseError(path().string() + ": component " + std::to_string(id) +
                        ": its metadata is not valid JSON (the library is damaged; remove the component with "
                        "'library remove " + std::to_string(id) + "' or add its model again)");
  return j;
}

std::vector<std::uint8_t> ComponentLibrary::thumbnail(std::int64_t id) {
  auto s = db_.prepare("SELECT thumbnail FROM components WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) no_component(id);
  return s.column_blob(0);
}

tools::PolygonMesh ComponentLibrary::source_mesh(std::int64_t model_id) {
  auto s = db_.prepare("SELECT mesh FROM source_models WHERE id = ?");
  s.bind(1, model_id);
  if (!s.step()) throw std::out_of_range("no source model with id " + std::to_string(model_id) + " in the library");
  try {
    return tools::decode_mesh_blob(s.column_blob(0));
  } catch (const tools::MeshBlobError& e) {
    throw DatabaseError(path().string() + ": source model " + std::to_string(model_id) + ": " + e.what());
  }
}

std::vector<tools::EmbeddedTexture> ComponentLibrary::textures(std::int64_t model_id) {
  auto s = db_.prepare("SELECT name, data FROM textures WHERE model_id = ? ORDER BY id");
  s.bind(1, model_id);
  std::vector<tools::EmbeddedTexture> out;
  while (s.step()) {
    tools::EmbeddedTexture& t = out.emplace_back();
    t.name = s.column_text(0);
    t.bytes = s.column_blob(1);
    t.format_hint = std::filesystem::path(t.name).extension().string();
    if (!t.format_hint.empty()) t.format_hint.erase(0, 1);
  }
  return out;
}

std::optional<tools::CollageElement> ComponentLibrary::cached_collage_element(const std::string& mesh_hash,
                                                                             const tools::PreprocessOptions& options,
                                                                             std::string* damage) {
  auto s = db_.prepare(
      "SELECT data FROM collage_elements WHERE mesh_hash = ? AND version = ? AND options = ? "
      "AND EXISTS (SELECT 1 FROM components WHERE mesh_hash = collage_elements.mesh_hash)");
  s.bind(1, mesh_hash).bind(2, std::int64_t(tools::kCollageElementVersion)).bind(3, collage_options_text(options));
  if (!s.step()) return std::nullopt;
  try {
    tools::CollageElement e = tools::decode_collage_element(s.column_blob(0));
    // The options column is what was asked for; the bytes must agree with it.
    if (collage_options_text(e.options) != collage_options_text(options))
      throw tools::CollageError("its bytes were computed with other options than its row states");
    return e;
  } catch (const tools::CollageError& e) {
    if (damage) *damage = e.what();
    return std::nullopt;
  }
}

void ComponentLibrary::store_collage_element(const std::string& mesh_hash, const tools::CollageElement& element) {
  Transaction t(db_);
  db_.prepare("INSERT OR REPLACE INTO collage_elements(mesh_hash, version, options, data) VALUES (?, ?, ?, ?)")
      .bind(1, mesh_hash)
      .bind(2, std::int64_t(tools::kCollageElementVersion))
      .bind(3, collage_options_text(element.options))
      .bind(4, tools::encode_collage_element(element))
      .run();
  db_.exec("DELETE FROM collage_elements WHERE mesh_hash NOT IN (SELECT mesh_hash FROM components)");
  t.commit();
}

std::string collage_options_text(const tools::PreprocessOptions& o) {
  // nlohmann writes doubles so that they read back exactly, and keeps keys sorted.
  return nlohmann::json{{"samples", o.samples},
                        {"patch_centres", o.patch_centres},
                        {"patch_radii", o.patch_radii},
                        {"min_patch_points", o.min_patch_points},
                        {"score_samples", o.score_samples},
                        {"grid_resolution", o.grid_resolution},
                        {"seed", o.seed},
                        {"min_skewness", o.tolerances.min_skewness},
                        {"min_anisotropy", o.tolerances.min_anisotropy}}
      .dump();
}

void ComponentLibrary::set_label(std::int64_t id, const std::string& label) {
  check_label(label);
  Transaction t(db_);
  db_.prepare("UPDATE components SET label = ? WHERE id = ?").bind(1, label).bind(2, id).run();
  if (db_.changes() == 0) no_component(id);
  t.commit();
}

void ComponentLibrary::remove_component(std::int64_t id) {
  Transaction t(db_);
  db_.prepare("DELETE FROM components WHERE id = ?").bind(1, id).run();
  if (db_.changes() == 0) no_component(id);
  t.commit();
}

void ComponentLibrary::remove_model(std::int64_t model_id) {
  Transaction t(db_);
  db_.prepare("DELETE FROM source_models WHERE id = ?").bind(1, model_id).run();
  if (db_.changes() == 0) throw std::out_of_range("no source model with id " + std::to_string(model_id));
  t.commit();
}

std::filesystem::path default_library_path() {
  if (const char* p = std::getenv("ARCHCOLLAGE_LIBRARY"); p && *p) return p;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x)
    return std::filesystem::path(x) / "archcollage" / "library.sqlite";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".local" / "share" / "archcollage" / "library.sqlite";
  return "archcollage-library.sqlite";
}

std::filesystem::path builtin_library_path() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const auto& candidate : {exe.parent_path() / "builtin-library.sqlite",
                                exe.parent_path() / ".." / "share" / "archcollage" / "builtin-library.sqlite"})
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  return {};
}

ComponentLibrary open_library(const std::optional<std::filesystem::path>& path) {
  if (path) return ComponentLibrary(*path);
  const auto target = default_library_path();
  std::error_code ec;
  if (!std::filesystem::exists(target, ec)) {
    if (const auto builtin = builtin_library_path(); !builtin.empty()) {
      // Copy to a temporary name and rename, so a half-copied file never
      // poses as the user's library.
      std::filesystem::create_directories(target.parent_path(), ec);
      const auto tmp = target.string() + ".tmp" + std::to_string(::getpid());
      if (std::filesystem::copy_file(builtin, tmp, std::filesystem::copy_options::overwrite_existing, ec))
        std::filesystem::rename(tmp, target, ec);
      if (ec) std::filesystem::remove(tmp, ec);
    }
  }
  return ComponentLibrary(target);
}

std::string size_text(const tools::Vec3& size, bool metres) {
  std::ostringstream out;
  for (int i = 0; i < 3; ++i) {
    const double v = size[i];
    if (i) out << " x ";
    if (v >= 100.0) out << std::fixed << std::setprecision(0) << v;
    else if (v >= 1.0) out << std::fixed << std::setprecision(1) << v;
    else out << std::defaultfloat << std::setprecision(2) << v;
  }
  out << (metres ? " m" : " file units");
  return out.str();
}

std::string size_text(const ComponentSummary& c) { return c.size ? size_text(*c.size, c.size_in_metres) : std::string(); }

}  // namespace app
