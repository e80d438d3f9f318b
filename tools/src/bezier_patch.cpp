#include "tools/bezier_patch.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "tools/edge_topology.hpp"
#include "tools/polygon2d.hpp"

namespace tools {

namespace {

using Index = PolygonMesh::Index;
constexpr Index kNone = BezierDeformation::kNone;
using Clock = std::chrono::steady_clock;

// Corners are only looked for among vertices turning within this much of the
// fourth sharpest turn; among those, the most even split of the perimeter wins.
constexpr double kCornerAngleBand = 10.0 * std::numbers::pi / 180.0;

[[noreturn]] void refuse(Index face, const std::string& why) {
  throw DeformationError("cannot deform face " + std::to_string(face) + ": " + why);
}

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// One point of the region's outline as the patch sees it: a base vertex, or a
// point made on an outline edge (a triangle's fourth corner).
struct OutlinePoint {
  Vec3 position;
  Index vertex;  // output vertex index
  bool is_base;  // a vertex of the base mesh (else inserted on an outline edge)
};

// A point of a chain after the grid points were merged in, ordered by arc length.
struct ChainEntry {
  Index vertex;
  bool is_base;
};

using Frame = PlaneFrame;

// Picks four corners among the turning vertices (positions in the loop, in
// loop order, with their turning angles), for more than four of them.
std::array<std::size_t, 4> choose_corners(const std::vector<std::size_t>& turning, const std::vector<double>& turn,
                                          const std::vector<double>& arc, double perimeter) {
  std::vector<double> sorted(turn);
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  const double threshold = sorted[3] - kCornerAngleBand;
  std::vector<std::size_t> candidates;  // indices into `turning`
  for (std::size_t k = 0; k < turning.size(); ++k)
    if (turn[k] >= threshold) candidates.push_back(k);

  const std::size_t n = candidates.size();
  auto offset = [&](std::size_t from, std::size_t to) {  // arc length from candidate `from` to `to`, going forward
    double d = arc[turning[candidates[to]]] - arc[turning[candidates[from]]];
    return d < 0.0 ? d + perimeter : d;
  };
  std::array<std::size_t, 4> best{};
  double best_score = 1e300, best_turn = -1e300;
  for (std::size_t a = 0; a < n; ++a) {
    // Candidates after a in cyclic order have increasing offsets; pick for
    // each quarter of the perimeter the nearest one, keeping them in order.
    std::array<std::size_t, 4> pick{0, 0, 0, 0};  // steps after a
    std::size_t lo = 1;
    for (int q = 1; q <= 3; ++q) {
      const double target = perimeter * q / 4.0;
      const std::size_t hi = n - std::size_t(4 - q);  // leave room for the rest
      std::size_t first = lo, last = hi;           // binary search in [lo, hi]
      while (first < last) {
        const std::size_t mid = (first + last) / 2;
        if (offset(a, (a + mid) % n) < target) first = mid + 1;
        else last = mid;
      }
      std::size_t k = first;
      if (k > lo && std::abs(offset(a, (a + k - 1) % n) - target) <= std::abs(offset(a, (a + k) % n) - target)) --k;
      pick[q] = k;
      lo = k + 1;
    }
    double score = 0.0, turns = 0.0;
    for (int q = 0; q < 4; ++q) {
      const double start = q == 0 ? 0.0 : offset(a, (a + pick[q]) % n);
      const double end = q == 3 ? perimeter : offset(a, (a + pick[q + 1]) % n);
      score += (end - start - perimeter / 4.0) * (end - start - perimeter / 4.0);
      turns += turn[candidates[(a + pick[q]) % n]];
    }
    // Even chains first; among (nearly) equally even sets the sharper corners.
    const double slack = 1e-12 * perimeter * perimeter;
    if (score < best_score - slack || (score <= best_score + slack && turns > best_turn + 1e-12)) {
      best_score = score;
      best_turn = turns;
      for (int q = 0; q < 4; ++q) best[q] = turning[candidates[(a + pick[q]) % n]];
    }
  }
  std::sort(best.begin(), best.end());
  return best;
}

// How well the Coons patch over the outline split at these corners (loop
// positions, ascending) covers the outline: the smallest signed cell area of
// a 16 x 16 sample grid, relative to the mean. Negative when cells fold over,
// which happens on non-convex outlines when the corners are badly placed.
// Sampled at a fixed grid, so the choice of corners does not depend on the
// resolution the patch is meshed at.
double coons_quality(const std::vector<Vec2>& loop, const std::vector<double>& arc, double perimeter,
                     const std::array<std::size_t, 4>& corners) {
  constexpr int kSamples = 16;
  const std::size_t size = loop.size();
  auto along = [&](std::size_t from, std::size_t to, double t) {  // point at fraction t of the outline from -> to
    double len = arc[to] - arc[from];
    if (len <= 0.0) len += perimeter;
    double s = arc[from] + t * len;
    if (s >= perimeter) s -= perimeter;
    const std::size_t seg = std::min<std::size_t>(
        std::size_t(std::upper_bound(arc.begin(), arc.begin() + std::ptrdiff_t(size), s) - arc.begin()) - 1, size - 1);
    const double w = (s - arc[seg]) / (arc[seg + 1] - arc[seg]);
    return loop[seg] + w * (loop[(seg + 1) % size] - loop[seg]);
  };
  std::array<std::array<Vec2, kSamples + 1>, kSamples + 1> grid;
  const Vec2 p00 = loop[corners[0]], p10 = loop[corners[1]], p11 = loop[corners[2]], p01 = loop[corners[3]];
  for (int j = 0; j <= kSamples; ++j)
    for (int i = 0; i <= kSamples; ++i) {
      const double u = double(i) / kSamples, v = double(j) / kSamples;
      const Vec2 bottom = along(corners[0], corners[1], u), right = along(corners[1], corners[2], v);
      const Vec2 top = along(corners[2], corners[3], 1.0 - u), left = along(corners[3], corners[0], 1.0 - v);
      const Vec2 bilinear = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
      grid[i][j] = (1 - v) * bottom + v * top + (1 - u) * left + u * right - bilinear;
    }
  auto cross = [](Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; };
  double smallest = 1e300, total = 0.0;
  for (int j = 0; j < kSamples; ++j)
    for (int i = 0; i < kSamples; ++i) {
      const Vec2 a = grid[i][j], b = grid[i + 1][j], c = grid[i + 1][j + 1], d = grid[i][j + 1];
      const double area = 0.5 * (cross(a, b) + cross(b, c) + cross(c, d) + cross(d, a));
      smallest = std::min(smallest, area);
      total += area;
    }
  return total > 0.0 ? smallest / (total / (kSamples * kSamples)) : -1e300;
}

// Corners for outlines with few turning vertices: every choice of four is
// tried, and the one whose Coons patch has the best-shaped cells wins (ties:
// the most even chains). This is what keeps L- and T-shaped faces from
// folding: their good corners are rarely the evenly spread ones.
constexpr std::size_t kExhaustiveCornerSearch = 12;

std::array<std::size_t, 4> choose_corners_by_shape(const std::vector<std::size_t>& turning, const std::vector<Vec2>& loop,
                                                   const std::vector<double>& arc, double perimeter) {
  const std::size_t k = turning.size();
  std::array<std::size_t, 4> best{};
  double best_quality = -1e301, best_evenness = 1e300;
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b)
      for (std::size_t c = b + 1; c < k; ++c)
        for (std::size_t d = c + 1; d < k; ++d) {
          const std::array<std::size_t, 4> corners{turning[a], turning[b], turning[c], turning[d]};
          const double quality = coons_quality(loop, arc, perimeter, corners);
          double evenness = 0.0;
          for (int q = 0; q < 4; ++q) {
            double len = arc[corners[(q + 1) % 4]] - arc[corners[q]];
            if (len <= 0.0) len += perimeter;
            evenness += (len - perimeter / 4.0) * (len - perimeter / 4.0);
          }
          if (quality > best_quality + 1e-9 || (quality >= best_quality - 1e-9 && evenness < best_evenness - 1e-12)) {
            best_quality = quality;
            best_evenness = evenness;
            best = corners;
          }
        }
  return best;
}

// Least-squares affine map from in-plane coordinates to texture coordinates,
// fitted to the region's corners: the patch is textured as the flat face was.
struct UvMap {
  bool valid = false;
  glm::dvec3 row_u{0.0}, row_v{0.0};
  [[nodiscard]] Vec2 at(const Vec2& p) const {
    return {row_u.x * p.x + row_u.y * p.y + row_u.z, row_v.x * p.x + row_v.y * p.y + row_v.z};
  }
};

UvMap fit_uv_map(const PolygonMesh& base, const std::vector<Index>& faces, const Frame& frame, const Vec3& origin) {
  UvMap map;
  if (!base.has_uvs()) return map;
  double ata[3][3] = {}, atu[3] = {}, atv[3] = {};
  for (Index f : faces) {
    const auto verts = base.face(f);
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Vec2 p = frame.flat(base.position(verts[i]) - origin);
      const Vec2 uv = base.corner_uvs()[base.first_corner(f) + i];
      const double row[3] = {p.x, p.y, 1.0};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) ata[r][c] += row[r] * row[c];
        atu[r] += row[r] * uv.x;
        atv[r] += row[r] * uv.y;
      }
    }
  }
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(ata);
  const double scale = ata[0][0] * ata[1][1] * ata[2][2];
  if (!(std::abs(det) > 1e-12 * std::abs(scale)) || !std::isfinite(det)) return map;
  auto solve = [&](const double rhs[3]) {  // Cramer's rule
    glm::dvec3 x;
    for (int c = 0; c < 3; ++c) {
      double m[3][3];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) m[r][k] = k == c ? rhs[r] : ata[r][k];
      x[c] = det3(m) / det;
    }
    return x;
  };
  map.row_u = solve(atu);
  map.row_v = solve(atv);
  map.valid = true;
  return map;
}

}  // namespace

