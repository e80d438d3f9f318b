#include "mesh_corpus.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "tools/mesh_measures.hpp"

namespace testcorpus {
namespace {

using Index = PolygonMesh::Index;

// Collects faces, then adds them oriented so the enclosed volume is positive:
// generators only need to get the winding consistent, not its sign.
struct Builder {
  PolygonMesh mesh;
  std::vector<std::vector<Index>> faces;

  Index vertex(const Vec3& p) { return mesh.add_vertex(p); }
  void face(std::vector<Index> f) { faces.push_back(std::move(f)); }
  PolygonMesh finish(bool orient_outward = true) {
    for (const auto& f : faces) mesh.add_face(f);
    if (orient_outward && tools::mesh_volume(mesh) < 0.0) {
      PolygonMesh flipped;
      for (const Vec3& p : mesh.positions()) flipped.add_vertex(p);
      for (auto f : faces) {
        std::reverse(f.begin(), f.end());
        flipped.add_face(f);
      }
      return flipped;
    }
    return std::move(mesh);
  }
};

void add_box(Builder& b, const Vec3& lo, const Vec3& hi, bool inward) {
  Index v[8];
  for (int i = 0; i < 8; ++i) v[i] = b.vertex({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  // Outward when seen from outside: counter-clockwise.
  std::vector<std::vector<Index>> quads = {
      {v[0], v[4], v[6], v[2]},  // -x
      {v[1], v[3], v[7], v[5]},  // +x
      {v[0], v[1], v[5], v[4]},  // -y
      {v[2], v[6], v[7], v[3]},  // +y
      {v[0], v[2], v[3], v[1]},  // -z
      {v[4], v[5], v[7], v[6]},  // +z
  };
  for (auto& q : quads) {
    if (inward) std::reverse(q.begin(), q.end());
    b.face(q);
  }
}

}  // namespace

PolygonMesh box(const Vec3& min, const Vec3& max) {
  Builder b;
  add_box(b, min, max, false);
  return b.finish(false);
}

void VoxelGrid::fill(int i0, int j0, int k0, int i1, int j1, int k1) {
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) set(i, j, k);
}

std::size_t VoxelGrid::count() const { return static_cast<std::size_t>(std::count(filled.begin(), filled.end(), 1)); }

PolygonMesh voxel_mesh(const VoxelGrid& grid, double cell, const Vec3& origin) {
  PolygonMesh mesh;
  std::unordered_map<std::int64_t, Index> vertex_at;
  auto vertex = [&](int x, int y, int z) {
    const std::int64_t key = (std::int64_t(x) * (grid.ny + 1) + y) * (grid.nz + 1) + z;
    auto [it, fresh] = vertex_at.try_emplace(key, 0);
    if (fresh) it->second = mesh.add_vertex(origin + cell * Vec3(x, y, z));
    return it->second;
  };
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (!grid.at(i, j, k)) continue;
        const int c[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (int dir : {-1, 1}) {
            int n[3] = {i, j, k};
            n[axis] += dir;
            if (grid.at(n[0], n[1], n[2])) continue;
            // Axes b, c with e_b x e_c = e_axis: counter-clockwise in (b, c) faces +axis.
            const int b = (axis + 1) % 3, d = (axis + 2) % 3;
            const int offsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            Index q[4];
            for (int m = 0; m < 4; ++m) {
              int p[3] = {c[0], c[1], c[2]};
              p[axis] += dir > 0 ? 1 : 0;
              p[b] += offsets[m][0];
              p[d] += offsets[m][1];
              q[m] = vertex(p[0], p[1], p[2]);
            }
            if (dir > 0)
              mesh.add_face({q[0], q[1], q[2], q[3]});
            else
              mesh.add_face({q[3], q[2], q[1], q[0]});
          }
      }
  return mesh;
}

VoxelGrid tower_with_hole(int n, int height) {
  VoxelGrid g(n, height, n);
  g.fill(0, 0, 0, n, height, n);
  for (int j = 1; j < height; ++j)
    for (int k = 1; k + 1 < n; ++k)
      for (int i = 1; i + 1 < n; ++i) g.set(i, j, k, false);
  return g;
}

VoxelGrid two_towers(int w, int h1, int h2, int gap) {
  VoxelGrid g(2 * w + gap, 1 + std::max(h1, h2), w);
  g.fill(0, 0, 0, 2 * w + gap, 1, w);
  g.fill(0, 1, 0, w, 1 + h1, w);
  g.fill(w + gap, 1, 0, 2 * w + gap, 1 + h2, w);
  return g;
}

PolygonMesh torus(double major_radius, double minor_radius, int major, int minor, const Vec3& centre) {
  Builder b;
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      const double u = 2.0 * std::numbers::pi * i / major, v = 2.0 * std::numbers::pi * j / minor;
      const double r = major_radius + minor_radius * std::cos(v);
      b.vertex(centre + Vec3(r * std::cos(u), minor_radius * std::sin(v), r * std::sin(u)));
    }
  auto id = [&](int i, int j) { return Index(((i + major) % major) * minor + (j + minor) % minor); };
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) b.face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return b.finish();
}

