// Generated meshes for the snapping tests and benchmarks: boxes (optionally
// with every face subdivided into a grid of quads), prisms over any simple
// polygon, and a square frame with a hole. All closed, outward facing, welded.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace snaptest {

using tools::PolygonMesh;
using tools::Vec2;
using tools::Vec3;

/// Axis-aligned box [-size/2, size/2] around `center`, each face an n x n grid of quads.
inline PolygonMesh grid_box(Vec3 size, int n = 1, Vec3 center = Vec3(0.0)) {
  PolygonMesh m;
  // One face of the cube per (axis, sign); vertices of shared edges are welded
  // through a map from integer lattice coordinates.
  std::vector<PolygonMesh::Index> lattice((n + 1) * (n + 1) * (n + 1), ~0u);
  auto vertex = [&](int i, int j, int k) {
    auto& slot = lattice[(i * (n + 1) + j) * (n + 1) + k];
    if (slot == ~0u)
      slot = m.add_vertex(center + size * (Vec3(i, j, k) / double(n) - 0.5));
    return slot;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          PolygonMesh::Index q[4];
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            int ijk[3];
            ijk[axis] = side * n;
            ijk[u_axis] = a + du[c];
            ijk[v_axis] = b + dv[c];
            q[c] = vertex(ijk[0], ijk[1], ijk[2]);
          }
          // (u, v, axis) is right-handed, so u->v winding faces +axis.
          if (side == 1)
            m.add_face({q[0], q[1], q[2], q[3]});
          else
            m.add_face({q[0], q[3], q[2], q[1]});
        }
      }
    }
  }
  return m;
}

/// Prism over a counter-clockwise simple polygon in the xy plane, z in [0, height].
/// Top and bottom are single n-gon faces.
inline PolygonMesh prism(const std::vector<Vec2>& polygon, double height) {
  PolygonMesh m;
  const auto n = static_cast<PolygonMesh::Index>(polygon.size());
  for (const Vec2& p : polygon) m.add_vertex(Vec3(p, 0.0));
  for (const Vec2& p : polygon) m.add_vertex(Vec3(p, height));
  std::vector<PolygonMesh::Index> top, bottom;
  for (PolygonMesh::Index i = 0; i < n; ++i) top.push_back(n + i);
  for (PolygonMesh::Index i = 0; i < n; ++i) bottom.push_back(n - 1 - i);
  m.add_face(top);
  m.add_face(bottom);
  for (PolygonMesh::Index i = 0; i < n; ++i) {
    const PolygonMesh::Index j = (i + 1) % n;
    m.add_face({i, j, n + j, n + i});
  }
  return m;
}

inline std::vector<Vec2> regular_polygon(int n, double radius, double phase = 0.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * std::numbers::pi * i / n;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

inline std::vector<Vec2> rectangle(double w, double h) { return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}; }

/// A square frame: outer side `outer`, centred square hole of side `outer / 3`,
/// z in [0, height]. Top and bottom are each 8 quads around the hole.
inline PolygonMesh square_frame(double outer, double height) {
  PolygonMesh m;
  auto id = [](int i, int j, int k) { return static_cast<PolygonMesh::Index>((k * 4 + j) * 4 + i); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) m.add_vertex(Vec3(outer * (i / 3.0 - 0.5), outer * (j / 3.0 - 0.5), height * k));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j == 1) continue;
      m.add_face({id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)});
      m.add_face({id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)});
    }
  // A loop of grid points, counter-clockwise seen from +z; walls face right of travel
  // for the outer loop (outward) and, traversed the same way, inward for the hole.
  auto walls = [&](const std::vector<std::pair<int, int>>& loop, bool outward) {
    for (std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i0, j0] = loop[s];
      const auto [i1, j1] = loop[(s + 1) % loop.size()];
      if (outward)
        m.add_face({id(i0, j0, 0), id(i1, j1, 0), id(i1, j1, 1), id(i0, j0, 1)});
      else
        m.add_face({id(i1, j1, 0), id(i0, j0, 0), id(i0, j0, 1), id(i1, j1, 1)});
    }
  };
  walls({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {2, 3}, {1, 3}, {0, 3}, {0, 2}, {0, 1}}, true);
  walls({{1, 1}, {2, 1}, {2, 2}, {1, 2}}, false);
  return m;
}

inline tools::Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  tools::Quat q(g(rng), g(rng), g(rng), g(rng));
  return glm::normalize(q);
}

inline tools::Transform random_rigid(std::mt19937& rng, double max_offset) {
  std::uniform_real_distribution<double> u(-max_offset, max_offset);
  return {Vec3(u(rng), u(rng), u(rng)), random_rotation(rng), Vec3(1.0)};
}

}  // namespace snaptest
