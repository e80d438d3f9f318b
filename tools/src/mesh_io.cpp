#include "tools/mesh_io.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include <assimp/DefaultLogger.hpp>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/Logger.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/mat4x4.hpp>

#include "assimp_io.hpp"
#include "tools/atomic_file.hpp"
#include "tools/image_probe.hpp"
#include "tools/triangulate.hpp"

#include <unistd.h>

namespace tools {

namespace fs = std::filesystem;

MeshIoError::MeshIoError(fs::path path, const std::string& problem)
    : std::runtime_error(path.string() + ": " + problem), path_(std::move(path)), problem_(problem) {}

namespace {

using Index = PolygonMesh::Index;

// --- Assimp's log, per import ---------------------------------------------
//
// Assimp logs through one process-wide logger. Ours forwards each message to
// the report of the import running on the same thread, so concurrent imports
// on different threads keep their messages apart.

thread_local std::vector<std::string>* t_log_sink = nullptr;
constexpr std::size_t kMaxLoggedMessages = 200;

class ReportLogger final : public Assimp::Logger {
 public:
  ReportLogger() : Logger(Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream* stream, unsigned int) override {
    delete stream;  // we own attached streams and have no use for them
    return true;
  }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 protected:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* message) override { record("warn: ", message); }
  void OnError(const char* message) override { record("error: ", message); }