PolygonMesh uv_sphere(double radius, int rings, int segments, const Vec3& centre) {
  Builder b;
  const Index north = b.vertex(centre + Vec3(0, radius, 0));
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = std::numbers::pi * r / rings, phi = 2.0 * std::numbers::pi * s / segments;
      b.vertex(centre + radius * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)));
    }
  const Index south = b.vertex(centre + Vec3(0, -radius, 0));
  auto id = [&](int r, int s) { return Index(1 + (r - 1) * segments + (s + segments) % segments); };
  for (int s = 0; s < segments; ++s) b.face({north, id(1, s + 1), id(1, s)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) b.face({id(r, s), id(r, s + 1), id(r + 1, s + 1), id(r + 1, s)});
  for (int s = 0; s < segments; ++s) b.face({south, id(rings - 1, s), id(rings - 1, s + 1)});
  return b.finish();
}

PolygonMesh nested_shells(const Vec3& outer_min, const Vec3& outer_max, const Vec3& inner_min, const Vec3& inner_max) {
  Builder b;
  add_box(b, outer_min, outer_max, false);
  add_box(b, inner_min, inner_max, true);
  return b.finish(false);
}

PolygonMesh open_box(const Vec3& min, const Vec3& max) {
  Builder b;
  add_box(b, min, max, false);
  b.faces.erase(b.faces.begin() + 3);  // +y
  return b.finish(false);
}

PolygonMesh box_with_fin(const Vec3& min, const Vec3& max, double length) {
  Builder b;
  add_box(b, min, max, false);
  // Box vertices 5 and 7 are (max.x, min.y, max.z) and (max.x, max.y, max.z).
  const Index f0 = b.vertex({max.x + length, min.y, max.z}), f1 = b.vertex({max.x + length, max.y, max.z});
  b.face({5, f0, f1, 7});
  return b.finish(false);
}

PolygonMesh comb_prism(int teeth, double height) {
  const double w = 2.0 * teeth - 1.0;
  std::vector<tools::Vec2> outline = {{0, 0}, {w, 0}};
  for (int t = teeth - 1; t >= 0; --t) {
    outline.push_back({2.0 * t + 1, 3});
    outline.push_back({2.0 * t, 3});
    if (t > 0) {
      outline.push_back({2.0 * t, 1});
      outline.push_back({2.0 * t - 1, 1});
    }
  }
  return prism(outline, height);
}

PolygonMesh prism(const std::vector<tools::Vec2>& outline, double height) {
  Builder b;
  const Index n = static_cast<Index>(outline.size());
  for (const auto& p : outline) b.vertex({p.x, 0.0, p.y});
  for (const auto& p : outline) b.vertex({p.x, height, p.y});
  std::vector<Index> bottom, top;
  for (Index i = 0; i < n; ++i) bottom.push_back(i), top.push_back(2 * n - 1 - i);
  b.face(bottom);
  b.face(top);
  for (Index i = 0; i < n; ++i) {
    const Index j = (i + 1) % n;
    b.face({j, i, n + i, n + j});
  }
  return b.finish();
}

PolygonMesh triangulated(const PolygonMesh& mesh) {
  PolygonMesh out;
  out.materials() = mesh.materials();
  for (const Vec3& p : mesh.positions()) out.add_vertex(p);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto v = mesh.face(f);
    for (std::size_t i = 1; i + 1 < v.size(); ++i) out.add_face({v[0], v[i], v[i + 1]}, mesh.face_material(f));
  }
  return out;
}

EdgeCheck check_edges(const PolygonMesh& mesh) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> uses;
  EdgeCheck check;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto v = mesh.face(f);
    std::vector<Index> sorted(v.begin(), v.end());
    std::sort(sorted.begin(), sorted.end());
    check.degenerate_faces += std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Index a = v[i], b = v[(i + 1) % v.size()];
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      ++uses[key][a < b ? 0 : 1];
    }
  }
  check.edges = uses.size();
  for (const auto& [key, u] : uses) {
    const int total = u[0] + u[1];
    check.boundary += total == 1;
    check.non_manifold += total > 2;
    check.misoriented += total == 2 && u[0] != 1;
  }
  return check;
}

}  // namespace testcorpus
