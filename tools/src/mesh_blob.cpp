#include "tools/mesh_blob.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace tools {

namespace {

constexpr char kMagic[6] = {'A', 'C', 'M', 'E', 'S', 'H'};
constexpr std::uint16_t kVersion = 1;

// The layout is little-endian on every host: scalars go through these two,
// and vectors (glm) component by component.
template <typename S>
void store_little_endian(S value, std::uint8_t* out) {
  std::memcpy(out, &value, sizeof(S));
  if constexpr (std::endian::native == std::endian::big) std::reverse(out, out + sizeof(S));
}
template <typename S>
S load_little_endian(const std::uint8_t* in) {
  std::uint8_t b[sizeof(S)];
  std::memcpy(b, in, sizeof(S));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(S));
  S value;
  std::memcpy(&value, b, sizeof(S));
  return value;
}

class Writer {
 public:
  std::vector<std::uint8_t> bytes;
  template <typename T>
  void put(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      bytes.resize(bytes.size() + sizeof(T));
      store_little_endian(v, bytes.data() + bytes.size() - sizeof(T));
    } else {
      for (int i = 0; i < T::length(); ++i) put(v[i]);
    }
  }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> b) : bytes_(b) {}
  template <typename T>
  T get(const char* what) {
    if constexpr (std::is_arithmetic_v<T>) {
      need(sizeof(T), what);
      const T v = load_little_endian<T>(bytes_.data() + at_);
      at_ += sizeof(T);
      return v;
    } else {
      T v;
      for (int i = 0; i < T::length(); ++i) v[i] = get<typename T::value_type>(what);
      return v;
    }
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }
  /// Fails early on counts the remaining bytes cannot hold, before allocating for them.
  void need_items(std::uint64_t count, std::size_t item_size, const char* what) {
    if (count > (bytes_.size() - at_) / item_size) fail(what);
  }
  [[nodiscard]] bool at_end() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n, const char* what) {
    if (bytes_.size() - at_ < n) fail(what);
  }
  [[noreturn]] void fail(const char* what) const {
    throw MeshBlobError("mesh data is truncated or damaged (while reading " + std::string(what) + " at byte " +
                        std::to_string(at_) + " of " + std::to_string(bytes_.size()) + ")");
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<std::uint8_t> encode_mesh_blob(const PolygonMesh& mesh) {
  Writer w;
  w.bytes.reserve(64 + mesh.vertex_count() * 24 + mesh.corner_count() * 4 + mesh.face_count() * 8);
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
  w.put<std::uint64_t>(mesh.vertex_count());
  w.put<std::uint64_t>(mesh.face_count());
  w.put<std::uint32_t>(static_cast<std::uint32_t>(mesh.materials().size()));
  w.put<std::uint8_t>(mesh.has_uvs() ? 1 : 0);
  for (const Vec3& p : mesh.positions()) w.put(p);
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) w.put<std::uint32_t>(static_cast<std::uint32_t>(mesh.valence(f)));
  for (PolygonMesh::Index v : mesh.corner_vertices()) w.put(v);
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) w.put(mesh.face_material(f));
  for (const Material& m : mesh.materials()) {
    w.put_string(m.name);
    w.put(m.base_color);
    w.put_string(m.texture_path);
  }
  if (mesh.has_uvs())
    for (const Vec2& uv : mesh.corner_uvs()) w.put(uv);
  return std::move(w.bytes);
}

PolygonMesh decode_mesh_blob(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  for (char c : kMagic)
    if (r.get<char>("header") != c) throw MeshBlobError("not archcollage mesh data (bad magic)");
  const auto version = r.get<std::uint16_t>("version");
  if (version != kVersion)
    throw MeshBlobError("mesh data has version " + std::to_string(version) + "; this build reads version " +
                        std::to_string(kVersion));
  const auto vertex_count = r.get<std::uint64_t>("vertex count");
  const auto face_count = r.get<std::uint64_t>("face count");
  const auto material_count = r.get<std::uint32_t>("material count");
  const bool has_uvs = r.get<std::uint8_t>("uv flag") != 0;
  if (material_count == 0) throw MeshBlobError("mesh data has no materials");

  PolygonMesh mesh;
  r.need_items(vertex_count, sizeof(Vec3), "positions");
  r.need_items(face_count, 12, "faces");  // valence + material + at least... a lower bound
  std::vector<std::uint32_t> valences(face_count);
  for (std::uint64_t v = 0; v < vertex_count; ++v) {
    const Vec3 p = r.get<Vec3>("positions");
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw MeshBlobError("mesh data has a non-finite coordinate at vertex " + std::to_string(v));
    mesh.add_vertex(p);
  }
  std::uint64_t corners = 0;
  for (auto& n : valences) {
    n = r.get<std::uint32_t>("face valences");
    if (n < 3) throw MeshBlobError("mesh data has a face with " + std::to_string(n) + " vertices");
    corners += n;
  }
  r.need_items(corners, sizeof(std::uint32_t), "corner indices");
  std::vector<PolygonMesh::Index> corner(corners);
  for (auto& c : corner) c = r.get<std::uint32_t>("corner indices");
  std::vector<PolygonMesh::Index> face_material(face_count);
  for (auto& m : face_material) m = r.get<std::uint32_t>("face materials");
  mesh.materials().clear();
  for (std::uint32_t i = 0; i < material_count; ++i) {
    Material m;
    m.name = r.get_string("material name");
    m.base_color = r.get<glm::vec4>("material colour");
    m.texture_path = r.get_string("material texture");
    mesh.materials().push_back(std::move(m));
  }
  std::size_t at = 0;
  mesh.reserve(vertex_count, face_count, corners);
  for (std::uint64_t f = 0; f < face_count; ++f) {
    if (face_material[f] >= material_count)
      throw MeshBlobError("mesh data: face " + std::to_string(f) + " has material " + std::to_string(face_material[f]) +
                          " of " + std::to_string(material_count));
    try {
      mesh.add_face(std::span<const PolygonMesh::Index>(corner.data() + at, valences[f]), face_material[f]);
    } catch (const std::invalid_argument& e) {
      throw MeshBlobError("mesh data: face " + std::to_string(f) + ": " + e.what());
    }
    at += valences[f];
  }
  if (has_uvs) {
    r.need_items(corners, sizeof(Vec2), "uvs");
    std::vector<Vec2> uvs(corners);
    for (auto& uv : uvs) uv = r.get<Vec2>("uvs");
    mesh.set_corner_uvs(std::move(uvs));
  }
  if (!r.at_end()) throw MeshBlobError("mesh data has trailing bytes (damaged or written by another program)");
  return mesh;
}

std::string content_hash(std::span<const std::uint8_t> bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1 || length != 32)
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  static const char* digits = "0123456789abcdef";
  std::string out(64, '0');
  for (unsigned i = 0; i < 32; ++i) {
    out[2 * i] = digits[digest[i] >> 4];
    out[2 * i + 1] = digits[digest[i] & 15];
  }
  return out;
}

std::string legacy_content_hash(std::span<const std::uint8_t> bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  static const char* digits = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[i] = digits[h & 15];
  return out;
}

bool matches_content_hash(std::span<const std::uint8_t> bytes, const std::string& hash) {
  if (hash.size() == 64) return content_hash(bytes) == hash;
  if (hash.size() == 16) return legacy_content_hash(bytes) == hash;
  return false;
}

}  // namespace tools