 private:
  static void record(const char* level, const char* message) {
    if (!t_log_sink) return;
    if (t_log_sink->size() < kMaxLoggedMessages)
      t_log_sink->push_back(level + std::string(message));
    else if (t_log_sink->size() == kMaxLoggedMessages)
      t_log_sink->push_back("(further messages suppressed)");
  }
};

void install_logger() {
  static std::once_flag once;
  std::call_once(once, [] { Assimp::DefaultLogger::set(new ReportLogger); });
}

struct LogCapture {
  explicit LogCapture(std::vector<std::string>& sink) : previous(t_log_sink) {
    install_logger();
    t_log_sink = &sink;
  }
  ~LogCapture() { t_log_sink = previous; }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  std::vector<std::string>* previous;
};

// --- input checks -----------------------------------------------------------

// Problems Assimp would report vaguely ("Unable to open file") or not at all.
void check_readable_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw MeshIoError(path, "cannot be accessed: " + ec.message());
  if (!fs::exists(status)) throw MeshIoError(path, "file does not exist");
  if (fs::is_directory(status)) throw MeshIoError(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw MeshIoError(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw MeshIoError(path, "cannot read the file size: " + ec.message());
  if (size == 0) throw MeshIoError(path, "file is empty (0 bytes)");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw MeshIoError(path, std::string("cannot be opened for reading: ") + std::strerror(errno));
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// For the formats of the programs people design buildings in, which no
// reader here opens: how to get a file that one does.
std::string export_hint(const fs::path& path) {
  struct Hint {
    const char* extension;
    const char* advice;
  };
  static constexpr Hint kHints[] = {
      {".skp", "SketchUp: File > Export > 3D Model, as COLLADA (.dae)"},
      {".rvt", "Revit: export as FBX or IFC"},
      {".rfa", "Revit: export as FBX or IFC"},
      {".3dm", "Rhino: File > Export Selected, as OBJ or FBX"},
      {".max", "3ds Max: File > Export, as FBX"},
      {".c4d", "Cinema 4D: File > Export, as FBX"},
      {".dwg", "AutoCAD: export the 3D model as FBX"},
      {".pln", "Archicad: save as IFC"},
  };
  const std::string extension = lower_extension(path);
  for (const Hint& h : kHints)
    if (extension == h.extension) return std::string("; from ") + h.advice + ", then open that";
  return "";
}

// Only what the format itself defines: a file that states no unit is left to
// choose_model_units rather than guessed here.
std::optional<double> stated_unit(const aiScene& scene, const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".gltf" || ext == ".glb") return 1.0;  // glTF 2.0, section 3.3: metres
  if (ext == ".dae") return 1.0;                    // Assimp scales COLLADA's <unit> into the root node
  if (ext == ".fbx" && scene.mMetaData) {
    // Centimetres per unit. AI_CONFIG_FBX_CONVERT_TO_M stays off, so
    // coordinates stay as the file has them.
    double scale = 0.0;
    float scale_f = 0.0f;
    if (scene.mMetaData->Get(std::string("UnitScaleFactor"), scale) && scale > 0.0) return scale / 100.0;
    if (scene.mMetaData->Get(std::string("UnitScaleFactor"), scale_f) && scale_f > 0.0f) return scale_f / 100.0;
  }
  return std::nullopt;
}

glm::dmat4 to_dmat4(const aiMatrix4x4& m) {
  // Assimp is row-major (a1..a4 is the first row), glm column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

std::string mesh_label(const aiMesh& mesh, unsigned index) {
  std::string label = "mesh " + std::to_string(index);
  if (mesh.mName.length > 0) label += " '" + std::string(mesh.mName.C_Str()) + "'";
  return label;
}

std::string format_vec(const aiVector3D& v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

// --- materials ----------------------------------------------------------------

std::string texture_reference(const aiScene& scene, const aiMaterial& mat, const fs::path& model_dir) {
  aiString file;
  if (mat.GetTexture(aiTextureType_BASE_COLOR, 0, &file) != AI_SUCCESS &&
      mat.GetTexture(aiTextureType_DIFFUSE, 0, &file) != AI_SUCCESS)
    return {};
  std::string path = file.C_Str();
  if (path.empty()) return {};
  if (path[0] == '*') return path;  // already an embedded index
  // FBX embeds textures under their original file name.
  if (auto [texture, index] = scene.GetEmbeddedTextureAndIndex(path.c_str()); texture && index >= 0)
    return embedded_texture_path(std::size_t(index));
  std::replace(path.begin(), path.end(), '\\', '/');  // Windows-authored files
  fs::path resolved(path);
  if (resolved.is_relative()) resolved = model_dir / resolved;
  return resolved.lexically_normal().string();
}

// Texture files become embedded textures here, the one place a model's
// texture files are read: only from inside the model's folder, only regular
// files within the size limit, only images. Nothing downstream reads a
// texture path as a file again.
// The pixels of a model's textures, added up in the order they are read;
// a texture that would take the sum past the limit is refused.
struct PixelBudget {
  std::uint64_t limit, used = 0;
  void spend(std::uint64_t width, std::uint64_t height) {
    const std::uint64_t pixels = width * height;
    if (pixels > limit - used)
      throw ImageError("is " + std::to_string(width) + " x " + std::to_string(height) + " pixels, past the " +
                       std::to_string(limit >> 20) + " Mpx a model's textures may have in all (" +
                       std::to_string(used) + " pixels used by the textures before it)");
    used += pixels;
  }
};

void embed_texture_files(std::vector<Material>& materials, std::vector<EmbeddedTexture>& textures,
                         const fs::path& model_dir, std::uint64_t max_total_pixels, ImportReport& report) {
  const ImageLimits limits;
  PixelBudget budget{max_total_pixels};
  std::vector<bool> refused(textures.size(), false);
  for (std::size_t t = 0; t < textures.size(); ++t) {
    const EmbeddedTexture& tex = textures[t];
    try {
      if (tex.compressed()) {
        const ImageProbe probe = probe_image(tex.bytes, limits);
        budget.spend(probe.width, probe.height);
      } else if (tex.width > limits.max_side || tex.height > limits.max_side ||
                 std::uint64_t(tex.width) * tex.height > limits.max_pixels) {
        throw ImageError("is " + std::to_string(tex.width) + " x " + std::to_string(tex.height) +
                         " pixels, more than a texture may have");
      } else {
        budget.spend(tex.width, tex.height);
      }
    } catch (const ImageError& e) {
      refused[t] = true;
      report.refused_files.push_back("embedded texture " + std::to_string(t) +
                                     (tex.name.empty() ? "" : " '" + tex.name + "'") + ": " + e.what());
    }
  }
  std::map<std::string, std::string> embedded_as;  // file -> "*N", or "" when refused
  for (Material& m : materials) {
    if (m.texture_path.empty()) continue;
    if (const auto n = embedded_texture_index(m.texture_path)) {
      if (*n >= refused.size() || refused[*n]) m.texture_path.clear();
      continue;
    }
    auto [it, inserted] = embedded_as.try_emplace(m.texture_path);
    if (inserted) {
      try {
        EmbeddedTexture t;
        t.bytes = read_file_beneath(model_dir, m.texture_path, limits.max_file_bytes);
        const ImageProbe probe = probe_image(t.bytes, limits);
        budget.spend(probe.width, probe.height);
        t.format_hint = probe.format;
        t.name = fs::path(m.texture_path).filename().string();
        t.source_path = m.texture_path;
        it->second = embedded_texture_path(textures.size());
        textures.push_back(std::move(t));
      } catch (const FileError& e) {
        if (std::string(e.what()).ends_with("no such file"))
          report.missing_textures.push_back(m.texture_path);
        else
          report.refused_files.push_back("material '" + m.name + "': " + e.what());
      } catch (const ImageError& e) {
        report.refused_files.push_back("material '" + m.name + "': " + m.texture_path + ": " + e.what());
      }
    }
    m.texture_path = it->second;
  }
}

Material convert_material(const aiScene& scene, const aiMaterial& mat, unsigned index, const fs::path& model_dir) {
  Material out;
  aiString name;
  out.name = mat.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0 ? std::string(name.C_Str())
                                                                            : "material " + std::to_string(index);
  aiColor4D color;
  if (mat.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
    out.base_color = {color.r, color.g, color.b, color.a};
  } else if (mat.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    float opacity = 1.0f;
    mat.Get(AI_MATKEY_OPACITY, opacity);
    out.base_color = {color.r, color.g, color.b, opacity};
  }
  out.texture_path = texture_reference(scene, mat, model_dir);
  return out;
}

EmbeddedTexture convert_texture(const aiTexture& tex) {
  EmbeddedTexture out;
  out.name = tex.mFilename.C_Str();
  out.format_hint = std::string(tex.achFormatHint, strnlen(tex.achFormatHint, sizeof(tex.achFormatHint)));
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(tex.pcData);
  if (tex.mHeight == 0) {
    out.bytes.assign(bytes, bytes + tex.mWidth);
  } else {
    out.width = tex.mWidth;
    out.height = tex.mHeight;
    out.bytes.assign(bytes, bytes + std::size_t(tex.mWidth) * tex.mHeight * sizeof(aiTexel));
  }
  return out;
}

// --- welding --------------------------------------------------------------------

struct PositionKey {
  std::uint64_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (k.y + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2)) * 0xBF58476D1CE4E5B9ull;
    h ^= (k.z + 0x94D049BB133111EBull + (h << 6) + (h >> 2)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

std::uint64_t key_bits(double d) { return std::bit_cast<std::uint64_t>(d == 0.0 ? 0.0 : d); }  // -0 == +0

// Returns for each input position the index of its representative in `out`.
// An open-addressing table of indices into `out` (load factor <= 1/2): one
// flat allocation, no node per vertex (welding is the largest cost of an
// import outside Assimp; see docs/performance.md).
std::vector<Index> weld_exact(const std::vector<Vec3>& in, std::vector<Vec3>& out) {
  std::vector<Index> map(in.size());
  std::size_t capacity = 16;
  while (capacity < 2 * in.size()) capacity *= 2;
  constexpr Index kEmpty = ~Index(0);
  std::vector<Index> table(capacity, kEmpty);
  std::vector<PositionKey> keys;  // keys[r]: bits of out[r]
  keys.reserve(in.size());
  out.reserve(in.size());
  const PositionKeyHash hash;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    const PositionKey key{key_bits(p.x), key_bits(p.y), key_bits(p.z)};
    std::size_t slot = hash(key) & (capacity - 1);
    while (table[slot] != kEmpty && !(keys[table[slot]] == key)) slot = (slot + 1) & (capacity - 1);
    if (table[slot] == kEmpty) {
      table[slot] = static_cast<Index>(out.size());
      out.push_back(p);
      keys.push_back(key);
    }
    map[i] = table[slot];
  }
  return map;
}

// Grid of cells one tolerance wide: a vertex within the tolerance of an
// earlier representative is in the same or a neighbouring cell.
std::vector<Index> weld_tolerant(const std::vector<Vec3>& in, double tolerance, std::vector<Vec3>& out) {
  std::vector<Index> map(in.size());
  std::unordered_map<PositionKey, Index, PositionKeyHash> cell_head;  // cell -> first representative in it
  std::vector<Index> next_in_cell;
  cell_head.reserve(in.size());
  out.reserve(in.size());
  const double tol2 = tolerance * tolerance;
  auto cell_of = [&](const Vec3& p) { return glm::i64vec3(glm::floor(p / tolerance)); };
  constexpr Index kNone = ~Index(0);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    const glm::i64vec3 c = cell_of(p);
    Index found = kNone;
    for (int dx = -1; dx <= 1 && found == kNone; ++dx)
      for (int dy = -1; dy <= 1 && found == kNone; ++dy)
        for (int dz = -1; dz <= 1 && found == kNone; ++dz) {
          const PositionKey key{std::uint64_t(c.x + dx), std::uint64_t(c.y + dy), std::uint64_t(c.z + dz)};
          auto it = cell_head.find(key);
          if (it == cell_head.end()) continue;
          for (Index r = it->second; r != kNone; r = next_in_cell[r]) {
            const Vec3 d = out[r] - p;
            if (glm::dot(d, d) <= tol2) {
              found = r;
              break;
            }
          }
        }
    if (found == kNone) {
      found = static_cast<Index>(out.size());
      out.push_back(p);
      const PositionKey key{std::uint64_t(c.x), std::uint64_t(c.y), std::uint64_t(c.z)};
      auto [it, inserted] = cell_head.try_emplace(key, found);
      next_in_cell.push_back(inserted ? kNone : it->second);
      it->second = found;
    }
    map[i] = found;
  }
  return map;
}

// --- text from the file -------------------------------------------------------

// The string with every byte that does not start a well-formed UTF-8
// sequence (RFC 3629: no overlong forms, no surrogates, nothing past
// U+10FFFF) replaced by U+FFFD. Names and messages from a model end up in
// JSON (info --json, library rows), which must be UTF-8: one stray byte in
// a material name would otherwise fail whatever prints or stores it.
std::string valid_utf8(const std::string& in) {
  std::string out;
  out.reserve(in.size());
  const auto* b = reinterpret_cast<const unsigned char*>(in.data());
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = b[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c < 0x80) {
      len = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      lo = c == 0xE0 ? 0xA0 : 0x80;  // E0 80..9F would be overlong
      hi = c == 0xED ? 0x9F : 0xBF;  // ED A0..BF would be a surrogate
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      lo = c == 0xF0 ? 0x90 : 0x80;  // overlong
      hi = c == 0xF4 ? 0x8F : 0xBF;  // past U+10FFFF
    }
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k)
      ok = k == 1 ? b[i + 1] >= lo && b[i + 1] <= hi : (b[i + k] & 0xC0) == 0x80;
    if (ok) {
      out.append(in, i, len);
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

void make_text_valid_utf8(ImportedModel& model) {
  for (Material& m : model.mesh.materials()) m.name = valid_utf8(m.name);
  for (EmbeddedTexture& t : model.textures) {
    t.name = valid_utf8(t.name);
    t.format_hint = valid_utf8(t.format_hint);
  }
  for (auto* list : {&model.report.warnings, &model.report.missing_textures, &model.report.refused_files})
    for (std::string& s : *list) s = valid_utf8(s);
}

// --- scene flattening -------------------------------------------------------------

// Faces as Assimp gives them, placed in world space, before welding.
struct Soup {
  std::vector<Vec3> positions;
  std::vector<Index> face_start{0};
  std::vector<Index> corners;
  std::vector<Index> face_material;
  std::vector<Vec2> uvs;  // per corner, empty when no mesh has uvs
  bool has_uvs = false;
};

void check_finite_vertices(const fs::path& path, const aiMesh& mesh, unsigned mesh_index) {
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      // Assimp reads 32-bit floats: a number the file spells beyond 3.4e38 arrives as infinity.
      const bool infinite = std::isinf(p.x) || std::isinf(p.y) || std::isinf(p.z);
      throw MeshIoError(path, "vertex " + std::to_string(v) + " of " + mesh_label(mesh, mesh_index) +
                                  " has a non-finite coordinate " + format_vec(p) +
                                  (infinite ? " (infinite, or beyond the 3.4e38 that 32-bit floats hold)" : ""));
    }
  }
}

void add_instance(const fs::path& path, const aiMesh& mesh, unsigned mesh_index, const glm::dmat4& world,
                  Index material, Soup& soup, ImportReport& report) {
  if (soup.positions.size() + mesh.mNumVertices > std::numeric_limits<Index>::max())
    throw MeshIoError(path, "too large: more than " + std::to_string(std::numeric_limits<Index>::max()) +
                                " vertices after instancing");
  const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
  if (mirrored) ++report.mirrored_instances;
  const auto base = static_cast<Index>(soup.positions.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    const Vec3 q = Vec3(world * glm::dvec4(p.x, p.y, p.z, 1.0));
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      throw MeshIoError(path, "vertex " + std::to_string(v) + " of " + mesh_label(mesh, mesh_index) +
                                  " is not finite after its node transform");
    soup.positions.push_back(q);
  }
  const aiVector3D* uv = mesh.mTextureCoords[0];
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices < 3) continue;
    ++report.instanced_faces;
    const std::size_t first = soup.corners.size();
    if (face.mNumIndices > std::numeric_limits<Index>::max() - first)
      throw MeshIoError(path, "too large: more than " + std::to_string(std::numeric_limits<Index>::max()) +
                                  " face corners after instancing");
    for (unsigned k = 0; k < face.mNumIndices; ++k) {
      const unsigned i = face.mIndices[k];
      if (i >= mesh.mNumVertices)
        throw MeshIoError(path, "face " + std::to_string(f) + " of " + mesh_label(mesh, mesh_index) +
                                    " refers to vertex " + std::to_string(i) + " but the mesh has " +
                                    std::to_string(mesh.mNumVertices) + " vertices");
      soup.corners.push_back(base + i);
      if (soup.has_uvs) soup.uvs.push_back(uv ? Vec2(uv[i].x, uv[i].y) : Vec2(0.0));
    }
    if (mirrored) {
      // Keep the first corner, reverse the rest: same polygon, opposite normal.
      std::reverse(soup.corners.begin() + static_cast<std::ptrdiff_t>(first) + 1, soup.corners.end());
      if (soup.has_uvs) std::reverse(soup.uvs.begin() + static_cast<std::ptrdiff_t>(first) + 1, soup.uvs.end());
    }
    soup.face_start.push_back(static_cast<Index>(soup.corners.size()));
    soup.face_material.push_back(material);
  }
}

