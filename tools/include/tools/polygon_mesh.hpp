// The polygon mesh every part of archcollage shares.
//
// An indexed face set: positions, and faces as lists of vertex indices stored
// back to back (compressed rows). Faces stay n-gons as the source file stores
// them; quads and larger flat polygons carry meaning for snapping and for
// Bezier deformation, so nothing here triangulates behind the caller's back.
//
// Geometry is double precision: the cut and snap algorithms promise volumes
// and alignments to 1e-9, which float cannot hold for building-sized inputs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tools {

using Vec3 = glm::dvec3;
using Vec2 = glm::dvec2;

/// Axis-aligned bounding box. Empty when min > max on any axis.
struct Aabb {
  Vec3 min{1e300, 1e300, 1e300};
  Vec3 max{-1e300, -1e300, -1e300};

  [[nodiscard]] bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void extend(const Vec3& p);
  void extend(const Aabb& b);
  [[nodiscard]] Vec3 center() const { return (min + max) * 0.5; }
  [[nodiscard]] Vec3 size() const { return empty() ? Vec3(0.0) : max - min; }
  [[nodiscard]] double diagonal() const;
};

/// What a face is painted with. Texture paths are kept as the source file
/// spelled them (resolved against the file's folder by the importer).
struct Material {
  std::string name = "default";
  glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};
  std::string texture_path;  ///< empty when untextured; "*N" for a texture embedded in the file
};

class PolygonMesh {
 public:
  using Index = std::uint32_t;
  /// Indices are 32-bit; this one value is never a valid index.
  static constexpr Index kMaxIndex = ~Index(0);

  /// An empty mesh with the one default material.
  PolygonMesh() = default;
  /// An empty mesh with these materials (the default one if none), for
  /// writers that know them up front: no default material made and replaced.
  explicit PolygonMesh(std::vector<Material> materials);

  /// Vertices and corners are numbered by 32-bit Index, so a mesh holds at
  /// most kMaxIndex of each. Every way of growing a mesh asks this first.
  /// \throw std::length_error naming `what` when `have + adding` would not fit.
  static void check_index_room(std::size_t have, std::size_t adding, const char* what);

  // --- construction -------------------------------------------------------
  /// \throw std::length_error past kMaxIndex vertices.
  Index add_vertex(const Vec3& p);
  /// Appends a face. \pre at least 3 indices, each < vertex_count().
  /// \throw std::invalid_argument on fewer than 3 vertices or an index out of range;
  /// std::length_error past kMaxIndex corners.
  Index add_face(std::span<const Index> vertices, Index material = 0);
  Index add_face(std::initializer_list<Index> vertices, Index material = 0) {
    return add_face(std::span<const Index>(vertices.begin(), vertices.size()), material);
  }
  /// Appends every vertex and face of `other`, remapping materials by name.
  /// \throw std::length_error (the mesh unchanged) when the sum would pass kMaxIndex vertices or corners.
  void append(const PolygonMesh& other);
  void clear();
  void reserve(std::size_t vertices, std::size_t faces, std::size_t corners);

  /// The arrays of a mesh being written in bulk (see begin_bulk_write).
  struct BulkRows {
    Vec3* positions;     ///< vertex_count entries
    Index* face_end;     ///< face_count entries: one past the last corner of each face
    Index* corners;      ///< corner_count vertex indices, faces back to back
    Index* face_material;  ///< face_count entries
    Vec2* uvs;           ///< corner_count entries, or null when not asked for
  };
  /// For algorithms that know their output's size before writing it (the
  /// cut writes two meshes of up to millions of faces): replaces the geometry
  /// with arrays of exactly these sizes, to be filled in place, instead of
  /// one add_face() call per face with its checks and growth. Materials are
  /// kept. The vertex count may still change through positions() (a writer
  /// that numbers vertices as it meets them sizes it last). Nothing is valid
  /// until finish_bulk_write() has checked the rows.
  [[nodiscard]] BulkRows begin_bulk_write(std::size_t vertices, std::size_t faces, std::size_t corners, bool with_uvs);
  /// How finish_bulk_write() treats the rows: `checked` always validates
  /// them; `trusted` is for writers whose rows are right by construction and
  /// whose outputs the tests check (the cut), where validating costs several
  /// percent of the whole algorithm: it validates in debug builds only.
  enum class BulkCheck { checked, trusted };
  /// Checks what was written since begin_bulk_write(): faces of at least 3
  /// corners ending in order at corner_count(), vertex and material indices in range.
  /// \throw std::invalid_argument naming the first bad face; the mesh is then cleared.
  void finish_bulk_write(BulkCheck check = BulkCheck::checked);

