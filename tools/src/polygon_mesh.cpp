#include "tools/polygon_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace tools {

void Aabb::extend(const Vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Aabb::extend(const Aabb& b) {
  if (b.empty()) return;
  extend(b.min);
  extend(b.max);
}

double Aabb::diagonal() const { return empty() ? 0.0 : glm::length(max - min); }

void PolygonMesh::check_index_room(std::size_t have, std::size_t adding, const char* what) {
  if (have > kMaxIndex || adding > kMaxIndex - have)
    throw std::length_error("mesh too large: " + std::to_string(have) + " + " + std::to_string(adding) + " " + what +
                            " is more than the " + std::to_string(kMaxIndex) + " that 32-bit indices can number");
}

PolygonMesh::Index PolygonMesh::add_vertex(const Vec3& p) {
  check_index_room(positions_.size(), 1, "vertices");
  positions_.push_back(p);
  return static_cast<Index>(positions_.size() - 1);
}

PolygonMesh::Index PolygonMesh::add_face(std::span<const Index> vertices, Index material) {
  if (vertices.size() < 3)
    throw std::invalid_argument("a face needs at least 3 vertices, got " + std::to_string(vertices.size()));
  for (Index v : vertices)
    if (v >= positions_.size())
      throw std::invalid_argument("face vertex index " + std::to_string(v) + " is out of range (mesh has " +
                                  std::to_string(positions_.size()) + " vertices)");
  if (material >= materials_.size())
    throw std::invalid_argument("face material index " + std::to_string(material) + " is out of range");
  check_index_room(corner_vertex_.size(), vertices.size(), "corners");
  if (face_start_.empty()) face_start_.push_back(0);
  corner_vertex_.insert(corner_vertex_.end(), vertices.begin(), vertices.end());
  face_start_.push_back(static_cast<Index>(corner_vertex_.size()));
  face_material_.push_back(material);
  if (!corner_uv_.empty()) corner_uv_.resize(corner_vertex_.size(), Vec2(0.0));
  normals_valid_ = false;
  return static_cast<Index>(face_material_.size() - 1);
}

void PolygonMesh::append(const PolygonMesh& other) {
  check_index_room(positions_.size(), other.positions_.size(), "vertices");
  check_index_room(corner_vertex_.size(), other.corner_vertex_.size(), "corners");
  const Index vertex_offset = static_cast<Index>(positions_.size());
  std::vector<Index> material_map(other.materials_.size());
  for (std::size_t m = 0; m < other.materials_.size(); ++m) material_map[m] = add_material(other.materials_[m]);

  const bool keep_uvs = has_uvs() || other.has_uvs();
  if (keep_uvs && corner_uv_.empty()) corner_uv_.assign(corner_vertex_.size(), Vec2(0.0));

  positions_.insert(positions_.end(), other.positions_.begin(), other.positions_.end());
  const Index corner_offset = static_cast<Index>(corner_vertex_.size());
  for (Index c : other.corner_vertex_) corner_vertex_.push_back(c + vertex_offset);
  if (face_start_.empty() && !other.face_start_.empty()) face_start_.push_back(0);
  for (std::size_t f = 1; f < other.face_start_.size(); ++f) face_start_.push_back(other.face_start_[f] + corner_offset);
  for (Index m : other.face_material_) face_material_.push_back(material_map[m]);
  if (keep_uvs) {
    if (other.has_uvs())
      corner_uv_.insert(corner_uv_.end(), other.corner_uv_.begin(), other.corner_uv_.end());
    else
      corner_uv_.resize(corner_vertex_.size(), Vec2(0.0));
  }
  normals_valid_ = false;
}

PolygonMesh::PolygonMesh(std::vector<Material> materials) : materials_(std::move(materials)) {
  if (materials_.empty()) materials_.emplace_back();
}

void PolygonMesh::clear() { *this = PolygonMesh(); }

void PolygonMesh::reserve(std::size_t vertices, std::size_t faces, std::size_t corners) {
  positions_.reserve(vertices);
  face_start_.reserve(faces + 1);
  face_material_.reserve(faces);
  corner_vertex_.reserve(corners);
}

PolygonMesh::BulkRows PolygonMesh::begin_bulk_write(std::size_t vertices, std::size_t faces, std::size_t corners,
                                                    bool with_uvs) {
  if (vertices >= kMaxIndex || corners >= kMaxIndex)
    throw std::invalid_argument("mesh too large: " + std::to_string(vertices) + " vertices, " + std::to_string(corners) +
                                " corners (at most 2^32 - 1 each)");
  positions_.resize(vertices);
  face_start_.resize(faces + 1);
  face_start_[0] = 0;
  corner_vertex_.resize(corners);
  face_material_.resize(faces);
  corner_uv_.resize(with_uvs ? corners : 0);
  normals_valid_ = false;
  return {positions_.data(), face_start_.data() + 1, corner_vertex_.data(), face_material_.data(),
          with_uvs ? corner_uv_.data() : nullptr};
}

void PolygonMesh::finish_bulk_write(BulkCheck check) {
#ifdef NDEBUG
  if (check == BulkCheck::trusted) return;
#else
  (void)check;
#endif
  const Index vertices = static_cast<Index>(positions_.size());
  const Index materials = static_cast<Index>(materials_.size());
  // Flags folded with | rather than early exits, so the loops vectorise and
  // a million faces cost well under a millisecond; the message names the
  // first bad face after the fact.
  bool bad = face_start_.back() != corner_vertex_.size();
  for (std::size_t f = 0; f + 1 < face_start_.size(); ++f)
    bad |= (face_start_[f + 1] - face_start_[f] < 3u) | (face_start_[f + 1] < face_start_[f]) |
           (face_material_[f] >= materials);
  Index max_vertex = 0;
  for (Index v : corner_vertex_) max_vertex = std::max(max_vertex, v);
  if (!bad && (corner_vertex_.empty() || max_vertex < vertices)) return;
  std::string why = "bulk-written mesh is inconsistent";
  for (std::size_t f = 0; f + 1 < face_start_.size(); ++f) {
    if (face_start_[f + 1] < face_start_[f] + 3 || face_start_[f + 1] > corner_vertex_.size()) {
      why = "bulk-written face " + std::to_string(f) + " has fewer than 3 corners or runs past the corner array";
      break;
    }
    if (face_material_[f] >= materials) {
      why = "bulk-written face " + std::to_string(f) + " has material index " + std::to_string(face_material_[f]) +
            " out of range";
      break;
    }
    const auto verts = face(static_cast<Index>(f));
    if (std::any_of(verts.begin(), verts.end(), [&](Index v) { return v >= vertices; })) {
      why = "bulk-written face " + std::to_string(f) + " has a vertex index out of range";
      break;
    }
  }
  clear();
  throw std::invalid_argument(why);
}

std::size_t PolygonMesh::triangle_count() const { return corner_vertex_.size() - 2 * face_count(); }

PolygonMesh::Index PolygonMesh::add_material(const Material& m) {
  for (std::size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == m.name && materials_[i].texture_path == m.texture_path &&
        materials_[i].base_color == m.base_color)
      return static_cast<Index>(i);
  materials_.push_back(m);
  return static_cast<Index>(materials_.size() - 1);
}

void PolygonMesh::set_corner_uvs(std::vector<Vec2> uvs) {
  if (!uvs.empty() && uvs.size() != corner_vertex_.size())
    throw std::invalid_argument("corner uv count " + std::to_string(uvs.size()) + " does not match corner count " +
                                std::to_string(corner_vertex_.size()));
  corner_uv_ = std::move(uvs);
}

Vec3 newell_vector(const PolygonMesh& mesh, PolygonMesh::Index face) {
  const auto verts = mesh.face(face);
  // Summing about the first vertex keeps the products small for faces far
  // from the origin (building models in metres at survey coordinates). The
  // two edges at that vertex then contribute nothing, so the sum runs over
  // consecutive pairs of the others, without wrapping around.
  const Vec3 origin = mesh.position(verts[0]);
  Vec3 n(0.0);
  Vec3 a = mesh.position(verts[1]) - origin;
  for (std::size_t i = 2; i < verts.size(); ++i) {
    const Vec3 b = mesh.position(verts[i]) - origin;
    n += glm::cross(a, b);
    a = b;
  }
  return n;
}

const std::vector<Vec3>& PolygonMesh::face_normals() const {
  if (!normals_valid_) {
    face_normals_.resize(face_count());
    for (Index f = 0; f < face_count(); ++f) face_normals_[f] = newell_vector(*this, f);
    // Normalising in a second pass lets the square roots and divisions of
    // neighbouring faces overlap instead of waiting on each face's sums.
    for (Vec3& n : face_normals_) {
      const double len = glm::length(n);
      n = len > 0.0 && std::isfinite(len) ? n / len : Vec3(0.0);
    }
    normals_valid_ = true;
  }
  return face_normals_;
}

void PolygonMesh::set_face_normals(std::vector<Vec3> normals) {
  if (normals.size() != face_count())
    throw std::invalid_argument("face normal count " + std::to_string(normals.size()) + " does not match face count " +
                                std::to_string(face_count()));
  face_normals_ = std::move(normals);
  normals_valid_ = true;
}

Aabb PolygonMesh::bounding_box() const {
  Aabb box;
  for (const Vec3& p : positions_) box.extend(p);
  return box;
}

Vec3 PolygonMesh::vertex_centroid() const {
  if (positions_.empty()) return Vec3(0.0);
  Vec3 sum(0.0);
  for (const Vec3& p : positions_) sum += p;
  return sum / static_cast<double>(positions_.size());
}

double PolygonMesh::face_area(Index f) const { return 0.5 * glm::length(newell_vector(*this, f)); }

Vec3 PolygonMesh::face_centroid(Index f) const {
  const auto verts = face(f);
  const Vec3 n = newell_vector(*this, f);
  const Vec3 origin = position(verts[0]);
  Vec3 weighted(0.0);
  double total = 0.0;
  // Fan from the first vertex with areas signed along the face normal, so
  // non-convex faces weigh their reflex parts correctly.
  for (std::size_t i = 1; i + 1 < verts.size(); ++i) {
    const Vec3 a = position(verts[i]) - origin;
    const Vec3 b = position(verts[i + 1]) - origin;
    const double w = glm::dot(glm::cross(a, b), n);
    weighted += w * (a + b) / 3.0;
    total += w;
  }
  if (total == 0.0 || !std::isfinite(total)) {
    Vec3 mean(0.0);
    for (Index v : verts) mean += position(v);
    return mean / static_cast<double>(verts.size());
  }
  return origin + weighted / total;
}

}  // namespace tools