bool has_three_distinct(std::span<const Index> face) {
  const Index a = face[0];
  const auto b = std::find_if(face.begin(), face.end(), [&](Index v) { return v != a; });
  if (b == face.end()) return false;
  return std::any_of(b, face.end(), [&](Index v) { return v != a && v != *b; });
}

PolygonMesh weld_soup(Soup& soup, std::vector<Material> materials, double relative_tolerance, ImportReport& report) {
  report.vertices_before_weld = soup.positions.size();
  std::vector<Vec3> welded;
  std::vector<Index> map;
  if (relative_tolerance > 0.0) {
    Aabb box;
    for (const Vec3& p : soup.positions) box.extend(p);
    const double tol = relative_tolerance * box.diagonal();
    map = tol > 0.0 ? weld_tolerant(soup.positions, tol, welded) : weld_exact(soup.positions, welded);
  } else {
    map = weld_exact(soup.positions, welded);
  }
  soup.positions.clear();
  soup.positions.shrink_to_fit();

  PolygonMesh mesh;
  mesh.materials() = std::move(materials);
  mesh.reserve(welded.size(), soup.face_material.size(), soup.corners.size());
  for (const Vec3& p : welded) mesh.add_vertex(p);

  std::vector<Index> face;
  std::vector<Vec2> kept_uvs;
  if (soup.has_uvs) kept_uvs.reserve(soup.uvs.size());
  for (std::size_t f = 0; f + 1 < soup.face_start.size(); ++f) {
    face.clear();
    for (Index c = soup.face_start[f]; c < soup.face_start[f + 1]; ++c) face.push_back(map[soup.corners[c]]);
    if (!has_three_distinct(face)) {
      ++report.dropped_degenerate_faces;
      continue;
    }
    mesh.add_face(face, soup.face_material[f]);
    if (soup.has_uvs)
      kept_uvs.insert(kept_uvs.end(), soup.uvs.begin() + soup.face_start[f], soup.uvs.begin() + soup.face_start[f + 1]);
  }
  if (soup.has_uvs) mesh.set_corner_uvs(std::move(kept_uvs));
  return mesh;
}