std::array<double, 4> cubic_bernstein(double t) {
  const double s = 1.0 - t;
  return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}

Vec3 BezierPatch::evaluate(double u, double v) const {
  const auto bu = cubic_bernstein(u), bv = cubic_bernstein(v);
  Vec3 p(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p += bu[i] * bv[j] * control[i][j];
  return p;
}

void offset_control_points(BezierDeformation& deformation, std::span<const ControlIndex> points, const Vec3& offset) {
  for (const auto& [i, j] : points) {
    if (i < 0 || i > 3 || j < 0 || j > 3)
      throw std::out_of_range("control point (" + std::to_string(i) + ", " + std::to_string(j) +
                              ") is outside the 4x4 net");
    deformation.offsets[i][j] += offset;
  }
}

Vec3 PreparedBezierDeformation::Chain::at(double t) const {
  const double s = std::clamp(t, 0.0, 1.0) * lengths.back();
  const auto it = std::upper_bound(lengths.begin(), lengths.end(), s);
  if (it == lengths.end()) return points.back();
  const std::size_t k = std::size_t(it - lengths.begin());  // lengths[k-1] <= s < lengths[k]
  const double w = (s - lengths[k - 1]) / (lengths[k] - lengths[k - 1]);
  return points[k - 1] + w * (points[k] - points[k - 1]);
}

// --- the constructor's steps ---------------------------------------------------

namespace {

void check_request(const PolygonMesh& base, const BezierDeformation& d) {
  const Index seed = d.seed_face;
  if (seed >= base.face_count())
    refuse(seed, "no such face (the mesh has " + std::to_string(base.face_count()) + " faces)");
  if (d.resolution_u < 1 || d.resolution_u > kMaxBezierResolution || d.resolution_v < 1 ||
      d.resolution_v > kMaxBezierResolution)
    refuse(seed, "resolution " + std::to_string(d.resolution_u) + " x " + std::to_string(d.resolution_v) +
                     " is outside 1.." + std::to_string(kMaxBezierResolution));
  if (!(d.collinear_tolerance_radians >= 0.0 && d.collinear_tolerance_radians < 0.5) ||
      !(d.flatness_tolerance >= 0.0 && std::isfinite(d.flatness_tolerance)))
    refuse(seed, "collinear or flatness tolerance out of range");
}

// The planar region of the seed face, checked to be one the patch can
// replace: as recorded, traceable, without holes, not touching itself.
PlanarRegion grow_deformable_region(const PolygonMesh& base, const BezierDeformation& d) {
  const Index seed = d.seed_face;
  const EdgeTopology topo = build_edge_topology(base);
  PlanarRegion region;
  try {
    region = grow_planar_region(base, topo, seed, d.region_options);
  } catch (const std::invalid_argument& e) {
    refuse(seed, e.what());
  }
  if (!d.region_faces.empty() && d.region_faces != region.faces)
    refuse(seed, "its planar region now has " + std::to_string(region.faces.size()) + " faces where the deformation "
                 "recorded " + std::to_string(d.region_faces.size()) +
                 " (different faces): the mesh changed; make the deformation again");
  if (region.dropped_boundary_chains > 0 || region.boundary_loops.empty())
    refuse(seed, "the outline of its planar region cannot be traced (non-manifold edges around it)");
  if (region.boundary_loops.size() > 1)
    refuse(seed, "its planar region has " + std::to_string(region.boundary_loops.size() - 1) +
                     " hole(s); Bezier deformation needs a face without holes");
  std::vector<Index> sorted(region.boundary_loops[0]);
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    refuse(seed, "the outline of its planar region touches itself at vertex " + std::to_string(*dup));
  return region;
}

// The region's outline measured: arc length at each vertex and the vertices
// where it turns (by more than the collinear tolerance), in loop order.
}  // namespace

struct PreparedBezierDeformation::Outline {
  PlanarRegion region;
  Frame frame;
  std::vector<double> arc;  // loop size + 1: arc[k] at loop[k], arc.back() the perimeter
  double perimeter = 0.0;
  std::vector<std::size_t> turning;  // loop positions
  std::vector<double> turn;          // signed turning angle at each of them
  [[nodiscard]] const std::vector<Index>& loop() const { return region.boundary_loops[0]; }
};

PreparedBezierDeformation::Outline PreparedBezierDeformation::trace_outline(const PolygonMesh& base,
                                                                        const BezierDeformation& d) {
  const Index seed = d.seed_face;
  Outline out{grow_deformable_region(base, d), {}, {}, 0.0, {}, {}};
  const std::vector<Index>& loop = out.loop();
  const std::size_t loop_size = loop.size();
  const Vec3 normal = out.region.normal;
  out.frame = plane_frame(normal);
  Aabb box;
  for (Index v : loop) box.extend(base.position(v));
  const double diameter = box.diagonal();
  double off_plane = 0.0;
  for (Index v : loop) off_plane = std::max(off_plane, std::abs(glm::dot(base.position(v) - out.region.centroid, normal)));
  if (!(off_plane <= d.flatness_tolerance * diameter))
    refuse(seed, "it is not flat (an outline vertex lies " + std::to_string(off_plane) +
                     " off its plane); Bezier deformation needs a flat face");

  out.arc.assign(loop_size + 1, 0.0);
  for (std::size_t k = 0; k < loop_size; ++k) {
    const double len = glm::length(base.position(loop[(k + 1) % loop_size]) - base.position(loop[k]));
    if (!(len > 1e-12 * diameter))
      refuse(seed, "its outline has a zero-length edge at vertex " + std::to_string(loop[k]));
    out.arc[k + 1] = out.arc[k] + len;
  }
  out.perimeter = out.arc[loop_size];
  for (std::size_t k = 0; k < loop_size; ++k) {
    const Vec3 p = base.position(loop[k]);
    const Vec2 a = out.frame.flat(p - base.position(loop[(k + loop_size - 1) % loop_size]));
    const Vec2 b = out.frame.flat(base.position(loop[(k + 1) % loop_size]) - p);
    const double angle = std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    if (std::abs(angle) > d.collinear_tolerance_radians) {
      out.turning.push_back(k);
      out.turn.push_back(angle);
    }
  }
  if (out.turning.size() < 3) refuse(seed, "its outline is degenerate (fewer than three corners)");
  return out;
}

// The patch's four corners on the outline (positions in `outline`, which is
// the region's loop, plus a triangle's fourth corner when one was made).
struct PreparedBezierDeformation::Corners {
  std::vector<OutlinePoint> outline;
  std::array<std::size_t, 4> at{};
  bool four_sided = false;
  bool added_corner = false;
};

namespace {

// The corners the deformation names, checked to be on the outline in order.
std::array<std::size_t, 4> given_corners(const BezierDeformation& d, const std::vector<Index>& loop) {
  std::array<std::size_t, 4> corner_at{};
  for (int c = 0; c < 4; ++c) {
    const auto it = std::find(loop.begin(), loop.end(), d.corners[c]);
    if (it == loop.end())
      refuse(d.seed_face, "corner " + std::to_string(c) + " (vertex " + std::to_string(d.corners[c]) +
                              ") is not on the outline of its planar region");
    corner_at[c] = std::size_t(it - loop.begin());
  }
  for (int c = 1; c < 4; ++c) {
    const auto step = [&](int k) { return (corner_at[k] + loop.size() - corner_at[0]) % loop.size(); };
    if (step(c) <= (c == 1 ? 0 : step(c - 1)))
      refuse(d.seed_face, "the corners given are not distinct and counter-clockwise along the outline");
  }
  return corner_at;
}

}  // namespace

// A triangle's corners: its three, and a fourth in the middle of its longest
// side (an outline vertex near there, else a new point inserted into
// `corners.outline` as vertex next_vertex++).
void PreparedBezierDeformation::corners_of_triangle(const PolygonMesh& base, const Outline& o, Corners& corners,
                                                    Index& next_vertex) {
  const std::vector<Index>& loop = o.loop();
  const std::size_t loop_size = loop.size();
  const std::vector<std::size_t>& turning = o.turning;
  const std::vector<double>& arc = o.arc;
  std::size_t longest = 0;
  double longest_len = -1.0;
  for (std::size_t c = 0; c < 3; ++c) {
    const std::size_t from = turning[c], to = turning[(c + 1) % 3];
    const double len = to > from ? arc[to] - arc[from] : o.perimeter - arc[from] + arc[to];
    if (len > longest_len) {
      longest_len = len;
      longest = c;
    }
  }
  const std::size_t from = turning[longest];
  double middle = arc[from] + 0.5 * longest_len;
  if (middle >= o.perimeter) middle -= o.perimeter;
  // An existing vertex on that side near the middle serves as the corner.
  std::size_t nearest = loop_size;
  double nearest_gap = 0.25 * longest_len;
  for (std::size_t k = (from + 1) % loop_size; k != turning[(longest + 1) % 3]; k = (k + 1) % loop_size) {
    double gap = std::abs(arc[k] - middle);
    gap = std::min(gap, o.perimeter - gap);
    if (gap < nearest_gap) {
      nearest_gap = gap;
      nearest = k;
    }
  }
  std::array<std::size_t, 4> at{turning[0], turning[1], turning[2], 0};
  if (nearest != loop_size) {
    at[3] = nearest;
  } else {
    const std::size_t seg = std::size_t(std::upper_bound(arc.begin(), arc.end(), middle) - arc.begin()) - 1;
    const double w = (middle - arc[seg]) / (arc[seg + 1] - arc[seg]);
    const Vec3 a = base.position(loop[seg]), b = base.position(loop[(seg + 1) % loop_size]);
    corners.outline.insert(corners.outline.begin() + std::ptrdiff_t(seg + 1),
                           OutlinePoint{a + w * (b - a), next_vertex++, false});
    for (auto& c : at)
      if (c > seg) ++c;
    at[3] = seg + 1;
    corners.added_corner = true;
  }
  std::sort(at.begin(), at.end());
  corners.at = at;
}

// The corners: as given; the four turning vertices of a four-sided outline;
// the best-shaped choice among few turning vertices, the most even among
// many; or a triangle's three and a fourth.
PreparedBezierDeformation::Corners PreparedBezierDeformation::choose_patch_corners(const PolygonMesh& base,
                                                                                   const BezierDeformation& d,
                                                                                   const Outline& o,
                                                                                   Index& next_vertex) {
  const std::vector<Index>& loop = o.loop();
  const std::vector<std::size_t>& turning = o.turning;
  Corners corners;
  corners.outline.reserve(loop.size() + 1);
  for (Index v : loop) corners.outline.push_back({base.position(v), v, true});
  corners.four_sided = turning.size() == 4;
  const bool explicit_corners = d.corners[0] != kNone || d.corners[1] != kNone || d.corners[2] != kNone ||
                                d.corners[3] != kNone;
  if (explicit_corners) {
    corners.at = given_corners(d, loop);
    corners.four_sided = corners.four_sided && std::all_of(corners.at.begin(), corners.at.end(), [&](std::size_t k) {
                           return std::find(turning.begin(), turning.end(), k) != turning.end();
                         });
  } else if (turning.size() == 4) {
    for (int c = 0; c < 4; ++c) corners.at[c] = turning[c];
  } else if (turning.size() > 4 && turning.size() <= kExhaustiveCornerSearch) {
    std::vector<Vec2> flat_loop;
    for (Index v : loop) flat_loop.push_back(o.frame.flat(base.position(v) - o.region.centroid));
    corners.at = choose_corners_by_shape(turning, flat_loop, o.arc, o.perimeter);
  } else if (turning.size() > 4) {
    corners.at = choose_corners(turning, o.turn, o.arc, o.perimeter);
  } else {
    corners_of_triangle(base, o, corners, next_vertex);
  }
  return corners;
}

// The outline as four chains between the corners, with the grid points
// merged in by arc length (an outline vertex where one falls on it, else a
// new vertex): fills chains_ and corner_positions_.
struct PreparedBezierDeformation::Grid {
  std::array<std::vector<ChainEntry>, 4> merged;
  std::array<std::vector<std::size_t>, 4> grid_at;  // position of grid point g in merged[c]
  std::vector<Vec3> new_positions;                  // of the vertices made, in index order
};

// Where outline vertices that are not grid points sit between consecutive
// base vertices of the outline: the faces across those edges get them too.
struct PreparedBezierDeformation::Insertions {
  struct Insertion {
    Index from, to;
    std::vector<Index> between;  // in the order from -> to
  };
  std::vector<Insertion> insertions;
  std::unordered_map<std::uint64_t, std::size_t> of_edge;  // edge_key -> insertion
};

PreparedBezierDeformation::Insertions PreparedBezierDeformation::insertions_along(const Grid& grid) {
  const std::array<std::vector<ChainEntry>, 4>& merged = grid.merged;
  Insertions out;
  std::vector<ChainEntry> around;  // the whole outline, corner 0 first, without repeats
  for (int c = 0; c < 4; ++c) around.insert(around.end(), merged[c].begin(), merged[c].end() - 1);
  std::size_t first_base = 0;
  while (!around[first_base].is_base) ++first_base;
  Insertions::Insertion current{around[first_base].vertex, kNone, {}};
  for (std::size_t step = 1; step <= around.size(); ++step) {
    const ChainEntry& e = around[(first_base + step) % around.size()];
    if (!e.is_base) {
      current.between.push_back(e.vertex);
      continue;
    }
    current.to = e.vertex;
    if (!current.between.empty()) {
      out.of_edge[edge_key(current.from, current.to)] = out.insertions.size();
      out.insertions.push_back(current);
    }
    current = Insertions::Insertion{e.vertex, kNone, {}};
  }
  return out;
}

PreparedBezierDeformation::Grid PreparedBezierDeformation::place_grid_on_outline(const Corners& corners,
                                                                               Index& next_vertex) {
  const std::vector<OutlinePoint>& outline = corners.outline;
  const std::array<std::size_t, 4>& corner_at = corners.at;
  const std::size_t outline_size = outline.size();
  Grid grid;
  if (corners.added_corner)
    for (const auto& p : outline)
      if (!p.is_base) grid.new_positions.push_back(p.position);
  for (int c = 0; c < 4; ++c) {
    Chain& chain = chains_[c];
    std::vector<const OutlinePoint*> pts;
    for (std::size_t k = corner_at[c];; k = (k + 1) % outline_size) {
      pts.push_back(&outline[k]);
      if (k == corner_at[(c + 1) % 4] && pts.size() > 1) break;
    }
    chain.lengths.assign(1, 0.0);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      chain.points.push_back(pts[k]->position);
      if (k > 0) chain.lengths.push_back(chain.lengths.back() + glm::length(pts[k]->position - pts[k - 1]->position));
    }
    const double length = chain.lengths.back();
    const int cells = c % 2 == 0 ? n_ : m_;
    const double snap = 1e-9 * length;  // a grid point this close to an outline vertex is that vertex
    std::size_t k = 0;                  // next outline point of the chain not yet merged
    std::vector<ChainEntry>& merged = grid.merged[c];
    for (int g = 0; g <= cells; ++g) {
      const double s = g == cells ? length : double(g) / cells * length;
      while (k < pts.size() && chain.lengths[k] < s - snap) {
        merged.push_back({pts[k]->vertex, pts[k]->is_base});
        ++k;
      }
      grid.grid_at[c].push_back(merged.size());
      if (k < pts.size() && std::abs(chain.lengths[k] - s) <= snap) {
        merged.push_back({pts[k]->vertex, pts[k]->is_base});
        ++k;
      } else {
        merged.push_back({next_vertex++, false});
        grid.new_positions.push_back(chain.at(double(g) / cells));
      }
    }
    while (k < pts.size()) merged.push_back({pts[k]->vertex, pts[k]->is_base}), ++k;
  }
  for (int c = 0; c < 4; ++c) corner_positions_[c] = chains_[c].points.front();
  return grid;
}

