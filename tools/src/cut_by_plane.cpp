#include "tools/cut_by_plane.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory_resource>
#include <span>
#include <stdexcept>
#include <string>
#include <glm/geometric.hpp>

#include "cap_triangulation.hpp"
#include "flat_key_map.hpp"
#include "scratch_arena.hpp"
#include "tools/edge_topology.hpp"

namespace tools {
namespace {

using Index = PolygonMesh::Index;
constexpr Index kNone = ~Index(0);
constexpr std::uint32_t kNotInChain = ~std::uint32_t(0);
constexpr int kBackSide = 0;
constexpr int kFrontSide = 1;

using Clock = std::chrono::steady_clock;

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Scratch arrays of one cut, all drawn from the cut's arena (see Cutter).
template <class T>
using Scratch = std::pmr::vector<T>;

struct UnionFind {
  Scratch<Index> parent;
  UnionFind(std::size_t n, std::pmr::memory_resource* arena) : parent(n, arena) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<Index>(i);
  }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// How often an edge lying in the plane is used, per side and direction
// (direction 0: from the lower vertex id to the higher).
struct InPlaneEdge {
  std::array<std::array<int, 2>, 2> uses{};
  std::array<Index, 2> material{kNone, kNone};
  // Texture coordinates at its ends (lower id first) on the first face seen
  // using it: caps continue the walls' texture from there.
  std::array<Vec2, 2> uv{};
  bool has_uv = false;

  void note_uvs(Index a, Index b, const Vec2& uv_a, const Vec2& uv_b) {
    if (has_uv) return;
    uv = a < b ? std::array<Vec2, 2>{uv_a, uv_b} : std::array<Vec2, 2>{uv_b, uv_a};
    has_uv = true;
  }
};

// A straddling face's part on one side, stored in the piece buffers.
struct Piece {
  Index face;
  std::uint32_t start, end;  // range in piece_vertex / piece_uv
  int side;
};

struct AugmentedCorner {
  Index vertex;
  int sign;
  Vec2 uv;
};

enum class CurveStatus : std::uint8_t { inside, crossing, outside, not_separating };

// Liang-Barsky: does segment a-b meet the rectangle |x| <= hw, |y| <= hh?
bool segment_meets_rectangle(Vec2 a, Vec2 b, double hw, double hh) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x + hw, hw - a.x, a.y + hh, hh - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

std::size_t expected_cut_edges(const PolygonMesh& mesh) {
  return 4 * static_cast<std::size_t>(std::sqrt(static_cast<double>(mesh.face_count())));
}

// --- what the caps are made from (Cutter::make_caps) ---------------------------

// An in-plane edge a cap runs along, from -> to as the front cap runs.
struct CapEdge {
  Index from, to;
  Index from_slot, to_slot;  // their plane slots
  std::array<Index, 2> material;
  std::array<Vec2, 2> uv;  // the walls' texture coordinates at from and to, when the mesh has UVs
  bool used = false;
};

// The cap edges leaving each plane slot (compressed rows; the walk takes
// them in order, a cursor skipping the used ones), and the chain being walked.
struct CapEdgeWalk {
  static constexpr std::uint32_t kNoEdge = ~0u;
  struct SlotState {
    std::uint32_t out_start = 0, cursor = 0;
    int balance = 0;                                // out minus in
    std::uint32_t position_in_chain = kNotInChain;  // where the walk passed it
  };
  CapEdgeWalk(Scratch<CapEdge>& cap_edges, Index plane_slots, std::pmr::memory_resource* arena);
  /// The next unused cap edge leaving `slot`, or kNoEdge.
  std::uint32_t next_edge(Index slot);

  Scratch<CapEdge>& edges;
  Scratch<SlotState> slots;
  Scratch<std::uint32_t> out_edge;
  Scratch<Index> chain;       // vertex ids
  Scratch<Index> chain_slot;  // their plane slots
};

// The closed loops found, with per loop the materials (back, front) of a wall it borders.
struct CapLoops {
  Scratch<detail::CapLoop> loops;
  Scratch<std::array<Index, 2>> material;
};

// A chain of cap edges that does not close (yet: bridge_gaps may join it).
struct OpenCapChain {
  std::vector<Index> vertices;
  std::array<Index, 2> material;
  Vec2 first_uv;  // the walls' texture coordinates at vertices[0]
};

class Cutter {
 public:
  // The edge maps start empty: split_faces sizes them once it has counted
  // the straddling faces.
  Cutter(const PolygonMesh& mesh, const CutPlane& plane, const CutOptions& options)
      : mesh_(mesh),
        plane_(plane),
        options_(options),
        frame_(plane_axes(plane)),
        cut_vertex_of_edge_(0, &arena_),
        in_plane_edges_(0, &arena_) {}

  CutResult run();

 private:
  // --- stage 1: classify vertices ---------------------------------------------
  void classify_vertices();
  // --- stage 2: classify faces, split straddling ones --------------------------
  void split_faces();
  template <bool kTriangles>
  void classify_faces(Scratch<Index>& straddling, std::size_t& straddling_corners);
  void split_polygon(Index face, const AugmentedCorner* corners, std::size_t count);
  void split_triangle(Index face, const AugmentedCorner* corners);
  AugmentedCorner cut_corner(const AugmentedCorner& a, const AugmentedCorner& b);
  void split_simple(Index face, const Scratch<AugmentedCorner>& loop);
  /// Appends the loop's corners on `side` (and on the plane) to the piece arrays; returns where they start.
  std::uint32_t append_piece_corners(const AugmentedCorner* loop, std::size_t count, int side);
  Index cut_vertex(Index a, Index b, double t_lo);
  void record_in_plane_edges(const AugmentedCorner* loop, std::size_t count, int side, Index material);
  // --- stage 3: intersection curves --------------------------------------------
  void build_curves();
  void classify_curves_against_rectangle();
  void assign_regions();
  // --- stage 4: caps -------------------------------------------------------------
  void make_caps();
  Scratch<CapEdge> collect_cap_edges();
  void walk_cap_edges(CapEdgeWalk& walk, Index from, Index from_slot, CapLoops& caps, std::vector<OpenCapChain>& open);
  void add_cap_loop(CapLoops& caps, const Index* verts, std::size_t count, const std::array<Index, 2>& material,
                    const Vec2& anchor_uv, bool distinct_vertices = false);
  void bridge_gaps(std::vector<OpenCapChain>& chains, CapLoops& caps);
  void report_open_chain(const std::vector<Index>& chain);
  [[nodiscard]] double wall_texture_scale(const Scratch<CapEdge>& edges) const;
  void triangulate_cap_loops(const CapLoops& caps);
  // --- stage 5: output -----------------------------------------------------------
  template <class Visit>
  void for_each_output_face(bool counting, bool with_cap_uvs, Visit&& visit);
  void assemble(CutResult& result);

