#include "tools/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "tools/triangulate.hpp"

namespace tools {
namespace {

// One squared-distance pass along a line of n values (Felzenszwalb and
// Huttenlocher, "Distance Transforms of Sampled Functions", 2012).
void edt_1d(const float* f, float* d, int n, int* v, float* z) {
  const float inf = std::numeric_limits<float>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == inf) continue;  // not a site
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    float s;
    while (true) {  // terminates at k = 0, where z[0] = -inf
      const int p = v[k];
      s = ((f[q] + float(q) * float(q)) - (f[p] + float(p) * float(p))) / (2.0f * float(q - p));
      if (s <= z[k]) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = inf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < float(q)) ++j;
    const float dq = float(q - v[j]);
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

glm::ivec3 VoxelGrid::locate(const Vec3& p, double* outside) const {
  glm::ivec3 ijk;
  Vec3 clamped = p;
  for (int a = 0; a < 3; ++a) {
    const double lo = origin[a], hi = origin[a] + cell * dims[a];
    clamped[a] = std::clamp(p[a], lo, hi);
    int i = int(std::floor((p[a] - origin[a]) / cell));
    ijk[a] = std::clamp(i, 0, dims[a] - 1);
  }
  if (outside) *outside = glm::length(p - clamped);
  return ijk;
}

VoxelGrid VoxelGrid::around(const Aabb& box, int resolution, double margin) {
  if (box.empty() || resolution < 2 || !(margin >= 0.0)) throw std::invalid_argument("VoxelGrid::around: bad box, resolution or margin");
  const Vec3 size = box.size() + 2.0 * margin;
  const double longest = std::max({size.x, size.y, size.z});
  if (!(longest > 0.0) || !std::isfinite(longest)) throw std::invalid_argument("VoxelGrid::around: box has no size");
  VoxelGrid g;
  g.cell = longest / resolution;
  for (int a = 0; a < 3; ++a) g.dims[a] = std::max(1, int(std::ceil(size[a] / g.cell - 1e-9)));
  // Centre the voxels on the box so that both margins are equal.
  g.origin = box.center() - Vec3(g.dims) * (0.5 * g.cell);
  return g;
}

std::vector<std::uint8_t> mark_points(const VoxelGrid& grid, const std::vector<Vec3>& points) {
  std::vector<std::uint8_t> marked(grid.count(), 0);
  for (const Vec3& p : points) {
    double out = 0.0;
    const glm::ivec3 v = grid.locate(p, &out);
    if (out == 0.0) marked[grid.index(v.x, v.y, v.z)] = 1;
  }
  return marked;
}

std::vector<std::uint8_t> inside_voxels(const PolygonMesh& mesh, const VoxelGrid& grid) {
  const Triangulation tri = triangulate(mesh);
  std::vector<std::uint8_t> votes(grid.count(), 0);
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int nu = grid.dims[u], nw = grid.dims[w], na = grid.dims[axis];
    // Crossings per column: (position along axis, +1 entering / -1 leaving going +axis).
    std::vector<std::vector<std::pair<double, int>>> columns(std::size_t(nu) * std::size_t(nw));
    // Fixed irrational offsets keep column centres off mesh edges that lie on round coordinates.
    const double off_u = 0.5 + 1.41421356e-4, off_w = 0.5 + 1.73205081e-4;
    for (const auto& t : tri.triangles) {
      const Vec3 a = mesh.position(t[0]), b = mesh.position(t[1]), c = mesh.position(t[2]);
      const Vec3 n = glm::cross(b - a, c - a);
      if (n[axis] == 0.0) continue;
      const int sign = n[axis] < 0.0 ? +1 : -1;  // normal against +axis: the ray enters
      const double umin = std::min({a[u], b[u], c[u]}), umax = std::max({a[u], b[u], c[u]});
      const double wmin = std::min({a[w], b[w], c[w]}), wmax = std::max({a[w], b[w], c[w]});
      const int i0 = std::max(0, int(std::ceil((umin - grid.origin[u]) / grid.cell - off_u)));
      const int i1 = std::min(nu - 1, int(std::floor((umax - grid.origin[u]) / grid.cell - off_u)));
      const int j0 = std::max(0, int(std::ceil((wmin - grid.origin[w]) / grid.cell - off_w)));
      const int j1 = std::min(nw - 1, int(std::floor((wmax - grid.origin[w]) / grid.cell - off_w)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double pu = grid.origin[u] + (i + off_u) * grid.cell, pw = grid.origin[w] + (j + off_w) * grid.cell;
          // Barycentric test in the (u, w) projection.
          const double d1 = (b[u] - a[u]) * (pw - a[w]) - (b[w] - a[w]) * (pu - a[u]);
          const double d2 = (c[u] - b[u]) * (pw - b[w]) - (c[w] - b[w]) * (pu - b[u]);
          const double d3 = (a[u] - c[u]) * (pw - c[w]) - (a[w] - c[w]) * (pu - c[u]);
          const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
          if (neg && pos) continue;
          // Plane: n . (x - a) = 0, solved for the axis coordinate.
          const double t_axis = a[axis] - (n[u] * (pu - a[u]) + n[w] * (pw - a[w])) / n[axis];
          columns[std::size_t(j) * std::size_t(nu) + std::size_t(i)].emplace_back(t_axis, sign);
        }
    }
    for (int j = 0; j < nw; ++j)
      for (int i = 0; i < nu; ++i) {
        auto& col = columns[std::size_t(j) * std::size_t(nu) + std::size_t(i)];
        if (col.empty()) continue;
        std::sort(col.begin(), col.end());
        int total = 0;
        for (const auto& c : col) total += c.second;
        std::size_t next = 0;
        int wind = 0;
        for (int s = 0; s < na; ++s) {
          const double pos = grid.origin[axis] + (s + 0.5) * grid.cell;
          while (next < col.size() && col[next].first < pos) wind += col[next++].second;
          // From -infinity the winding is `wind`; a ray from +infinity meets
          // the crossings above in reverse, each entering where this one leaves.
          const int from_below = wind, from_above = -(total - wind);
          int ijk[3];
          ijk[axis] = s;
          ijk[u] = i;
          ijk[w] = j;
          std::uint8_t& vote = votes[grid.index(ijk[0], ijk[1], ijk[2])];
          vote = std::uint8_t(vote + (from_below != 0) + (from_above != 0));
        }
      }
  }
  std::vector<std::uint8_t> inside(grid.count());
  for (std::size_t v = 0; v < inside.size(); ++v) inside[v] = votes[v] >= 4 ? 1 : 0;
  return inside;
}

std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& marked, const glm::ivec3& dims) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t count = std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
  if (marked.size() != count) throw std::invalid_argument("squared_distance_transform: size mismatch");
  std::vector<float> d(count);
  for (std::size_t i = 0; i < count; ++i) d[i] = marked[i] ? 0.0f : inf;
  const int longest = std::max({dims.x, dims.y, dims.z});
  const auto len = static_cast<std::size_t>(longest);
  std::vector<float> f(len), out(len), z(len + 1);
  std::vector<int> v(len);
  const std::size_t stride[3] = {1, std::size_t(dims.x), std::size_t(dims.x) * std::size_t(dims.y)};
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int n = dims[axis];
    for (int j = 0; j < dims[w]; ++j)
      for (int i = 0; i < dims[u]; ++i) {
        const std::size_t base = std::size_t(i) * stride[u] + std::size_t(j) * stride[w];
        for (int s = 0; s < n; ++s) f[std::size_t(s)] = d[base + std::size_t(s) * stride[axis]];
        edt_1d(f.data(), out.data(), n, v.data(), z.data());
        for (int s = 0; s < n; ++s) d[base + std::size_t(s) * stride[axis]] = out[std::size_t(s)];
      }
  }
  return d;
}

}  // namespace tools