// The output's positions: the base's (indices kept), the outline's new
// vertices, then the patch interior, undeformed: the Coons patch of the four
// chains. Fills grid_vertices_.
std::vector<Vec3> PreparedBezierDeformation::grid_positions(const PolygonMesh& base, const Grid& grid,
                                                           Index& next_vertex) {
  std::vector<Vec3> positions(base.positions());
  positions.insert(positions.end(), grid.new_positions.begin(), grid.new_positions.end());
  const int n = n_, m = m_;
  grid_vertices_.assign(std::size_t(n + 1) * (m + 1), kNone);
  auto gv = [&](int i, int j) -> Index& { return grid_vertices_[std::size_t(j) * (n + 1) + i]; };
  for (int i = 0; i <= n; ++i) {
    gv(i, 0) = grid.merged[0][grid.grid_at[0][i]].vertex;
    gv(i, m) = grid.merged[2][grid.grid_at[2][n - i]].vertex;
  }
  for (int j = 0; j <= m; ++j) {
    gv(n, j) = grid.merged[1][grid.grid_at[1][j]].vertex;
    gv(0, j) = grid.merged[3][grid.grid_at[3][m - j]].vertex;
  }
  const Vec3 p00 = corner_positions_[0], p10 = corner_positions_[1], p11 = corner_positions_[2],
             p01 = corner_positions_[3];
  for (int j = 1; j < m; ++j)
    for (int i = 1; i < n; ++i) {
      const double u = double(i) / n, v = double(j) / m;
      const Vec3 bottom = positions[gv(i, 0)], top = positions[gv(i, m)];
      const Vec3 left = positions[gv(0, j)], right = positions[gv(n, j)];
      const Vec3 bilinear = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
      gv(i, j) = next_vertex++;
      positions.push_back((1 - v) * bottom + v * top + (1 - u) * left + u * right - bilinear);
    }
  return positions;
}