  [[nodiscard]] Vec3 position_of(Index id) const {
    if (id < vertex_count_) {
      const Vec3& p = mesh_.position(id);
      return sign_[id] == 0 ? p - distance(id) * frame_.normal : p;  // snapped onto the plane
    }
    return extra_position_[id - vertex_count_];
  }
  // Recomputed rather than stored: only the few vertices near the cut need
  // it, and an array per vertex would double the classification's memory traffic.
  [[nodiscard]] double distance(Index v) const { return glm::dot(mesh_.position(v) - frame_.origin, frame_.normal); }
  [[nodiscard]] int sign_of(Index id) const { return id < vertex_count_ ? sign_[id] : 0; }
  /// kNone for ids off the plane.
  [[nodiscard]] Index plane_slot(Index id) const {
    if (id >= vertex_count_) return plane_originals_ + (id - vertex_count_);
    if (sign_[id] != 0) return kNone;
    return *plane_slot_of_original_.find(id);
  }
  [[nodiscard]] Index curve_of(Index id) const {
    const Index slot = plane_slot(id);
    return slot < curve_of_slot_.size() ? curve_of_slot_[slot] : kNone;
  }
  [[nodiscard]] bool on_inside_curve(Index id) const {
    const Index c = curve_of(id);
    return c != kNone && curve_status_[c] == CurveStatus::inside;
  }
  [[nodiscard]] Index region_node(Index id, int side) const {
    if (!on_inside_curve(id)) return id;
    return total_ids_ + 2 * plane_slot(id) + static_cast<Index>(side);
  }
  [[nodiscard]] bool piece_is_cut(const Piece& p) const {
    for (std::uint32_t c = p.start; c < p.end; ++c)
      if (on_inside_curve(piece_vertex_[c])) return true;
    return false;
  }

  // Every scratch array of the cut comes from this arena, which frees them
  // all at once when the cut ends; a small cut fits in its inline buffer and
  // makes no heap allocation for its scratch at all.
  detail::ScratchArena arena_;

  const PolygonMesh& mesh_;
  const CutPlane& plane_;
  const CutOptions& options_;
  PlaneAxes frame_;  // (right, up, normal): caps are triangulated and textured in (right, up)
  Index vertex_count_ = 0;
  double diagonal_ = 0.0;  // of the input's bounding box
  Index total_ids_ = 0;  // original vertices + cut vertices (after splitting)
  CutReport report_;

  Scratch<std::int8_t> sign_{&arena_};

  // Per input face: kBackSide / kFrontSide, or kSplit.
  static constexpr std::uint8_t kSplit = 2;
  Scratch<std::uint8_t> face_class_{&arena_};
  std::array<std::size_t, 2> whole_faces_{0, 0}, whole_corners_{0, 0};  // unsplit faces by class
  Scratch<Piece> pieces_{&arena_};
  Scratch<Index> piece_vertex_{&arena_};
  Scratch<Vec2> piece_uv_{&arena_};  // only when the mesh has UVs
  const bool has_uvs_ = mesh_.has_uvs();
  Scratch<AugmentedCorner> scratch_{&arena_};

  detail::FlatKeyMap<Index> cut_vertex_of_edge_;
  Scratch<Vec3> extra_position_{&arena_};  // cut vertices, then cap crossing points
  detail::FlatKeyMap<InPlaneEdge> in_plane_edges_;

  // Ids on the plane get dense "plane slots", so per-curve-vertex arrays are
  // sized by the cut, not by the mesh: the original vertices snapped onto the
  // plane first (few, so hashed), then the cut vertices (by id).
  Index plane_originals_ = 0;
  Scratch<Index> plane_original_ids_{&arena_};
  detail::FlatKeyMap<Index> plane_slot_of_original_{0, &arena_};
  Index plane_slots_ = 0;  // originals on the plane + cut vertices (fixed after splitting)

  // Curves: connected components of edges where the surface passes the plane.
  Scratch<Index> curve_of_slot_{&arena_};   // by plane slot, kNone off curves (bounded planes only)
  Scratch<Index> curve_vertices_{&arena_};  // the vertex ids of all curves (bounded planes only)
  Scratch<CurveStatus> curve_status_{&arena_};

  // Bounded planes: which side each surface region goes to.
  Scratch<int> region_side_{&arena_};  // by union-find root
  std::optional<UnionFind> regions_;

