#include "content/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "tools/polygon2d.hpp"

namespace content {

namespace {

using Index = PolygonMesh::Index;
using tools::signed_area;

/// The outline in the orientation that puts its normal along -axis when used
/// as the bottom cap, whatever order the caller gave.
std::vector<Vec2> counter_clockwise(std::vector<Vec2> p) {
  if (signed_area(p) < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

/// Adds a convex face oriented so its normal points away from `inside`.
void add_face_away_from(PolygonMesh& m, std::vector<Index> verts, const Vec3& inside, Index material) {
  Vec3 n(0.0), c(0.0);
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Vec3& a = m.position(verts[i]);
    const Vec3& b = m.position(verts[(i + 1) % verts.size()]);
    n += glm::cross(a - inside, b - inside);
    c += a;
  }
  c /= double(verts.size());
  if (glm::dot(n, c - inside) < 0.0) std::reverse(verts.begin(), verts.end());
  m.add_face(verts, material);
}

/// Joins two rings of equal size (bottom ring traversed as the bottom cap is)
/// with quads, keeping orientation consistent with caps on both rings.
void add_band(PolygonMesh& m, const std::vector<Index>& lower, const std::vector<Index>& upper, Index material) {
  const std::size_t n = lower.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    m.add_face({lower[j], lower[i], upper[i], upper[j]}, material);
  }
}

void add_fan_to_apex(PolygonMesh& m, const std::vector<Index>& ring, Index apex, Index material) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) m.add_face({ring[(i + 1) % n], ring[i], apex}, material);
}

Vec2 centroid_of(const std::vector<Vec2>& p) {
  Vec2 c(0.0);
  for (const Vec2& q : p) c += q;
  return c / double(p.size());
}

}  // namespace

Outline rectangle(double cx, double cz, double half_x, double half_z) {
  return {{cx - half_x, cz - half_z}, {cx + half_x, cz - half_z}, {cx + half_x, cz + half_z}, {cx - half_x, cz + half_z}};
}

Outline regular_polygon(double cx, double cz, double r, int n, double phase) {
  Outline out;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * std::numbers::pi * i / n;
    out.push_back({cx + r * std::cos(a), cz + r * std::sin(a)});
  }
  return out;
}

// In (x, z) with the usual counter-clockwise orientation the Newell normal of
// the ring is -y, which is what a bottom cap needs.
void add_prism(PolygonMesh& m, const Outline& outline, double y0, double y1, Index material) {
  add_frustum(m, outline, y0, y1, 1.0, material);
}

void add_frustum(PolygonMesh& m, const Outline& outline_in, double y0, double y1, double top_scale, Index material) {
  const Outline outline = counter_clockwise(outline_in);
  const Vec2 c = centroid_of(outline);
  std::vector<Index> bottom, top;
  for (const Vec2& p : outline) bottom.push_back(m.add_vertex({p.x, y0, p.y}));
  m.add_face(bottom, material);
  if (top_scale <= 0.0) {
    add_fan_to_apex(m, bottom, m.add_vertex({c.x, y1, c.y}), material);
    return;
  }
  for (const Vec2& p : outline) {
    const Vec2 q = c + (p - c) * top_scale;
    top.push_back(m.add_vertex({q.x, y1, q.y}));
  }
  add_band(m, bottom, top, material);
  m.add_face(std::vector<Index>(top.rbegin(), top.rend()), material);
}

void add_box(PolygonMesh& m, const Vec3& min, const Vec3& max, Index material) {
  const Vec3 c = 0.5 * (min + max), h = 0.5 * (max - min);
  add_prism(m, rectangle(c.x, c.z, h.x, h.z), min.y, max.y, material);
}