// The Bernstein weights B_1, B_2 at each grid column and row (what apply
// needs), and the initial patch: the bilinear net over the corners.
void PreparedBezierDeformation::prepare_bases_and_initial_patch() {
  basis_u_.resize(std::size_t(n_ + 1) * 2);
  basis_v_.resize(std::size_t(m_ + 1) * 2);
  for (int i = 0; i <= n_; ++i) {
    const auto b = cubic_bernstein(double(i) / n_);
    basis_u_[2 * i] = b[1];
    basis_u_[2 * i + 1] = b[2];
  }
  for (int j = 0; j <= m_; ++j) {
    const auto b = cubic_bernstein(double(j) / m_);
    basis_v_[2 * j] = b[1];
    basis_v_[2 * j + 1] = b[2];
  }
  const Vec3 p00 = corner_positions_[0], p10 = corner_positions_[1], p11 = corner_positions_[2],
             p01 = corner_positions_[3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double u = i / 3.0, v = j / 3.0;
      initial_patch_.control[i][j] = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
    }
}

// The base's faces outside the region, in their order, with the outline's
// new vertices inserted where they border it (texture coordinates
// interpolated along the edge), appended to mesh_ and `out_uvs`.
void PreparedBezierDeformation::add_faces_outside_region(const PolygonMesh& base, const Outline& o,
                                                         const std::vector<Vec3>& positions,
                                                         const Insertions& insertions,
                                                         std::vector<Vec2>& out_uvs) {
  std::vector<char> in_region(base.face_count(), 0);
  for (Index f : o.region.faces) in_region[f] = 1;
  const bool uvs = base.has_uvs();
  std::vector<Index> face;
  for (Index f = 0; f < base.face_count(); ++f) {
    if (in_region[f]) continue;
    const auto verts = base.face(f);
    face.clear();
    bool split = false;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Index a = verts[i], b = verts[(i + 1) % verts.size()];
      face.push_back(a);
      if (uvs) out_uvs.push_back(base.corner_uvs()[base.first_corner(f) + i]);
      const auto it = insertions.of_edge.find(edge_key(a, b));
      if (it == insertions.of_edge.end() || a == b) continue;
      const Insertions::Insertion& ins = insertions.insertions[it->second];
      split = true;
      const std::size_t count = ins.between.size();
      for (std::size_t k = 0; k < count; ++k) {
        const Index v = ins.from == a ? ins.between[k] : ins.between[count - 1 - k];
        face.push_back(v);
        if (uvs) {
          const Vec2 uva = base.corner_uvs()[base.first_corner(f) + i];
          const Vec2 uvb = base.corner_uvs()[base.first_corner(f) + (i + 1) % verts.size()];
          const double len = glm::length(positions[b] - positions[a]);
          const double t = len > 0.0 ? glm::length(positions[v] - positions[a]) / len : 0.0;
          out_uvs.push_back(uva + t * (uvb - uva));
        }
      }
    }
    report_.neighbour_faces_split += split;
    mesh_.add_face(face, base.face_material(f));
  }
}