  // The front's cap polygons (the back's are the same, reversed), and per
  // side (kBackSide, kFrontSide) the material of each loop.
  detail::CapFaces caps_{&arena_};
  std::array<Scratch<Index>, 2> cap_loop_material_{Scratch<Index>(&arena_), Scratch<Index>(&arena_)};
  // Cap texture coordinates: per loop, a point of it in the plane and the
  // walls' coordinates there; around it the plane coordinates at the walls'
  // scale (the same on both sides, so the back cap mirrors the front's).
  struct CapAnchor {
    Vec2 point, uv;
  };
  Scratch<CapAnchor> cap_loop_anchor_{&arena_};
  double cap_uv_scale_ = 1.0;
};

void Cutter::classify_vertices() {
  vertex_count_ = static_cast<Index>(mesh_.vertex_count());
  const Aabb box = mesh_.bounding_box();
  if (!(options_.plane_tolerance >= 0.0) || !std::isfinite(options_.plane_tolerance))
    throw std::invalid_argument("cut plane tolerance must be finite and non-negative");
  diagonal_ = box.diagonal();
  if (!(options_.gap_tolerance >= 0.0) || !std::isfinite(options_.gap_tolerance))
    throw std::invalid_argument("cut gap tolerance must be finite and non-negative");
  const double eps = options_.plane_tolerance * diagonal_;
  sign_.resize(vertex_count_);
  const Vec3 n = frame_.normal, o = frame_.origin;
  // Branch-free but for the rare vertex on the plane; a non-finite distance
  // (NaN or infinite coordinates) fails `finite` and is named after the loop.
  // Through local pointers: a byte store may alias anything, so through the
  // members every iteration would reload them.
  const Vec3* position = mesh_.positions().data();
  std::int8_t* sign = sign_.data();
  bool finite = true;
  for (Index v = 0, count = vertex_count_; v < count; ++v) {
    const double d = glm::dot(position[v] - o, n);
    finite &= std::abs(d) <= std::numeric_limits<double>::max();
    const int s = (d > eps) - (d < -eps);
    sign[v] = static_cast<std::int8_t>(s);
    if (s == 0) [[unlikely]] {
      report_.snapped_vertices += d != 0.0;
      plane_slot_of_original_[v] = plane_originals_++;
      plane_original_ids_.push_back(v);
    }
  }
  if (!finite)
    for (Index v = 0; v < vertex_count_; ++v)
      if (!std::isfinite(distance(v)))
        throw std::invalid_argument("cannot cut: vertex " + std::to_string(v) + " has non-finite coordinates");
}

// t_lo: where the plane crosses the edge, from its lower id (so both faces of
// the edge compute the same point).
Index Cutter::cut_vertex(Index a, Index b, double t_lo) {
  auto [id, inserted] = cut_vertex_of_edge_.try_emplace(edge_key(a, b), vertex_count_ + Index(extra_position_.size()));
  if (inserted) {
    const Vec3& p = mesh_.position(std::min(a, b));
    const Vec3& q = mesh_.position(std::max(a, b));
    Vec3 x = p + t_lo * (q - p);
    x -= glm::dot(x - frame_.origin, frame_.normal) * frame_.normal;  // onto the plane, against rounding
    extra_position_.push_back(x);
  }
  return id;
}

void Cutter::record_in_plane_edges(const AugmentedCorner* loop, std::size_t count, int side, Index material) {
  for (std::size_t i = 0; i < count; ++i) {
    const AugmentedCorner& a = loop[i];
    const AugmentedCorner& b = loop[(i + 1) % count];
    if (a.sign != 0 || b.sign != 0 || a.vertex == b.vertex) continue;
    InPlaneEdge& e = in_plane_edges_[edge_key(a.vertex, b.vertex)];
    if (has_uvs_) e.note_uvs(a.vertex, b.vertex, a.uv, b.uv);
    ++e.uses[side][a.vertex < b.vertex ? 0 : 1];
    if (e.material[side] == kNone) e.material[side] = material;
  }
}

std::uint32_t Cutter::append_piece_corners(const AugmentedCorner* loop, std::size_t count, int side) {
  const int excluded = side == kFrontSide ? -1 : 1;
  const auto start = static_cast<std::uint32_t>(piece_vertex_.size());
  for (std::size_t i = 0; i < count; ++i)
    if (loop[i].sign != excluded) {
      piece_vertex_.push_back(loop[i].vertex);
      if (has_uvs_) piece_uv_.push_back(loop[i].uv);
    }
  return start;
}

void Cutter::split_simple(Index face, const Scratch<AugmentedCorner>& loop) {
  const Index material = mesh_.face_material(face);
  for (int side : {kFrontSide, kBackSide}) {
    const std::uint32_t start = append_piece_corners(loop.data(), loop.size(), side);
    const auto end = static_cast<std::uint32_t>(piece_vertex_.size());
    if (end - start < 3) {
      piece_vertex_.resize(start);
      if (has_uvs_) piece_uv_.resize(start);
      continue;
    }
    pieces_.push_back({face, start, end, side});
    for (std::uint32_t i = start; i < end; ++i) {
      const Index a = piece_vertex_[i], b = piece_vertex_[i + 1 < end ? i + 1 : start];
      if (sign_of(a) != 0 || sign_of(b) != 0 || a == b) continue;
      InPlaneEdge& e = in_plane_edges_[edge_key(a, b)];
      if (has_uvs_) e.note_uvs(a, b, piece_uv_[i], piece_uv_[i + 1 < end ? i + 1 : start]);
      ++e.uses[side][a < b ? 0 : 1];
      if (e.material[side] == kNone) e.material[side] = material;
    }
  }
}

AugmentedCorner Cutter::cut_corner(const AugmentedCorner& a, const AugmentedCorner& b) {
  // The parameter from the lower id, as cut_vertex places the point.
  const Index lo = std::min(a.vertex, b.vertex);
  const double d_lo = distance(lo);
  const double t_lo = d_lo / (d_lo - distance(std::max(a.vertex, b.vertex)));
  const double t = lo == a.vertex ? t_lo : 1.0 - t_lo;
  return {cut_vertex(a.vertex, b.vertex, t_lo), 0, a.uv + t * (b.uv - a.uv)};
}

void Cutter::split_polygon(Index face, const AugmentedCorner* corners, std::size_t count) {
  // Insert one cut vertex on every edge whose ends lie on opposite sides.
  scratch_.clear();
  for (std::size_t i = 0; i < count; ++i) {
    const AugmentedCorner& a = corners[i];
    const AugmentedCorner& b = corners[(i + 1) % count];
    scratch_.push_back(a);
    if (a.sign * b.sign < 0) scratch_.push_back(cut_corner(a, b));
  }
  split_simple(face, scratch_);
}

// The common case, a triangle with no corner on the plane, without the
// general path's scans: one corner alone on its side, two cut vertices x (on
// the edge leaving it) and y (on the edge arriving at it), a triangle piece
// (lone corner, x, y) and a quad piece, and one in-plane edge, x -> y on the
// lone corner's side and y -> x on the other. Pieces come out exactly as
// split_polygon would make them.
void Cutter::split_triangle(Index face, const AugmentedCorner* c) {
  const int k = c[0].sign == c[1].sign ? 2 : (c[0].sign == c[2].sign ? 1 : 0);  // the lone corner
  const AugmentedCorner x = cut_corner(c[k], c[(k + 1) % 3]), y = cut_corner(c[(k + 2) % 3], c[k]);
  // The loop from corner 0 with the cut vertices in place.
  AugmentedCorner loop[5];
  std::size_t n = 0;
  for (int i = 0; i < 3; ++i) {
    if (i == k) loop[n++] = y;  // y sits just before the lone corner
    loop[n++] = c[i];
    if (i == k) loop[n++] = x;
  }
  // Corner 0 being the lone one puts y last: rotate it there.
  if (k == 0) std::rotate(loop, loop + 1, loop + 5);
  const int lone_side = c[k].sign > 0 ? kFrontSide : kBackSide;
  for (int side : {kFrontSide, kBackSide}) {
    const std::uint32_t start = append_piece_corners(loop, 5, side);
    pieces_.push_back({face, start, static_cast<std::uint32_t>(piece_vertex_.size()), side});
  }
  const Index material = mesh_.face_material(face);
  InPlaneEdge& e = in_plane_edges_[edge_key(x.vertex, y.vertex)];
  if (has_uvs_) e.note_uvs(x.vertex, y.vertex, x.uv, y.uv);
  ++e.uses[lone_side][x.vertex < y.vertex ? 0 : 1];
  ++e.uses[1 - lone_side][y.vertex < x.vertex ? 0 : 1];
  for (int side : {kFrontSide, kBackSide})
    if (e.material[side] == kNone) e.material[side] = material;
}

// Sorts every face to its side and lists the straddling ones. The loop runs
// over every face, so it is kept to the sign test; for an all-triangle mesh
// (the common input) the corners are read three at a time without the face
// offsets.
template <bool kTriangles>
void Cutter::classify_faces(Scratch<Index>& straddling, std::size_t& straddling_corners) {
  const auto face_count = static_cast<Index>(mesh_.face_count());
  const Index* corner_vertex = mesh_.corner_vertices().data();
  // Unsplit faces per side, counted in locals.
  std::size_t front_faces = 0, front_corners = 0, all_faces = 0, all_corners = 0;
  for (Index f = 0; f < face_count; ++f) {
    std::span<const Index> verts;
    if constexpr (kTriangles)
      verts = {corner_vertex + 3 * std::size_t(f), 3};
    else
      verts = mesh_.face(f);
    // Bit 0: a corner behind, bit 1: on the plane, bit 2: in front.
    unsigned seen = 0;
    if constexpr (kTriangles)
      seen = (1u << (sign_[verts[0]] + 1)) | (1u << (sign_[verts[1]] + 1)) | (1u << (sign_[verts[2]] + 1));
    else
      for (Index v : verts) seen |= 1u << (sign_[v] + 1);
    const bool front = seen & 4u, back = seen & 1u;
    if (front && back) {
      face_class_[f] = kSplit;
      straddling.push_back(f);
      straddling_corners += verts.size();
      continue;
    }
    int side;
    if (front)
      side = kFrontSide;
    else if (back)
      side = kBackSide;
    else {
      // In the plane: it faces away from the part behind it, so it closes that part.
      ++report_.in_plane_faces;
      side = glm::dot(newell_vector(mesh_, f), frame_.normal) < 0.0 ? kFrontSide : kBackSide;
    }
    face_class_[f] = static_cast<std::uint8_t>(side);
    front_faces += side;  // kFrontSide == 1
    front_corners += side * verts.size();
    all_corners += verts.size();
    ++all_faces;
    if ((seen & 2u) && std::count_if(verts.begin(), verts.end(), [&](Index v) { return sign_[v] == 0; }) >= 2) {
      scratch_.clear();
      const Vec2* uv = has_uvs_ ? &mesh_.corner_uvs()[mesh_.first_corner(f)] : nullptr;
      for (std::size_t i = 0; i < verts.size(); ++i) scratch_.push_back({verts[i], sign_[verts[i]], uv ? uv[i] : Vec2(0.0)});
      record_in_plane_edges(scratch_.data(), scratch_.size(), side, mesh_.face_material(f));
    }
  }
  whole_faces_ = {all_faces - front_faces, front_faces};
  whole_corners_ = {all_corners - front_corners, front_corners};
}

void Cutter::split_faces() {
  face_class_.resize(mesh_.face_count());
  Scratch<Index> straddling(&arena_);
  straddling.reserve(expected_cut_edges(mesh_));
  std::size_t straddling_corners = 0;
  if (mesh_.corner_vertices().size() == 3 * mesh_.face_count())  // every face has at least 3
    classify_faces<true>(straddling, straddling_corners);
  else
    classify_faces<false>(straddling, straddling_corners);

  // Now the work is known: each straddling face crosses the plane on about
  // two edges, each edge shared by two faces, and makes two pieces with two
  // corners more than it had. Sized for that, the maps and arrays do not grow
  // (non-convex faces may still make them).
  const std::size_t n = straddling.size();
  cut_vertex_of_edge_.reserve(n);
  in_plane_edges_.reserve(in_plane_edges_.size() + n);
  pieces_.reserve(2 * n);
  piece_vertex_.reserve(straddling_corners + 4 * n);
  if (has_uvs_) piece_uv_.reserve(straddling_corners + 4 * n);
  extra_position_.reserve(n + 8);

  const auto& uvs = mesh_.corner_uvs();
  Scratch<AugmentedCorner> corners(&arena_);
  Scratch<AugmentedCorner> triangle(3, &arena_);
  std::vector<Vec2> projected;
  for (Index f : straddling) {
    const auto verts = mesh_.face(f);
    const std::size_t base = mesh_.first_corner(f);
    if (verts.size() == 3 && sign_[verts[0]] != 0 && sign_[verts[1]] != 0 && sign_[verts[2]] != 0) {
      AugmentedCorner t[3];
      for (int i = 0; i < 3; ++i) t[i] = {verts[i], sign_[verts[i]], has_uvs_ ? uvs[base + i] : Vec2(0.0)};
      split_triangle(f, t);
      continue;
    }
    corners.clear();
    for (std::size_t i = 0; i < verts.size(); ++i)
      corners.push_back({verts[i], sign_[verts[i]], has_uvs_ ? uvs[base + i] : Vec2(0.0)});

    // A convex face is crossed once: two sign changes. A non-convex one may be
    // crossed several times; triangulate it first so every piece is simple.
    int changes = 0, last = 0, first = 0;
    for (const auto& c : corners) {
      if (c.sign == 0) continue;
      if (first == 0) first = c.sign;
      if (last != 0 && c.sign != last) ++changes;
      last = c.sign;
    }
    if (last != first) ++changes;
    if (changes <= 2) {
      split_polygon(f, corners.data(), corners.size());
      continue;
    }
    // Projected along its own normal, about its first vertex (precision far
    // from the origin). A face with no area gets a fan: nothing to preserve.
    std::vector<std::array<std::uint32_t, 3>> triangles;
    const Vec3 nf = newell_vector(mesh_, f);
    const double nf_len = glm::length(nf);
    if (nf_len > 0.0 && std::isfinite(nf_len)) {
      const Vec3 nu = nf / nf_len;
      const Vec3 u = glm::normalize(glm::cross(nu, std::abs(nu.x) > 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0)));
      const Vec3 w = glm::cross(nu, u);
      const Vec3 o = mesh_.position(verts[0]);
      projected.clear();
      for (Index v : verts) projected.emplace_back(glm::dot(mesh_.position(v) - o, u), glm::dot(mesh_.position(v) - o, w));
      triangles = detail::triangulate_polygon(projected);
    }
    if (triangles.empty())  // not simple: a fan is the best guess
      for (std::uint32_t i = 1; i + 1 < verts.size(); ++i) triangles.push_back({0, i, i + 1});
    for (const auto& t : triangles) {
      for (int k = 0; k < 3; ++k) triangle[k] = corners[t[k]];
      split_polygon(f, triangle.data(), 3);
    }
  }
  total_ids_ = vertex_count_ + static_cast<Index>(extra_position_.size());
  plane_slots_ = plane_originals_ + static_cast<Index>(extra_position_.size());
}

void Cutter::build_curves() {
  // An in-plane edge used on both sides is where the surface passes through.
  UnionFind uf(plane_slots_, &arena_);
  Scratch<std::uint8_t> on_curve(plane_slots_, 0, &arena_);
  in_plane_edges_.for_each([&](std::uint64_t key, const InPlaneEdge& e) {
    const bool front = e.uses[kFrontSide][0] + e.uses[kFrontSide][1] > 0;
    const bool back = e.uses[kBackSide][0] + e.uses[kBackSide][1] > 0;
    if (!front || !back) return;
    const Index a = plane_slot(static_cast<Index>(key >> 32)), b = plane_slot(static_cast<Index>(key & 0xffffffffu));
    uf.unite(a, b);
    on_curve[a] = on_curve[b] = 1;
  });
  if (!plane_.rectangle) {
    // Every curve is cut: only their number is wanted (the report's).
    for (Index s = 0; s < plane_slots_; ++s)
      if (on_curve[s] && uf.find(s) == s) curve_status_.push_back(CurveStatus::inside);
    return;
  }
  curve_of_slot_.assign(plane_slots_, kNone);
  Scratch<Index> curve_of_root(plane_slots_, kNone, &arena_);
  for (Index s = 0; s < plane_slots_; ++s) {
    if (!on_curve[s]) continue;
    const Index root = uf.find(s);
    if (curve_of_root[root] == kNone) {
      curve_of_root[root] = static_cast<Index>(curve_status_.size());
      curve_status_.push_back(CurveStatus::inside);
    }
    curve_of_slot_[s] = curve_of_root[root];
    curve_vertices_.push_back(s < plane_originals_ ? plane_original_ids_[s] : vertex_count_ + (s - plane_originals_));
  }
  classify_curves_against_rectangle();
}

void Cutter::classify_curves_against_rectangle() {
  const double hw = plane_.rectangle->half_width, hh = plane_.rectangle->half_height;
  // A loop drawn on the rectangle's border counts as inside.
  const double slack = 1e-9 * std::max(hw, hh);
  Scratch<std::uint8_t> touches_inside(curve_status_.size(), 0, &arena_), touches_outside(curve_status_.size(), 0, &arena_);
  auto is_inside = [&](const Vec2& q) { return std::abs(q.x) <= hw + slack && std::abs(q.y) <= hh + slack; };
  in_plane_edges_.for_each([&](std::uint64_t key, const InPlaneEdge&) {
    const Index a = static_cast<Index>(key >> 32), b = static_cast<Index>(key & 0xffffffffu);
    const Index c = curve_of(a);
    if (c == kNone || curve_of(b) != c) return;
    const Vec2 pa = frame_.to_2d(position_of(a)), pb = frame_.to_2d(position_of(b));
    const bool ia = is_inside(pa), ib = is_inside(pb);
    if (!ia || !ib) touches_outside[c] = 1;
    if (ia || ib || segment_meets_rectangle(pa, pb, hw, hh)) touches_inside[c] = 1;
  });
  for (std::size_t c = 0; c < curve_status_.size(); ++c)
    curve_status_[c] = !touches_inside[c]  ? CurveStatus::outside
                       : touches_outside[c] ? CurveStatus::crossing
                                            : CurveStatus::inside;
}

// Bounded planes only: the surface is cut along the inside curves and
// nowhere else, so each connected region goes to one side as a whole.
// Region nodes are vertex ids, except that a vertex on an inside curve is
// doubled, one node per side, which is what severs the surface there.
void Cutter::assign_regions() {
  const std::size_t face_count = mesh_.face_count();
  // Each round either settles or demotes a curve, so this ends.
  while (true) {
    regions_.emplace(total_ids_ + 2 * plane_slots_, &arena_);
    UnionFind& uf = *regions_;
    Scratch<double> distance_sum(uf.parent.size(), 0.0, &arena_);
    auto unite_face = [&](const Index* verts, std::size_t count, int side) {
      const Index first = region_node(verts[0], side);
      for (std::size_t i = 1; i < count; ++i) uf.unite(first, region_node(verts[i], side));
    };
    std::size_t piece = 0;
    for (Index f = 0; f < face_count; ++f) {
      const auto verts = mesh_.face(f);
      if (face_class_[f] != kSplit) {
        unite_face(verts.data(), verts.size(), face_class_[f]);
        continue;
      }
      const std::size_t first_piece = piece;
      bool cut = false;
      for (; piece < pieces_.size() && pieces_[piece].face == f; ++piece) cut |= piece_is_cut(pieces_[piece]);
      for (std::size_t p = first_piece; p < piece; ++p)
        unite_face(&piece_vertex_[pieces_[p].start], pieces_[p].end - pieces_[p].start, pieces_[p].side);
      if (!cut && piece > first_piece) uf.unite(region_node(verts[0], pieces_[first_piece].side),
                                                region_node(piece_vertex_[pieces_[first_piece].start], pieces_[first_piece].side));
    }
    // Untouched regions go where their vertices lie on average.
    for (Index f = 0; f < face_count; ++f)
      for (Index v : mesh_.face(f)) distance_sum[uf.find(v)] += distance(v);
    Scratch<std::uint8_t> votes(uf.parent.size(), 0, &arena_);
    for (Index v : curve_vertices_) {
      if (!on_inside_curve(v)) continue;
      for (int side : {kBackSide, kFrontSide}) votes[uf.find(region_node(v, side))] |= std::uint8_t(1u << side);
    }
    // A curve whose two sides stay connected (one arm of a ring) separates
    // nothing: leave it uncut and try again without it.
    bool demoted = false;
    for (Index v : curve_vertices_) {
      if (!on_inside_curve(v)) continue;
      const Index c = curve_of(v);
      if (votes[uf.find(region_node(v, kFrontSide))] == 3 || votes[uf.find(region_node(v, kBackSide))] == 3) {
        curve_status_[c] = CurveStatus::not_separating;
        demoted = true;
      }
    }
    if (demoted) continue;
    region_side_.assign(uf.parent.size(), kBackSide);
    for (Index r = 0; r < uf.parent.size(); ++r) {
      if (uf.find(r) != r) continue;
      if (votes[r] == 0)
        region_side_[r] = distance_sum[r] > 0.0 ? kFrontSide : kBackSide;
      else
        region_side_[r] = votes[r] == 2 ? kFrontSide : kBackSide;
    }
    return;
  }
}

// Cap edges: in-plane edges used unevenly on the front while balanced over
// both sides, i.e. closed before the cut; the back then uses them exactly
// the other way. Each is listed as the front cap runs (against the front
// faces), as often as the front's uses are out of balance.
Scratch<CapEdge> Cutter::collect_cap_edges() {
  const int side = kFrontSide;
  const bool bounded = plane_.rectangle.has_value();
  Scratch<CapEdge> edges(&arena_);
  edges.reserve(in_plane_edges_.size());
  in_plane_edges_.for_each([&](std::uint64_t key, const InPlaneEdge& e) {
    const Index a = static_cast<Index>(key >> 32), b = static_cast<Index>(key & 0xffffffffu);
    // (An infinite plane cuts every curve, and a cap edge, used on both
    // sides, lies on one; bounded planes keep the curves wholly inside.)
    if (bounded && !on_inside_curve(a)) return;
    const int total = e.uses[0][0] + e.uses[1][0] - e.uses[0][1] - e.uses[1][1];
    const int net = e.uses[side][0] - e.uses[side][1];
    if (total != 0 || net == 0) return;
    const Index sa = plane_slot(a), sb = plane_slot(b);
    for (int k = 0; k < std::abs(net); ++k) {
      if (net > 0)  // lower id first in e.uv
        edges.push_back({b, a, sb, sa, e.material, {e.uv[1], e.uv[0]}});
      else
        edges.push_back({a, b, sa, sb, e.material, e.uv});
    }
  });
  return edges;
}

// The cap edges leaving each plane slot, as compressed rows, with each
// slot's balance (out minus in: open chains start where it is positive).
CapEdgeWalk::CapEdgeWalk(Scratch<CapEdge>& cap_edges, Index plane_slots, std::pmr::memory_resource* arena)
    : edges(cap_edges), slots(plane_slots + 1, arena), out_edge(cap_edges.size(), arena), chain(arena),
      chain_slot(arena) {
  for (const CapEdge& e : edges) {
    ++slots[e.from_slot + 1].out_start;
    ++slots[e.from_slot].balance;
    --slots[e.to_slot].balance;
  }
  for (Index s = 0; s < plane_slots; ++s) slots[s + 1].out_start += slots[s].out_start;
  for (Index s = 0; s < plane_slots; ++s) slots[s].cursor = slots[s].out_start;
  for (std::uint32_t e = 0; e < edges.size(); ++e) out_edge[slots[edges[e].from_slot].cursor++] = e;
  for (Index s = 0; s < plane_slots; ++s) slots[s].cursor = slots[s].out_start;
  chain.reserve(edges.size() + 1);
  chain_slot.reserve(edges.size() + 1);
}

std::uint32_t CapEdgeWalk::next_edge(Index slot) {
  for (std::uint32_t& c = slots[slot].cursor; c < slots[slot + 1].out_start; ++c)
    if (!edges[out_edge[c]].used) return out_edge[c];
  return kNoEdge;
}

// A closed loop of cap vertices (in the plane's coordinates) for the caps;
// anchor_uv: the walls' texture coordinates at its first vertex.
void Cutter::add_cap_loop(CapLoops& caps, const Index* verts, std::size_t count, const std::array<Index, 2>& material,
                          const Vec2& anchor_uv, bool distinct_vertices) {
  if (count < 3) return;  // there and back along one edge: encloses nothing
  detail::CapLoop loop{Scratch<Index>(verts, verts + count, &arena_), Scratch<Vec2>(count, &arena_), distinct_vertices};
  for (std::size_t i = 0; i < count; ++i) loop.points[i] = frame_.to_2d(position_of(verts[i]));
  cap_loop_anchor_.push_back({loop.points[0], anchor_uv});
  caps.loops.push_back(std::move(loop));
  caps.material.push_back(material);
}

// Walks unused edges from `from` until stuck. Whenever the walk comes back
// to a vertex it passed, the part in between is a closed loop and is cut
// out, so loops touching at a vertex (or a fin on a loop) stay separate.
// What is left when the walk is stuck, if more than a vertex, is an open
// chain. Every cap vertex is on an inside curve, so plane slots index it.
void Cutter::walk_cap_edges(CapEdgeWalk& walk, Index from, Index from_slot, CapLoops& caps,
                            std::vector<OpenCapChain>& open) {
  auto& chain = walk.chain;
  auto& chain_slot = walk.chain_slot;
  auto& slots = walk.slots;
  chain.assign(1, from);
  chain_slot.assign(1, from_slot);
  slots[from_slot].position_in_chain = 0;
  std::array<Index, 2> first_material{kNone, kNone};
  Vec2 first_uv(0.0);
  for (std::uint32_t e = walk.next_edge(from_slot); e != CapEdgeWalk::kNoEdge; e = walk.next_edge(chain_slot.back())) {
    CapEdge& edge = walk.edges[e];
    edge.used = true;
    if (first_material[0] == kNone && first_material[1] == kNone) first_material = edge.material;
    if (chain.size() == 1) first_uv = edge.uv[0];
    std::uint32_t& at = slots[edge.to_slot].position_in_chain;
    if (at == kNotInChain) {
      at = static_cast<std::uint32_t>(chain.size());
      chain.push_back(edge.to);
      chain_slot.push_back(edge.to_slot);
      continue;
    }
    const std::size_t i = at;
    // From a vertex back to it, none twice; e arrives at its first vertex.
    add_cap_loop(caps, &chain[i], chain.size() - i, edge.material, edge.uv[1], true);
    for (std::size_t k = i + 1; k < chain.size(); ++k) slots[chain_slot[k]].position_in_chain = kNotInChain;
    chain.resize(i + 1);
    chain_slot.resize(i + 1);
  }
  for (Index s : chain_slot) slots[s].position_in_chain = kNotInChain;
  if (chain.size() > 1) open.push_back({std::vector<Index>(chain.begin(), chain.end()), first_material, first_uv});
}

// Unwelded input leaves chains that end where another starts (or where
// they began): join ends closer than the gap tolerance, bridging the gap
// with a cap edge, and cap the loops that closes. Quadratic in the number
// of open chains, so skipped when there are very many.
void Cutter::bridge_gaps(std::vector<OpenCapChain>& chains, CapLoops& caps) {
  const double tol = options_.gap_tolerance * diagonal_;
  if (!(tol > 0.0) || chains.size() > 4096) return;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    auto& c = chains[i].vertices;
    bool joined = false;  // a walked chain has no vertex twice; joined to another, it may
    while (!c.empty()) {
      const Vec3 end = position_of(c.back());
      if (c.size() >= 3 && glm::length(position_of(c.front()) - end) <= tol) {
        ++report_.gaps_bridged;
        add_cap_loop(caps, c.data(), c.size(), chains[i].material, chains[i].first_uv, !joined);
        c.clear();
        break;
      }
      std::size_t best = chains.size();
      double best_d = tol;
      for (std::size_t j = 0; j < chains.size(); ++j) {
        if (j == i || chains[j].vertices.empty()) continue;
        const double d = glm::length(position_of(chains[j].vertices.front()) - end);
        if (d <= best_d) best = j, best_d = d;
      }
      if (best == chains.size()) break;
      ++report_.gaps_bridged;
      auto& next = chains[best].vertices;
      c.insert(c.end(), next.begin() + (next.front() == c.back() ? 1 : 0), next.end());
      joined = true;
      next.clear();
    }
  }
}