void add_gable_roof(PolygonMesh& m, double x0, double x1, double z0, double z1, double y0, double height,
                    Index material) {
  const double zc = 0.5 * (z0 + z1);
  const Index a = m.add_vertex({x0, y0, z0}), b = m.add_vertex({x1, y0, z0});
  const Index c = m.add_vertex({x1, y0, z1}), d = m.add_vertex({x0, y0, z1});
  const Index r0 = m.add_vertex({x0, y0 + height, zc}), r1 = m.add_vertex({x1, y0 + height, zc});
  const Vec3 inside(0.5 * (x0 + x1), y0 + 0.3 * height, zc);
  add_face_away_from(m, {a, b, c, d}, inside, material);
  add_face_away_from(m, {a, b, r1, r0}, inside, material);
  add_face_away_from(m, {d, c, r1, r0}, inside, material);
  add_face_away_from(m, {a, d, r0}, inside, material);
  add_face_away_from(m, {b, c, r1}, inside, material);
}

void add_dome(PolygonMesh& m, double cx, double cz, double y0, double radius, int segments, int rings, Index material) {
  std::vector<std::vector<Index>> ring_vertices;
  for (int k = 0; k < rings; ++k) {
    const double phi = 0.5 * std::numbers::pi * k / rings;
    const double r = radius * std::cos(phi), y = y0 + radius * std::sin(phi);
    std::vector<Index> ring;
    for (const Vec2& p : regular_polygon(cx, cz, r, segments)) ring.push_back(m.add_vertex({p.x, y, p.y}));
    ring_vertices.push_back(std::move(ring));
  }
  m.add_face(ring_vertices.front(), material);
  for (int k = 0; k + 1 < rings; ++k) add_band(m, ring_vertices[k], ring_vertices[k + 1], material);
  add_fan_to_apex(m, ring_vertices.back(), m.add_vertex({cx, y0 + radius, cz}), material);
}

void add_extrusion_z(PolygonMesh& m, const std::vector<Vec2>& profile_in, double z0, double z1, Index material) {
  // Counter-clockwise in (x, y) seen from +z means the ring's Newell normal is
  // +z; the cap at z0 must face -z, so it takes the ring reversed.
  const std::vector<Vec2> profile = counter_clockwise(profile_in);
  std::vector<Index> back, front;
  for (const Vec2& p : profile) back.push_back(m.add_vertex({p.x, p.y, z0}));
  for (const Vec2& p : profile) front.push_back(m.add_vertex({p.x, p.y, z1}));
  m.add_face(std::vector<Index>(back.rbegin(), back.rend()), material);
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    m.add_face({back[i], back[j], front[j], front[i]}, material);
  }
  m.add_face(front, material);
}

void add_beam(PolygonMesh& m, const Vec3& p0, const Vec3& p1, double thickness, Index material) {
  const Vec3 axis = glm::normalize(p1 - p0);
  const Vec3 helper = std::abs(axis.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 u = glm::normalize(glm::cross(axis, helper)) * (0.5 * thickness);
  const Vec3 v = glm::normalize(glm::cross(axis, u)) * (0.5 * thickness);
  Index c[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3 base = (i & 4) ? p1 : p0;
    c[i] = m.add_vertex(base + ((i & 1) ? u : -u) + ((i & 2) ? v : -v));
  }
  const Vec3 inside = 0.5 * (p0 + p1);
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& q : quads) add_face_away_from(m, {c[q[0]], c[q[1]], c[q[2]], c[q[3]]}, inside, material);
}

void add_crenellations(PolygonMesh& m, const Outline& outline, double y0, double height, double size, Index material) {
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
    const double length = glm::length(b - a);
    const int teeth = std::max(1, int(length / (2.0 * size)));
    const Vec2 dir = (b - a) / length;
    const Vec2 inward(-dir.y, dir.x);
    const Vec2 in = signed_area(outline) > 0 ? inward : -inward;
    for (int t = 0; t < teeth; ++t) {
      const double s0 = (t + 0.25) * length / teeth, s1 = (t + 0.75) * length / teeth;
      const Vec2 p0 = a + dir * s0, p1 = a + dir * s1;
      const Outline tooth = {p0, p1, p1 + in * size, p0 + in * size};
      add_prism(m, tooth, y0, y0 + height, material);
    }
  }
}

}  // namespace content