// The patch's cells, counter-clockwise about the normal like the face they
// replace, each with the outline vertices on its border; textured by the
// flat face's affine texture map. Appended to mesh_ and `out_uvs`.
void PreparedBezierDeformation::add_patch_cells(const PolygonMesh& base, Index seed, const Outline& o,
                                                const Grid& grid, const std::vector<Vec3>& positions,
                                                std::vector<Vec2>& out_uvs) {
  const int n = n_, m = m_;
  auto gv = [&](int i, int j) { return grid_vertices_[std::size_t(j) * (n + 1) + i]; };
  const Index material = base.face_material(seed);
  const UvMap uv_map = fit_uv_map(base, o.region.faces, o.frame, o.region.centroid);
  auto between = [&](int c, int g) {  // chain entries strictly between grid points g and g+1
    return std::span<const ChainEntry>(grid.merged[c].data() + grid.grid_at[c][g] + 1,
                                       grid.grid_at[c][g + 1] - grid.grid_at[c][g] - 1);
  };
  const bool uvs = base.has_uvs();
  std::vector<Index> face;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      face.clear();
      face.push_back(gv(i, j));
      if (j == 0)
        for (const ChainEntry& e : between(0, i)) face.push_back(e.vertex);
      face.push_back(gv(i + 1, j));
      if (i + 1 == n)
        for (const ChainEntry& e : between(1, j)) face.push_back(e.vertex);
      face.push_back(gv(i + 1, j + 1));
      if (j + 1 == m)
        for (const ChainEntry& e : between(2, n - i - 1)) face.push_back(e.vertex);
      face.push_back(gv(i, j + 1));
      if (i == 0)
        for (const ChainEntry& e : between(3, m - j - 1)) face.push_back(e.vertex);
      if (uvs)
        for (Index v : face)
          out_uvs.push_back(uv_map.valid ? uv_map.at(o.frame.flat(positions[v] - o.region.centroid)) : Vec2(0.0));
      mesh_.add_face(face, material);
    }
}