void Cutter::report_open_chain(const std::vector<Index>& chain) {
  OpenChain oc;
  for (Index v : chain) oc.points.push_back(position_of(v));
  for (std::size_t i = 1; i < oc.points.size(); ++i) oc.length += glm::length(oc.points[i] - oc.points[i - 1]);
  oc.gap = glm::length(oc.points.back() - oc.points.front());
  report_.open_chains.push_back(std::move(oc));
}

// The walls' texture scale along the cut (texture units per model unit),
// which the caps take: a tiled texture goes on at the walls' scale, and a
// palette (each face one texel, as many kit models are textured) gives
// each cap the plain colour of a wall it borders.
double Cutter::wall_texture_scale(const Scratch<CapEdge>& edges) const {
  double uv_length = 0.0, length = 0.0;
  for (const CapEdge& e : edges) {
    uv_length += glm::length(e.uv[1] - e.uv[0]);
    length += glm::length(position_of(e.to) - position_of(e.from));
  }
  return length > 0.0 && std::isfinite(uv_length / length) ? uv_length / length : 0.0;
}

// The loops run as the front cap must (against the front's faces); the
// back cap is the same polygons reversed, sharing any added points.
void Cutter::triangulate_cap_loops(const CapLoops& caps) {
  const Index first_new = vertex_count_ + static_cast<Index>(extra_position_.size());
  detail::CapFaces faces = detail::triangulate_caps(caps.loops, first_new, &arena_);
  for (const Vec2& q : faces.new_points) extra_position_.push_back(frame_.to_3d(q));
  report_.cap_crossings = faces.new_points.size();
  report_.cap_touching_points = faces.touching_points;
  report_.caps_front = report_.caps_back = faces.regions;
  report_.cap_faces_front = report_.cap_faces_back = faces.face_loop.size();
  caps_ = std::move(faces);
  for (int s : {kFrontSide, kBackSide}) {
    cap_loop_material_[s].clear();
    for (const auto& m : caps.material) cap_loop_material_[s].push_back(m[s]);
  }
}