// Places every mesh instance of the node graph into the soup (transforms
// accumulated in double precision), then the meshes no node uses, stopping
// at the first limit passed.
template <class MaterialOf>
void flatten_scene(const fs::path& path, const aiScene& scene, const ImportLimits& limits, MaterialOf&& material_of,
                   Soup& soup, ImportReport& report) {
  std::vector<std::size_t> polygon_faces(scene.mNumMeshes, 0);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    for (unsigned f = 0; f < scene.mMeshes[m]->mNumFaces; ++f)
      polygon_faces[m] += scene.mMeshes[m]->mFaces[f].mNumIndices >= 3;
  std::size_t instances = 0;
  auto place = [&](unsigned m, const glm::dmat4& world) {
    if (++instances > limits.max_instances)
      throw MeshIoError(path, "has more than " + std::to_string(limits.max_instances) +
                                  " mesh instances, the most a model may have");
    if (polygon_faces[m] > limits.max_faces - report.instanced_faces)
      throw MeshIoError(path, "has more than " + std::to_string(limits.max_faces) +
                                  " faces after instancing, the most a model may have");
    add_instance(path, *scene.mMeshes[m], m, world, material_of(*scene.mMeshes[m]), soup, report);
  };
  std::vector<bool> used(scene.mNumMeshes, false);
  struct Pending {
    const aiNode* node;
    glm::dmat4 world;
    std::size_t depth;
  };
  std::vector<Pending> stack;
  if (scene.mRootNode) stack.push_back({scene.mRootNode, to_dmat4(scene.mRootNode->mTransformation), 0});
  while (!stack.empty()) {
    const auto [node, world, depth] = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const unsigned m = node->mMeshes[i];
      if (m >= scene.mNumMeshes) throw MeshIoError(path, "a node refers to mesh " + std::to_string(m) + " which does not exist");
      used[m] = true;
      place(m, world);
    }
    if (node->mNumChildren > 0 && depth >= limits.max_node_depth)
      throw MeshIoError(path, "nests its nodes more than " + std::to_string(limits.max_node_depth) +
                                  " levels deep, the most a model may have");
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      stack.push_back({node->mChildren[c], world * to_dmat4(node->mChildren[c]->mTransformation), depth + 1});
  }
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    if (used[m]) continue;
    ++report.unused_meshes;
    place(m, glm::dmat4(1.0));
  }
}