  // --- access ---------------------------------------------------------------
  [[nodiscard]] std::size_t vertex_count() const { return positions_.size(); }
  [[nodiscard]] std::size_t face_count() const { return face_material_.size(); }
  /// Sum of face valences: the number of (face, vertex) corners.
  [[nodiscard]] std::size_t corner_count() const { return corner_vertex_.size(); }
  /// Triangles the faces make when fanned or ear-clipped: sum over faces of (valence - 2).
  [[nodiscard]] std::size_t triangle_count() const;

  [[nodiscard]] const Vec3& position(Index v) const { return positions_[v]; }
  [[nodiscard]] Vec3& position(Index v) { return positions_[v]; }
  [[nodiscard]] const std::vector<Vec3>& positions() const { return positions_; }
  [[nodiscard]] std::vector<Vec3>& positions() { return positions_; }

  [[nodiscard]] std::span<const Index> face(Index f) const {
    return {corner_vertex_.data() + face_start_[f], face_start_[f + 1] - face_start_[f]};
  }
  [[nodiscard]] std::size_t valence(Index f) const { return face_start_[f + 1] - face_start_[f]; }
  /// Index of the first corner of face f in the corner arrays (corner_vertices(), corner_uvs()).
  [[nodiscard]] std::size_t first_corner(Index f) const { return face_start_[f]; }
  [[nodiscard]] const std::vector<Index>& corner_vertices() const { return corner_vertex_; }

  [[nodiscard]] Index face_material(Index f) const { return face_material_[f]; }
  void set_face_material(Index f, Index material) { face_material_[f] = material; }

  // --- materials ------------------------------------------------------------
  [[nodiscard]] const std::vector<Material>& materials() const { return materials_; }
  [[nodiscard]] std::vector<Material>& materials() { return materials_; }
  /// Returns the index of the material with this name, adding it if new.
  Index add_material(const Material& m);

  // --- texture coordinates (optional, one per corner) -----------------------
  [[nodiscard]] bool has_uvs() const { return !corner_uv_.empty(); }
  [[nodiscard]] const std::vector<Vec2>& corner_uvs() const { return corner_uv_; }
  /// \pre uvs.size() == corner_count()
  void set_corner_uvs(std::vector<Vec2> uvs);

  // --- normals ---------------------------------------------------------------
  /// Face normals, unit length. Computed by Newell's method on first use or
  /// after geometry edits (call invalidate_normals()). A degenerate face gets (0,0,0).
  [[nodiscard]] const std::vector<Vec3>& face_normals() const;
  [[nodiscard]] const Vec3& face_normal(Index f) const { return face_normals()[f]; }
  /// Overrides the computed normals, e.g. with ones a file stored. \pre size == face_count()
  void set_face_normals(std::vector<Vec3> normals);
  void invalidate_normals() { normals_valid_ = false; }

  // --- derived geometry -----------------------------------------------------
  [[nodiscard]] Aabb bounding_box() const;
  /// Average of all vertex positions (the paper's component centroid). (0,0,0) when empty.
  [[nodiscard]] Vec3 vertex_centroid() const;
  /// Area of face f (half the length of its Newell vector), 0 for degenerate faces.
  [[nodiscard]] double face_area(Index f) const;
  /// Area-weighted centroid of face f.
  [[nodiscard]] Vec3 face_centroid(Index f) const;

 private:
  std::vector<Vec3> positions_;
  // Face f spans corners [face_start_[f], face_start_[f+1]); empty, not {0},
  // while there are no faces, so that an empty mesh allocates nothing here.
  std::vector<Index> face_start_;
  std::vector<Index> corner_vertex_;
  std::vector<Index> face_material_;
  std::vector<Vec2> corner_uv_;
  std::vector<Material> materials_{Material{}};

  mutable std::vector<Vec3> face_normals_;
  mutable bool normals_valid_ = false;
};

/// Newell's method: the sum of cross products around the polygon. Its length is
/// twice the polygon's area and its direction the polygon's normal, for any
/// planar polygon, convex or not.
[[nodiscard]] Vec3 newell_vector(const PolygonMesh& mesh, PolygonMesh::Index face);

}  // namespace tools