// Loops are traced once, as the front cap runs, and both caps are made from
// the same loops, so they are mirror images and cancel exactly in any
// volume sum.
void Cutter::make_caps() {
  Scratch<CapEdge> edges = collect_cap_edges();
  if (edges.empty()) return;
  CapEdgeWalk walk(edges, plane_slots_, &arena_);
  CapLoops caps{Scratch<detail::CapLoop>(&arena_), Scratch<std::array<Index, 2>>(&arena_)};
  cap_loop_anchor_.clear();
  std::vector<OpenCapChain> open;
  // Open chains start where more cap edges leave a vertex than arrive; start
  // there first, so what is left is balanced and falls into closed loops.
  for (const CapEdge& e : edges)
    for (int& out_minus_in = walk.slots[e.from_slot].balance; out_minus_in > 0; --out_minus_in)
      walk_cap_edges(walk, e.from, e.from_slot, caps, open);
  for (const CapEdge& e : edges)
    if (!e.used) walk_cap_edges(walk, e.from, e.from_slot, caps, open);
  bridge_gaps(open, caps);
  for (const OpenCapChain& o : open)
    if (!o.vertices.empty()) report_open_chain(o.vertices);
  report_.loops_capped += caps.loops.size();
  if (caps.loops.empty()) return;
  if (has_uvs_) cap_uv_scale_ = wall_texture_scale(edges);
  triangulate_cap_loops(caps);
}