ImportedModel read_model(const fs::path& path, const ImportOptions& options) {
  check_readable_file(path);
  if (!(options.weld_tolerance >= 0.0) || !std::isfinite(options.weld_tolerance))
    throw std::invalid_argument("ImportOptions::weld_tolerance must be finite and >= 0");

  ImportedModel model;
  ImportReport& report = model.report;
  std::error_code ec;
  const fs::path absolute_path = fs::absolute(path, ec).lexically_normal();
  const fs::path model_dir = absolute_path.parent_path();
  Assimp::Importer importer;
  // The importer owns the IO system; every file Assimp opens goes through it.
  auto* reader_io = new ConfinedReadIo(model_dir, kMaxModelFileBytes);
  importer.SetIOHandler(reader_io);
  const aiScene* scene = nullptr;
  {
    LogCapture capture(report.warnings);
    try {
      // No triangulation and no vertex joining: n-gons stay, and our own
      // welding is exact and faster. Validation catches out-of-range indices
      // and similar corruption before we read the data.
      scene = importer.ReadFile(absolute_path.string(), aiProcess_ValidateDataStructure);
    } catch (const std::exception& e) {
      throw MeshIoError(path, std::string("Assimp failed: ") + e.what());
    }
  }
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (!reader_io->refused().empty()) why = reader_io->refused() + (why.empty() ? "" : "; " + why);
    if (why.find("No suitable reader") != std::string::npos)
      throw MeshIoError(path, "not a mesh format Assimp can read (unknown file type or corrupt header)" +
                                  export_hint(path));
    throw MeshIoError(path, "cannot be read as a mesh (Assimp: " + (why.empty() ? std::string("unknown error") : why) + ")");
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    report.warnings.push_back("warn: Assimp marked the scene incomplete (no usable geometry)");

  if (!reader_io->refused().empty()) report.refused_files.push_back(reader_io->refused());
  report.stated_metres_per_unit = stated_unit(*scene, path);
  for (unsigned t = 0; t < scene->mNumTextures; ++t) model.textures.push_back(convert_texture(*scene->mTextures[t]));

  PolygonMesh& mesh = model.mesh;
  std::vector<Material> materials;
  for (unsigned m = 0; m < scene->mNumMaterials; ++m)
    materials.push_back(convert_material(*scene, *scene->mMaterials[m], m, model_dir));
  embed_texture_files(materials, model.textures, model_dir, options.limits.max_texture_pixels, report);

  Soup soup;
  report.meshes = scene->mNumMeshes;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& am = *scene->mMeshes[m];
    report.stored_faces += am.mNumFaces;
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      if (am.mFaces[f].mNumIndices == 1) ++report.dropped_points;
      if (am.mFaces[f].mNumIndices == 2) ++report.dropped_lines;
    }
    if (am.mTextureCoords[0]) soup.has_uvs = true;
    check_finite_vertices(path, am, m);
  }

  // Materials enter the mesh when first used, so unused ones are left out.
  constexpr Index kNotAdded = ~Index(0);
  std::vector<Index> material_of(scene->mNumMaterials, kNotAdded);
  auto mesh_material = [&](const aiMesh& am) -> Index {
    const unsigned m = am.mMaterialIndex;
    if (m >= scene->mNumMaterials) return 0;  // ValidateDataStructure rejects this; stay safe anyway
    if (material_of[m] == kNotAdded) material_of[m] = mesh.add_material(materials[m]);
    return material_of[m];
  };
  flatten_scene(path, *scene, options.limits, mesh_material, soup, report);

  if (soup.face_material.empty()) {
    std::string what = "contains no polygon faces";
    if (report.dropped_points + report.dropped_lines > 0)
      what += " (only " + std::to_string(report.dropped_points) + " points and " +
              std::to_string(report.dropped_lines) + " lines)";
    throw MeshIoError(path, what);
  }

  mesh = weld_soup(soup, mesh.materials(), options.weld_tolerance, report);
  if (mesh.face_count() == 0)
    throw MeshIoError(path, "every face is degenerate (fewer than 3 distinct vertices after welding)");
  make_text_valid_utf8(model);
  return model;
}

}  // namespace