PreparedBezierDeformation::PreparedBezierDeformation(const PolygonMesh& base, const BezierDeformation& d) {
  check_request(base, d);
  n_ = d.resolution_u;
  m_ = d.resolution_v;
  const Outline outline = trace_outline(base, d);
  Index next_vertex = static_cast<Index>(base.vertex_count());
  const Corners corners = choose_patch_corners(base, d, outline, next_vertex);
  report_.four_sided = corners.four_sided;
  report_.added_corner = corners.added_corner;
  report_.outline_vertices = outline.loop().size();

  const Grid grid = place_grid_on_outline(corners, next_vertex);
  const std::vector<Vec3> positions = grid_positions(base, grid, next_vertex);
  report_.new_vertices = positions.size() - base.vertex_count();
  prepare_bases_and_initial_patch();

  const std::size_t cells = std::size_t(n_) * m_;
  mesh_.reserve(positions.size(), base.face_count() + cells, base.corner_count() + 4 * cells);
  for (const Vec3& p : positions) mesh_.add_vertex(p);
  mesh_.materials() = base.materials();
  std::vector<Vec2> out_uvs;
  add_faces_outside_region(base, outline, positions, insertions_along(grid), out_uvs);
  report_.first_patch_face = static_cast<Index>(mesh_.face_count());
  add_patch_cells(base, d.seed_face, outline, grid, positions, out_uvs);
  if (base.has_uvs()) mesh_.set_corner_uvs(std::move(out_uvs));

  report_.patch_faces = mesh_.face_count() - report_.first_patch_face;
  for (Index f = report_.first_patch_face; f < mesh_.face_count(); ++f)
    report_.folded_cells += !(glm::dot(newell_vector(mesh_, f), outline.region.normal) > 0.0);
  report_.region_faces = outline.region.faces;
  for (int c = 0; c < 4; ++c) report_.corners[c] = corners.outline[corners.at[c]].vertex;
  report_.resolution_u = n_;
  report_.resolution_v = m_;
}