// Calls visit(side, vertex ids, uvs, count, material, source face, is cap)
// for every output face, in output order: input faces and their pieces, then
// the caps. `uvs` is null when the input has none (and for caps unless
// with_cap_uvs). Counting passes set report fields; others leave them.
template <class Visit>
void Cutter::for_each_output_face(bool counting, bool with_cap_uvs, Visit&& visit) {
  const bool bounded = plane_.rectangle.has_value();
  const bool has_uvs = mesh_.has_uvs();
  const auto& uvs = mesh_.corner_uvs();
  const std::vector<bool>* was_cap = options_.input_is_cap;
  auto side_of_region = [&](Index vertex, int side) {
    return bounded ? region_side_[regions_->find(region_node(vertex, side))] : side;
  };
  std::size_t piece = 0;
  for (Index f = 0; f < mesh_.face_count(); ++f) {
    const auto verts = mesh_.face(f);
    const Index material = mesh_.face_material(f);
    const bool cap = was_cap && (*was_cap)[f];
    const Vec2* face_uv = has_uvs ? &uvs[mesh_.first_corner(f)] : nullptr;
    if (face_class_[f] != kSplit) {
      visit(side_of_region(verts[0], face_class_[f]), verts.data(), face_uv, verts.size(), material, f, cap);
      continue;
    }
    const std::size_t first_piece = piece;
    bool cut = !bounded;
    for (; piece < pieces_.size() && pieces_[piece].face == f; ++piece) cut = cut || piece_is_cut(pieces_[piece]);
    if (!cut) {  // a bounded plane passing by: the face stays whole
      visit(side_of_region(verts[0], pieces_[first_piece].side), verts.data(), face_uv, verts.size(), material, f, cap);
      continue;
    }
    if (counting) {
      ++report_.split_faces;
      report_.split_pieces += piece - first_piece;
    }
    for (std::size_t p = first_piece; p < piece; ++p) {
      const Piece& pc = pieces_[p];
      const Index* pv = &piece_vertex_[pc.start];
      visit(side_of_region(pv[0], pc.side), pv, has_uvs ? &piece_uv_[pc.start] : nullptr, pc.end - pc.start, material,
            f, cap);
    }
  }
  Scratch<Vec2> cap_uv(&arena_);
  Scratch<Index> reversed(&arena_);
  const detail::CapFaces& caps = caps_;
  for (int side : {kBackSide, kFrontSide}) {
    for (std::size_t k = 0; k + 1 < caps.face_start.size(); ++k) {
      const Index* verts = &caps.corners[caps.face_start[k]];
      const std::size_t count = caps.face_start[k + 1] - caps.face_start[k];
      if (side == kBackSide) {  // the front's cap turned over
        reversed.assign(std::reverse_iterator(verts + count), std::reverse_iterator(verts));
        verts = reversed.data();
      }
      const bool make_uvs = has_uvs && with_cap_uvs;
      if (make_uvs) {
        const CapAnchor& anchor = cap_loop_anchor_[caps.face_loop[k]];
        cap_uv.clear();
        for (std::size_t i = 0; i < count; ++i)
          cap_uv.push_back(anchor.uv + cap_uv_scale_ * (frame_.to_2d(position_of(verts[i])) - anchor.point));
      }
      const Index material = cap_loop_material_[side][caps.face_loop[k]];
      visit(side, verts, make_uvs ? cap_uv.data() : nullptr, count, material == kNone ? 0 : material,
            CutResult::kCapFace, true);
    }
  }
}