ImportedModel import_mesh(const fs::path& path, const ImportOptions& options) {
  try {
    return read_model(path, options);
  } catch (const std::bad_alloc&) {
    throw MeshIoError(path, "out of memory while importing (the model is too large for this machine)");
  }
}

// --- export -----------------------------------------------------------------------

namespace {

struct ExportFormat {
  const char* extension;
  const char* assimp_id;
  bool triangles_only;
  std::size_t max_valence;  // faces above this are triangulated
  bool materials;
};

constexpr ExportFormat kFormats[] = {
    {".obj", "obj", false, ~std::size_t(0), true},
    {".ply", "plyb", false, 255, false},  // PLY face lists count in one byte
    {".stl", "stlb", true, 3, false},
    {".gltf", "gltf2", true, 3, true},
    {".glb", "glb2", true, 3, true},
};

const ExportFormat* find_format(const std::string& ext) {
  for (const ExportFormat& f : kFormats)
    if (ext == f.extension) return &f;
  return nullptr;
}

aiMaterial* make_material(const Material& m, const std::string& unique_name, const fs::path& out_dir) {
  auto* mat = new aiMaterial;
  aiString name(unique_name);
  mat->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor4D color(m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a);
  mat->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
  mat->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
  const float opacity = m.base_color.a;
  mat->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
  if (!m.texture_path.empty() && m.texture_path[0] != '*') {
    fs::path tex(m.texture_path);
    if (tex.is_absolute()) tex = tex.lexically_proximate(out_dir);
    aiString file(tex.generic_string());
    mat->AddProperty(&file, AI_MATKEY_TEXTURE(aiTextureType_DIFFUSE, 0));
  }
  return mat;
}

// Assimp meshes carry one material and per-vertex uvs: one aiMesh per
// material, with a vertex per distinct (vertex, uv) pair.
// The faces as written: each face itself, or its triangles where the format
// takes no polygons of its valence.
struct ExportFaces {
  bool need_triangles = false;
  Triangulation tri;
  std::vector<std::uint32_t> first_triangle;  // per face, into tri.triangles
};

ExportFaces export_faces(const PolygonMesh& mesh, const ExportFormat& format) {
  ExportFaces out;
  out.need_triangles = format.triangles_only;
  for (Index f = 0; f < mesh.face_count() && !out.need_triangles; ++f)
    out.need_triangles = mesh.valence(f) > format.max_valence;
  if (out.need_triangles) {
    out.tri = triangulate(mesh);
    out.first_triangle.assign(mesh.face_count() + 1, 0);
    for (std::uint32_t face : out.tri.triangle_face) ++out.first_triangle[face + 1];
    for (std::size_t f = 0; f < mesh.face_count(); ++f) out.first_triangle[f + 1] += out.first_triangle[f];
  }
  return out;
}

// (vertex, uv) -> aiMesh vertex.
struct CornerKey {
  Index v;
  std::uint64_t u, w;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    return std::hash<std::uint64_t>()((std::uint64_t(k.v) * 0x9E3779B97F4A7C15ull) ^ (k.u * 31 + k.w));
  }
};

