// Generated meshes for the normal-metadata, planar-region and Bezier tests.
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <span>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>

#include "tools/polygon_mesh.hpp"

namespace testmeshes {

using tools::PolygonMesh;
using tools::Vec3;
using Index = PolygonMesh::Index;

/// Welds vertices on an integer lattice so generated faces share vertices.
class LatticeBuilder {
 public:
  explicit LatticeBuilder(PolygonMesh& mesh, double step = 1.0) : mesh_(mesh), step_(step) {}
  Index vertex(int x, int y, int z) {
    auto [it, inserted] = ids_.try_emplace(std::make_tuple(x, y, z), 0);
    if (inserted) it->second = mesh_.add_vertex(Vec3(x, y, z) * step_);
    return it->second;
  }

 private:
  PolygonMesh& mesh_;
  double step_;
  std::map<std::tuple<int, int, int>, Index> ids_;
};

/// Closed axis-aligned box [0,nx]x[0,ny]x[0,nz] (times step), each side split
/// into unit quads, outward normals, shared vertices.
inline PolygonMesh split_box(int nx, int ny, int nz, double step = 1.0) {
  PolygonMesh m;
  LatticeBuilder b(m, step);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      m.add_face({b.vertex(i, j, 0), b.vertex(i, j + 1, 0), b.vertex(i + 1, j + 1, 0), b.vertex(i + 1, j, 0)});
      m.add_face({b.vertex(i, j, nz), b.vertex(i + 1, j, nz), b.vertex(i + 1, j + 1, nz), b.vertex(i, j + 1, nz)});
    }
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      m.add_face({b.vertex(i, 0, k), b.vertex(i + 1, 0, k), b.vertex(i + 1, 0, k + 1), b.vertex(i, 0, k + 1)});
      m.add_face({b.vertex(i, ny, k), b.vertex(i, ny, k + 1), b.vertex(i + 1, ny, k + 1), b.vertex(i + 1, ny, k)});
    }
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k) {
      m.add_face({b.vertex(0, j, k), b.vertex(0, j, k + 1), b.vertex(0, j + 1, k + 1), b.vertex(0, j + 1, k)});
      m.add_face({b.vertex(nx, j, k), b.vertex(nx, j + 1, k), b.vertex(nx, j + 1, k + 1), b.vertex(nx, j, k + 1)});
    }
  return m;
}

/// The mesh with every face repeated `copies` times over the same vertices
/// (face f of copy c is face c * face_count + f): the stacked duplicates of
/// careless exports, and of a file instancing one part many times in place.
inline PolygonMesh coincident_copies(const PolygonMesh& once, int copies) {
  PolygonMesh m = once;
  for (int c = 1; c < copies; ++c)
    for (Index f = 0; f < once.face_count(); ++f) {
      const auto verts = once.face(f);
      m.add_face(std::vector<Index>(verts.begin(), verts.end()));
    }
  return m;
}

/// Flat unit quads in the z=0 plane (normal +z) at the given (x, y) cells.
inline PolygonMesh flat_cells(const std::vector<std::pair<int, int>>& cells) {
  PolygonMesh m;
  LatticeBuilder b(m);
  for (auto [x, y] : cells)
    m.add_face({b.vertex(x, y, 0), b.vertex(x + 1, y, 0), b.vertex(x + 1, y + 1, 0), b.vertex(x, y + 1, 0)});
  return m;
}

/// Closed prism over a regular n-gon: n side quads and two n-gon caps.
inline PolygonMesh cylinder(int n, double radius = 1.0, double height = 2.0) {
  PolygonMesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    m.add_vertex(Vec3(radius * std::cos(a), radius * std::sin(a), 0.0));
    m.add_vertex(Vec3(radius * std::cos(a), radius * std::sin(a), height));
  }
  std::vector<Index> bottom, top;
  for (int i = 0; i < n; ++i) {
    const Index b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * ((i + 1) % n), t1 = b1 + 1;
    m.add_face({b0, b1, t1, t0});
    top.push_back(t0);
    bottom.insert(bottom.begin(), b0);
  }
  m.add_face(bottom);
  m.add_face(top);
  return m;
}

/// Signed area of a vertex loop seen from direction n.
inline double signed_area(const PolygonMesh& m, std::span<const Index> loop, const Vec3& n) {
  Vec3 s(0.0);
  const Vec3 o = m.position(loop[0]);
  for (std::size_t i = 0; i < loop.size(); ++i)
    s += glm::cross(m.position(loop[i]) - o, m.position(loop[(i + 1) % loop.size()]) - o);
  return 0.5 * glm::dot(s, n);
}

/// Unit vector at angle `degrees` from +z, tilted towards +x.
inline Vec3 tilted_z(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return Vec3(std::sin(a), 0.0, std::cos(a));
}

}  // namespace testmeshes