// Writes both meshes in place into arrays sized exactly: fresh memory is
// the dominant cost of a large cut on virtual machines, and growing arrays
// would touch it twice. For an infinite plane the sizes follow from the
// classification; a bounded plane's regions decide sides face by face, so
// there a first pass counts. Vertices are numbered in order of first use.
void Cutter::assemble(CutResult& result) {
  const std::array<PolygonMesh*, 2> out{&result.back, &result.front};
  const std::array<std::vector<Index>*, 2> source{&result.back_source_face, &result.front_source_face};
  const std::array<std::vector<bool>*, 2> is_cap{&result.back_is_cap, &result.front_is_cap};
  std::array<std::size_t, 2> faces{0, 0}, corners{0, 0};
  bool counted = false;
  if (plane_.rectangle) {
    for_each_output_face(true, false, [&](int side, const Index*, const Vec2*, std::size_t count, Index, Index, bool) {
      ++faces[side];
      corners[side] += count;
    });
    counted = true;
  } else {
    for (int side : {kBackSide, kFrontSide}) {
      faces[side] = whole_faces_[side] + caps_.face_loop.size();
      corners[side] = whole_corners_[side] + caps_.corners.size();
    }
    for (const Piece& p : pieces_) ++faces[p.side], corners[p.side] += p.end - p.start;
  }

  std::array<PolygonMesh::BulkRows, 2> rows{};
  std::array<Index*, 2> source_row{};
  for (int side : {kBackSide, kFrontSide}) {
    rows[side] = out[side]->begin_bulk_write(0, faces[side], corners[side], mesh_.has_uvs());
    source[side]->resize(faces[side]);
    source_row[side] = source[side]->data();
    is_cap[side]->assign(faces[side], false);
  }
  const std::size_t all_ids = vertex_count_ + extra_position_.size();
  Scratch<std::array<Index, 2>> remap(all_ids, {kNone, kNone}, &arena_);  // id -> output vertex, per side
  std::array<Index, 2> vertices{0, 0};
  std::array<std::size_t, 2> face{0, 0}, corner{0, 0};
  for_each_output_face(!counted, true, [&](int side, const Index* verts, const Vec2* uv, std::size_t count,
                                           Index material, Index src, bool cap) {
    const PolygonMesh::BulkRows& r = rows[side];
    Index* c = r.corners + corner[side];
    for (std::size_t i = 0; i < count; ++i) {
      Index& id = remap[verts[i]][side];
      if (id == kNone) id = vertices[side]++;
      c[i] = id;
    }
    if (r.uvs)  // a loop, not std::copy: faces are a few corners, a memmove call costs more
      for (std::size_t i = 0; i < count; ++i) r.uvs[corner[side] + i] = uv[i];
    corner[side] += count;
    const std::size_t k = face[side]++;
    r.face_end[k] = static_cast<Index>(corner[side]);
    r.face_material[k] = material;
    source_row[side][k] = src;
    if (cap) (*is_cap[side])[k] = true;
  });
  for (int side : {kBackSide, kFrontSide}) {
    std::vector<Vec3>& positions = out[side]->positions();
    positions.resize(vertices[side]);
    for (Index id = 0; id < all_ids; ++id)
      if (remap[id][side] != kNone) positions[remap[id][side]] = position_of(id);
    out[side]->finish_bulk_write(PolygonMesh::BulkCheck::trusted);
  }
}