// One material's faces as an aiMesh's rows: a vertex per distinct (vertex,
// uv) pair, faces as indices into them.
struct MaterialFaces {
  std::vector<Index> src_vertex;
  std::vector<Vec2> src_uv;
  std::vector<std::vector<unsigned>> out_faces;
  bool has_polygons = false, has_triangles = false;
};

MaterialFaces material_faces(const PolygonMesh& mesh, const ExportFormat& format, const ExportFaces& faces,
                             const std::vector<Index>& of_material) {
  MaterialFaces out;
  auto& src_vertex = out.src_vertex;
  auto& src_uv = out.src_uv;
  auto& out_faces = out.out_faces;
  const bool need_triangles = faces.need_triangles;
  const Triangulation& tri = faces.tri;
  const std::vector<std::uint32_t>& first_triangle = faces.first_triangle;
  std::unordered_map<CornerKey, unsigned, CornerKeyHash> vertex_of;
  auto corner_vertex = [&](std::size_t corner) {
    const Index v = mesh.corner_vertices()[corner];
    const Vec2 uv = mesh.has_uvs() ? mesh.corner_uvs()[corner] : Vec2(0.0);
    auto [it, inserted] = vertex_of.try_emplace(CornerKey{v, key_bits(uv.x), key_bits(uv.y)}, unsigned(src_vertex.size()));
    if (inserted) {
      src_vertex.push_back(v);
      src_uv.push_back(uv);
    }
    return it->second;
  };
  // Corner index of vertex v in face f (triangles name vertices, uvs live on
  // corners). A face that lists a vertex twice gets the first corner's uv
  // at both; such faces are degenerate anyway.
  auto corner_of = [&](Index f, Index v) {
    const std::size_t first = mesh.first_corner(f);
    const auto verts = mesh.face(f);
    for (std::size_t k = 0; k < verts.size(); ++k)
      if (verts[k] == v) return first + k;
    return first;
  };
  for (Index f : of_material) {
    if (need_triangles && (format.triangles_only || mesh.valence(f) > format.max_valence)) {
      for (std::uint32_t t = first_triangle[f]; t < first_triangle[f + 1]; ++t) {
        std::vector<unsigned> face;
        for (Index v : tri.triangles[t]) face.push_back(corner_vertex(corner_of(f, v)));
        out_faces.push_back(std::move(face));
        out.has_triangles = true;
      }
    } else {
      std::vector<unsigned> face;
      for (std::size_t c = mesh.first_corner(f); c < mesh.first_corner(f) + mesh.valence(f); ++c)
        face.push_back(corner_vertex(c));
      (face.size() == 3 ? out.has_triangles : out.has_polygons) = true;
      out_faces.push_back(std::move(face));
    }
  }
  return out;
}

// The aiMesh of one material's faces (the scene owns it as soon as it is made).
void fill_ai_mesh(aiMesh* am, const PolygonMesh& mesh, const MaterialFaces& faces) {
  const auto& src_vertex = faces.src_vertex;
  const auto& src_uv = faces.src_uv;
  const auto& out_faces = faces.out_faces;
  am->mVertices = new aiVector3D[src_vertex.size()];
  am->mNumVertices = static_cast<unsigned>(src_vertex.size());
  for (std::size_t i = 0; i < src_vertex.size(); ++i) {
    const Vec3& p = mesh.position(src_vertex[i]);
    am->mVertices[i] = aiVector3D(float(p.x), float(p.y), float(p.z));
  }
  if (mesh.has_uvs()) {
    am->mTextureCoords[0] = new aiVector3D[src_vertex.size()];
    am->mNumUVComponents[0] = 2;
    for (std::size_t i = 0; i < src_vertex.size(); ++i)
      am->mTextureCoords[0][i] = aiVector3D(float(src_uv[i].x), float(src_uv[i].y), 0.0f);
  }
  am->mFaces = new aiFace[out_faces.size()];
  am->mNumFaces = static_cast<unsigned>(out_faces.size());
  for (std::size_t i = 0; i < out_faces.size(); ++i) {
    aiFace& face = am->mFaces[i];
    face.mNumIndices = static_cast<unsigned>(out_faces[i].size());
    face.mIndices = new unsigned[out_faces[i].size()];
    std::copy(out_faces[i].begin(), out_faces[i].end(), face.mIndices);
  }
  am->mPrimitiveTypes = (faces.has_triangles ? unsigned(aiPrimitiveType_TRIANGLE) : 0u) |
                       (faces.has_polygons ? unsigned(aiPrimitiveType_POLYGON) : 0u);
}

