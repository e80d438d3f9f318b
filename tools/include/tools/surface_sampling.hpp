// Uniform, area-weighted point samples on a polygon mesh's surface
// (3D Collage, Gal et al., section 5: "we uniformly point-sample the surfaces").
//
// Faces are triangulated (triangulate.hpp); a triangle is picked with
// probability proportional to its area by inverting the cumulative area
// table, and a point in it by the square-root warp of two uniforms, which is
// uniform over the triangle. Each sample keeps its face and that face's
// normal (samples on one flat polygon share one normal).
//
// Deterministic: the same mesh, count and seed give bit-identical samples on
// one machine. The generator is std::mt19937_64, whose output sequence the
// C++ standard fixes; uniforms are made from its top 53 bits by hand, since
// std::uniform_real_distribution is allowed to differ between standard
// libraries.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct SurfaceSample {
  Vec3 position{0.0};
  Vec3 normal{0.0};            ///< unit normal of the face the sample lies on
  PolygonMesh::Index face = 0;
};

struct SurfaceSampling {
  std::vector<SurfaceSample> samples;
  double total_area = 0.0;    ///< of the faces sampled; each sample stands for total_area / count
};

/// `count` samples on `mesh`, in the order drawn.
/// \pre the mesh has positive area when count > 0.
/// \throw std::invalid_argument when count > 0 and the mesh has no face of
///        positive area, or a coordinate is not finite.
[[nodiscard]] SurfaceSampling sample_surface(const PolygonMesh& mesh, std::size_t count, std::uint64_t seed);

/// Points on a regular barycentric lattice of every triangle, no two lattice
/// neighbours further apart than `spacing`: a deterministic covering of the
/// surface (for marking every voxel the surface crosses), not uniform in count.
/// \pre spacing > 0. At most `max_points` are made; more throws.
/// \throw std::invalid_argument on a non-positive spacing or when more than max_points are needed.
[[nodiscard]] std::vector<Vec3> lattice_points_on_surface(const PolygonMesh& mesh, double spacing,
                                                          std::size_t max_points = 20'000'000);

/// The generator the collage code shares, so that every stage draws the same
/// numbers on every standard library: uniform in [0, 1) from the top 53 bits.
class UniformRng {
 public:
  explicit UniformRng(std::uint64_t seed) : engine_(seed) {}
  double next() { return double(engine_() >> 11) * 0x1.0p-53; }
  std::uint64_t next_u64() { return engine_(); }

 private:
  std::mt19937_64 engine_;  // its sequence for a given seed is fixed by the standard
};

}  // namespace tools