CutResult Cutter::run() {
  if (options_.input_is_cap && options_.input_is_cap->size() != mesh_.face_count())
    throw std::invalid_argument("CutOptions::input_is_cap has " + std::to_string(options_.input_is_cap->size()) +
                                " entries for a mesh of " + std::to_string(mesh_.face_count()) + " faces");
  // Both parts take the input's materials (caps take a bordering face's).
  CutResult result{.front = PolygonMesh(mesh_.materials()), .back = PolygonMesh(mesh_.materials())};
  // One clock reading between stages, and only for inputs large enough that
  // a reading is small beside a stage.
  const bool timed = mesh_.face_count() >= CutReport::kTimedStagesMinFaces;
  Clock::time_point t[5];
  auto mark = [&](int i) {
    if (timed) t[i] = Clock::now();
  };
  auto ms = [&](int from) { return std::chrono::duration<double, std::milli>(t[from + 1] - t[from]).count(); };
  const Clock::time_point start = Clock::now();
  t[0] = start;
  classify_vertices();
  mark(1);
  split_faces();
  build_curves();
  if (plane_.rectangle) assign_regions();
  mark(2);
  make_caps();
  mark(3);
  assemble(result);
  mark(4);
  if (timed) {
    report_.classify_ms = ms(0);
    report_.split_ms = ms(1);
    report_.cap_ms = ms(2);
    report_.assemble_ms = ms(3);
  }

  for (CurveStatus s : curve_status_) {
    report_.loops_cut += s == CurveStatus::inside;
    report_.loops_skipped += s == CurveStatus::crossing;
    report_.loops_outside += s == CurveStatus::outside;
    report_.loops_not_separating += s == CurveStatus::not_separating;
  }
  if (options_.count_boundary_edges) {
    report_.boundary_edges_before = build_edge_topology(mesh_).boundary_edge_count();
    report_.front_boundary_edges_after = build_edge_topology(result.front).boundary_edge_count();
    report_.back_boundary_edges_after = build_edge_topology(result.back).boundary_edge_count();
  }
  report_.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  result.report = std::move(report_);
  return result;
}

}  // namespace

CutReport& CutReport::operator+=(const CutReport& r) {
  loops_cut += r.loops_cut;
  loops_skipped += r.loops_skipped;
  loops_outside += r.loops_outside;
  loops_not_separating += r.loops_not_separating;
  loops_capped += r.loops_capped;
  caps_front += r.caps_front;
  caps_back += r.caps_back;
  cap_faces_front += r.cap_faces_front;
  cap_faces_back += r.cap_faces_back;
  open_chains.insert(open_chains.end(), r.open_chains.begin(), r.open_chains.end());
  gaps_bridged += r.gaps_bridged;
  cap_crossings += r.cap_crossings;
  cap_touching_points += r.cap_touching_points;
  split_faces += r.split_faces;
  split_pieces += r.split_pieces;
  snapped_vertices += r.snapped_vertices;
  in_plane_faces += r.in_plane_faces;
  boundary_edges_before += r.boundary_edges_before;
  front_boundary_edges_after += r.front_boundary_edges_after;
  back_boundary_edges_after += r.back_boundary_edges_after;
  classify_ms += r.classify_ms;
  split_ms += r.split_ms;
  cap_ms += r.cap_ms;
  assemble_ms += r.assemble_ms;
  total_ms += r.total_ms;
  return *this;
}

CutResult cut_by_plane(const PolygonMesh& mesh, const CutPlane& plane, const CutOptions& options) {
  return Cutter(mesh, plane, options).run();
}

}  // namespace tools
