// Generated building-like meshes for the collage tests and benchmarks, +Y up,
// standing on y = 0: boxes, extruded plans (L, T, plus, hexagon), gabled
// houses, towers, wedges and stairs. All closed, outward facing, welded.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace collagetest {

using tools::PolygonMesh;
using tools::Transform;
using tools::Vec2;
using tools::Vec3;
using Index = PolygonMesh::Index;

/// Prism over a counter-clockwise simple polygon in the (x, y) plane, z in [0, depth].
inline PolygonMesh prism_z(const std::vector<Vec2>& polygon, double depth) {
  PolygonMesh m;
  const auto n = static_cast<Index>(polygon.size());
  for (const Vec2& p : polygon) m.add_vertex(Vec3(p, 0.0));
  for (const Vec2& p : polygon) m.add_vertex(Vec3(p, depth));
  std::vector<Index> top, bottom;
  for (Index i = 0; i < n; ++i) top.push_back(n + i);
  for (Index i = 0; i < n; ++i) bottom.push_back(n - 1 - i);
  m.add_face(top);
  m.add_face(bottom);
  for (Index i = 0; i < n; ++i) {
    const Index j = (i + 1) % n;
    m.add_face({i, j, n + j, n + i});
  }
  return m;
}

/// A plan, drawn counter-clockwise in a plane (a, b) that becomes world
/// (x, -z), extruded from y = 0 up to `height`.
inline PolygonMesh extrude_plan(const std::vector<Vec2>& plan, double height) {
  // Build along z over the plan drawn in (x, y), then turn -90 degrees about x
  // ((x, y, z) -> (x, z, -y)), a proper rotation that keeps the winding outward.
  PolygonMesh m = prism_z(plan, height);
  for (Vec3& p : m.positions()) p = Vec3(p.x, p.z, -p.y);
  m.invalidate_normals();
  return m;
}

inline PolygonMesh box(double w, double h, double d) {
  return extrude_plan({{-w / 2, -d / 2}, {w / 2, -d / 2}, {w / 2, d / 2}, {-w / 2, d / 2}}, h);
}

inline PolygonMesh l_block(double a, double b, double h) {
  return extrude_plan({{0, 0}, {a, 0}, {a, b * 0.4}, {a * 0.4, b * 0.4}, {a * 0.4, b}, {0, b}}, h);
}

inline PolygonMesh t_block(double a, double h) {
  return extrude_plan({{-a / 2, 0}, {a / 2, 0}, {a / 2, a * 0.3}, {a * 0.15, a * 0.3}, {a * 0.15, a}, {-a * 0.15, a},
                       {-a * 0.15, a * 0.3}, {-a / 2, a * 0.3}},
                      h);
}

inline PolygonMesh plus_block(double a, double h) {
  const double t = a * 0.17;
  return extrude_plan({{-t, -a / 2}, {t, -a / 2}, {t, -t}, {a / 2, -t}, {a / 2, t}, {t, t}, {t, a / 2}, {-t, a / 2},
                       {-t, t}, {-a / 2, t}, {-a / 2, -t}, {-t, -t}},
                      h);
}

inline PolygonMesh polygon_tower(int sides, double radius, double h, double phase = 0.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2.0 * std::numbers::pi * i / sides;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return extrude_plan(p, h);
}

/// A house with a gabled roof: the profile in (x, y) extruded along z.
inline PolygonMesh gabled_house(double w, double wall, double ridge, double depth) {
  return prism_z({{-w / 2, 0}, {w / 2, 0}, {w / 2, wall}, {0, ridge}, {-w / 2, wall}}, depth);
}

/// A square tower with a pyramid roof.
inline PolygonMesh spire_tower(double a, double h, double roof) {
  PolygonMesh m;
  const double s = a / 2;
  const Index b0 = m.add_vertex({-s, 0, -s}), b1 = m.add_vertex({s, 0, -s}), b2 = m.add_vertex({s, 0, s}),
              b3 = m.add_vertex({-s, 0, s});
  const Index t0 = m.add_vertex({-s, h, -s}), t1 = m.add_vertex({s, h, -s}), t2 = m.add_vertex({s, h, s}),
              t3 = m.add_vertex({-s, h, s});
  const Index apex = m.add_vertex({0, h + roof, 0});
  m.add_face({b0, b1, b2, b3});  // normal -y
  m.add_face({b0, t0, t1, b1});
  m.add_face({b1, t1, t2, b2});
  m.add_face({b2, t2, t3, b3});
  m.add_face({b3, t3, t0, b0});
  m.add_face({t0, apex, t1});
  m.add_face({t1, apex, t2});
  m.add_face({t2, apex, t3});
  m.add_face({t3, apex, t0});
  return m;
}

inline PolygonMesh wedge(double w, double h, double d) { return prism_z({{0, 0}, {w, 0}, {0, h}}, d); }

inline PolygonMesh stairs(int steps, double run, double rise, double width) {
  std::vector<Vec2> p{{0, 0}, {steps * run, 0}};
  for (int i = steps; i >= 1; --i) {
    p.emplace_back(i * run, (steps - i + 1) * rise);
    p.emplace_back((i - 1) * run, (steps - i + 1) * rise);
  }
  return prism_z(p, width);
}

/// The mesh with every vertex moved by t.
inline PolygonMesh transformed(PolygonMesh m, const Transform& t) {
  for (Vec3& p : m.positions()) p = t.apply_point(p);
  m.invalidate_normals();
  return m;
}

/// Largest distance from a vertex of a to the nearest vertex of b, both ways.
inline double vertex_hausdorff(const PolygonMesh& a, const PolygonMesh& b) {
  const auto one_way = [](const PolygonMesh& x, const PolygonMesh& y) {
    double worst = 0.0;
    for (const Vec3& p : x.positions()) {
      double best = 1e300;
      for (const Vec3& q : y.positions()) best = std::min(best, glm::length(p - q));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

}  // namespace collagetest
