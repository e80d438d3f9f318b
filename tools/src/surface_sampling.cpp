#include "tools/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "tools/triangulate.hpp"

namespace tools {

SurfaceSampling sample_surface(const PolygonMesh& mesh, std::size_t count, std::uint64_t seed) {
  SurfaceSampling out;
  for (const Vec3& p : mesh.positions())
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("sample_surface: a vertex coordinate is not finite");
  const Triangulation tri = triangulate(mesh);
  // Cumulative areas: a binary search over them turns one uniform into an
  // area-weighted triangle choice.
  std::vector<double> cumulative(tri.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& v = tri.triangles[t];
    const Vec3 a = mesh.position(v[0]), b = mesh.position(v[1]), c = mesh.position(v[2]);
    total += 0.5 * glm::length(glm::cross(b - a, c - a));
    cumulative[t] = total;
  }
  out.total_area = total;
  if (count == 0) return out;
  if (!(total > 0.0)) throw std::invalid_argument("sample_surface: the mesh has no face of positive area");
  const auto& normals = mesh.face_normals();
  UniformRng rng(seed);
  out.samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = rng.next() * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    if (it == cumulative.end()) --it;
    const std::size_t t = std::size_t(it - cumulative.begin());
    const auto& v = tri.triangles[t];
    const Vec3 a = mesh.position(v[0]), b = mesh.position(v[1]), c = mesh.position(v[2]);
    // sqrt warp: (1 - su, su (1 - w), su w) is uniform over the triangle.
    const double su = std::sqrt(rng.next()), w = rng.next();
    SurfaceSample s;
    s.position = a * (1.0 - su) + b * (su * (1.0 - w)) + c * (su * w);
    s.face = tri.triangle_face[t];
    s.normal = normals[s.face];
    out.samples.push_back(s);
  }
  return out;
}

std::vector<Vec3> lattice_points_on_surface(const PolygonMesh& mesh, double spacing, std::size_t max_points) {
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice_points_on_surface: spacing must be positive");
  const Triangulation tri = triangulate(mesh);
  std::vector<Vec3> points;
  for (const auto& v : tri.triangles) {
    const Vec3 a = mesh.position(v[0]), b = mesh.position(v[1]), c = mesh.position(v[2]);
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    const double steps = std::ceil(longest / spacing);
    if (!std::isfinite(steps)) throw std::invalid_argument("lattice_points_on_surface: a coordinate is not finite");
    const int n = std::max(1, int(steps));
    const std::size_t here = std::size_t(n + 1) * std::size_t(n + 2) / 2;
    if (points.size() + here > max_points)
      throw std::invalid_argument("lattice_points_on_surface: more than max_points lattice points needed");
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n - i; ++j) {
        const double u = double(i) / n, w = double(j) / n;
        points.push_back(a + (b - a) * u + (c - a) * w);
      }
  }
  return points;
}

}  // namespace tools