DeformResult PreparedBezierDeformation::apply(const ControlNet& offsets) const& { return deform(mesh_, offsets); }

DeformResult PreparedBezierDeformation::apply(const ControlNet& offsets) && { return deform(std::move(mesh_), offsets); }

DeformResult PreparedBezierDeformation::deform(PolygonMesh mesh, const ControlNet& offsets) const {
  const auto start = Clock::now();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3& o = offsets[i][j];
      if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z))
        throw DeformationError("control point offset (" + std::to_string(i) + ", " + std::to_string(j) +
                               ") is not finite");
      const bool central = (i == 1 || i == 2) && (j == 1 || j == 2);
      if (!central && o != Vec3(0.0))
        throw DeformationError("control point (" + std::to_string(i) + ", " + std::to_string(j) +
                               ") is on the patch boundary: only the four central points may move, the face's "
                               "outline stays fixed");
    }

  DeformResult result;
  result.mesh = std::move(mesh);
  auto& positions = result.mesh.positions();
  const int n = n_, m = m_;
  for (int j = 1; j < m; ++j) {
    const double bv1 = basis_v_[2 * j], bv2 = basis_v_[2 * j + 1];
    const Vec3 row1 = bv1 * offsets[1][1] + bv2 * offsets[1][2];  // sum over j for i = 1
    const Vec3 row2 = bv1 * offsets[2][1] + bv2 * offsets[2][2];  // and for i = 2
    for (int i = 1; i < n; ++i)
      positions[grid_vertices_[std::size_t(j) * (n + 1) + i]] += basis_u_[2 * i] * row1 + basis_u_[2 * i + 1] * row2;
  }
  result.mesh.invalidate_normals();
  result.initial_patch = initial_patch_;
  result.patch = initial_patch_;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) result.patch.control[i][j] += offsets[i][j];
  result.grid_vertices = grid_vertices_;
  result.report = report_;
  result.report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