std::unique_ptr<aiScene> build_scene(const PolygonMesh& mesh, const ExportFormat& format, const fs::path& out_dir) {
  const ExportFaces faces = export_faces(mesh, format);
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("root");
  const std::size_t material_count = mesh.materials().size();
  scene->mMaterials = new aiMaterial* [material_count] {};
  scene->mNumMaterials = static_cast<unsigned>(material_count);
  // Materials are told apart by name in OBJ's MTL (and by most readers of
  // the others): two of one name, say the same kit's "colormap" with two
  // textures, would read back as one.
  std::set<std::string> names;
  for (std::size_t m = 0; m < material_count; ++m) {
    std::string name = mesh.materials()[m].name;
    for (int k = 2; !names.insert(name).second; ++k) name = mesh.materials()[m].name + " " + std::to_string(k);
    scene->mMaterials[m] = make_material(mesh.materials()[m], name, out_dir);
  }

  std::vector<std::vector<Index>> faces_of_material(material_count);
  for (Index f = 0; f < mesh.face_count(); ++f) faces_of_material[mesh.face_material(f)].push_back(f);
  // The scene owns every array from the moment it is allocated, so nothing
  // leaks if an allocation below throws.
  const auto used_materials = static_cast<unsigned>(
      std::count_if(faces_of_material.begin(), faces_of_material.end(), [](const auto& fs) { return !fs.empty(); }));
  scene->mMeshes = new aiMesh* [used_materials] {};
  scene->mNumMeshes = used_materials;
  unsigned next_mesh = 0;
  for (std::size_t m = 0; m < material_count; ++m) {
    if (faces_of_material[m].empty()) continue;
    auto* am = new aiMesh;
    scene->mMeshes[next_mesh++] = am;
    am->mMaterialIndex = static_cast<unsigned>(m);
    am->mName = aiString(mesh.materials()[m].name);
    fill_ai_mesh(am, mesh, material_faces(mesh, format, faces, faces_of_material[m]));
  }
  scene->mRootNode->mMeshes = new unsigned[scene->mNumMeshes];
  scene->mRootNode->mNumMeshes = scene->mNumMeshes;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) scene->mRootNode->mMeshes[i] = i;
  return scene;
}

}  // namespace

std::vector<std::string> export_extensions() {
  std::vector<std::string> out;
  for (const ExportFormat& f : kFormats) out.emplace_back(f.extension);
  return out;
}

std::vector<std::string> import_extensions() {
  std::string list;  // "*.3ds;*.obj;..."
  Assimp::Importer().GetExtensionList(list);
  std::set<std::string> out;
  std::string::size_type start = 0;
  while (start < list.size()) {
    auto end = list.find(';', start);
    if (end == std::string::npos) end = list.size();
    std::string e = list.substr(start, end - start);
    if (e.starts_with("*")) e.erase(0, 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (e.size() > 1 && e[0] == '.') out.insert(e);
    start = end + 1;
  }
  return {out.begin(), out.end()};
}

void export_mesh(const PolygonMesh& mesh, const fs::path& path) {
  const ExportFormat* format = find_format(lower_extension(path));
  if (!format) {
    std::string known;
    for (const ExportFormat& f : kFormats) known += std::string(known.empty() ? "" : ", ") + f.extension;
    throw MeshIoError(path, "cannot write '" + path.extension().string() + "' files (known: " + known + ")");
  }
  if (mesh.face_count() == 0) throw MeshIoError(path, "the mesh has no faces to write");
  for (const Vec3& p : mesh.positions())
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw MeshIoError(path, "the mesh has a non-finite vertex position");
  if (path.filename().empty()) throw MeshIoError(path, "no file name given");

  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw MeshIoError(path, "the folder " + dir.string() + " does not exist");

  std::unique_ptr<aiScene> scene;
  try {
    scene = build_scene(mesh, *format, fs::absolute(dir, ec));
  } catch (const std::bad_alloc&) {
    throw MeshIoError(path, "out of memory while preparing the export");
  }

  // A private folder beside the target, under the final file name so that
  // companion files (.mtl, .bin) get the names the main file refers to; every
  // write is checked (Assimp's exporters ignore failed writes).
  try {
    replace_file_atomically(path, [&](const fs::path& staging_file) {
      std::vector<std::string> log;
      LogCapture capture(log);
      Assimp::Exporter exporter;
      auto* io = new CheckedWriteIo(staging_file.parent_path());  // the exporter owns it
      exporter.SetIOHandler(io);
      const aiReturn rc = exporter.Export(scene.get(), format->assimp_id, staging_file.string());
      if (!io->failure().empty()) throw MeshIoError(path, io->failure() + " (nothing was replaced)");
      if (rc != AI_SUCCESS) {
        std::string why = exporter.GetErrorString();
        for (const std::string& line : log) why += "; " + line;
        throw MeshIoError(path, "Assimp could not write it: " + why);
      }
    });
  } catch (const FileError& e) {
    std::string why = e.what();
    if (why.starts_with(path.string() + ": ")) why.erase(0, path.string().size() + 2);
    throw MeshIoError(path, why);
  }
}

std::string embedded_texture_path(std::size_t n) {
  std::string path = std::to_string(n);
  path.insert(0, 1, '*');  // (not "*" + ...: GCC 12 warns falsely on that)
  return path;
}

std::optional<std::size_t> embedded_texture_index(const std::string& texture_path) {
  if (texture_path.size() < 2 || texture_path[0] != '*') return std::nullopt;
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(texture_path.data() + 1, texture_path.data() + texture_path.size(), n);
  if (ec != std::errc() || end != texture_path.data() + texture_path.size()) return std::nullopt;
  return n;
}

}  // namespace tools