Vec3 PreparedBezierDeformation::evaluate(double u, double v, const ControlNet& offsets) const {
  const Vec3 bottom = chains_[0].at(u), right = chains_[1].at(v);
  const Vec3 top = chains_[2].at(1.0 - u), left = chains_[3].at(1.0 - v);
  const Vec3 bilinear = (1 - u) * (1 - v) * corner_positions_[0] + u * (1 - v) * corner_positions_[1] +
                        u * v * corner_positions_[2] + (1 - u) * v * corner_positions_[3];
  const auto bu = cubic_bernstein(u), bv = cubic_bernstein(v);
  Vec3 displacement(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) displacement += bu[i] * bv[j] * offsets[i][j];
  return (1 - v) * bottom + v * top + (1 - u) * left + u * right - bilinear + displacement;
}

BezierDeformation make_bezier_deformation(const PolygonMesh& base, PolygonMesh::Index face, int resolution_u,
                                          int resolution_v) {
  BezierDeformation d;
  d.seed_face = face;
  d.resolution_u = resolution_u;
  d.resolution_v = resolution_v;
  const PreparedBezierDeformation prepared(base, d);
  d.region_faces = prepared.report().region_faces;
  if (!prepared.report().added_corner) d.corners = prepared.report().corners;
  return d;
}

DeformResult apply_bezier_deformation(const PolygonMesh& base, const BezierDeformation& deformation) {
  const auto start = Clock::now();
  PreparedBezierDeformation prepared(base, deformation);
  DeformResult result = std::move(prepared).apply(deformation.offsets);
  result.report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace tools
