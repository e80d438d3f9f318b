// The collage target: samples, patches and the biased distance field D_T.
#include <chrono>

#include "collage_internal.hpp"
#include "tools/surface_sampling.hpp"

namespace tools {

using namespace collage_detail;

CollageTarget prepare_target(const PolygonMesh& mesh, const TargetOptions& o, const CollageControl& control) {
  if (o.samples < 64 || o.samples > 2'000'000) throw CollageError("prepare_target: samples must be in [64, 2e6]");
  if (o.patch_centres < 1 || o.patch_centres > o.samples) throw CollageError("prepare_target: patch_centres must be in [1, samples]");
  if (o.coverage_samples < 16 || o.coverage_samples > 1'000'000)
    throw CollageError("prepare_target: coverage_samples must be in [16, 1e6]");
  if (o.field_resolution < 8 || o.field_resolution > 512) throw CollageError("prepare_target: field_resolution must be in [8, 512]");
  if (!(o.field_margin >= 0.0 && o.field_margin <= 2.0)) throw CollageError("prepare_target: field_margin must be in [0, 2]");
  if (o.min_patch_points < 4) throw CollageError("prepare_target: min_patch_points must be at least 4");
  check_radii(o.patch_radii, "prepare_target");
  check_mesh(mesh, "prepare_target");
  poll(control, "target", 0.0);

  CollageTarget t;
  t.options = o;
  const SurfaceSampling s = sample_surface(mesh, 0, 0);
  if (!(s.total_area > 0.0)) throw CollageError("prepare_target: the target has no surface (no face of positive area)");
  t.area = s.total_area;
  t.bounds = mesh.bounding_box();
  t.diagonal = t.bounds.diagonal();
  t.ground = t.bounds.min.y;
  t.box_diagonal = oriented_bounding_box(mesh).diagonal();
  if (!(t.diagonal > 0.0)) throw CollageError("prepare_target: the target has no extent");

  const SurfaceSampling patch_samples = sample_surface(mesh, o.samples, o.seed);
  std::vector<Vec3> points;
  points.reserve(patch_samples.samples.size());
  for (const auto& p : patch_samples.samples) points.push_back(p.position);
  t.patch_centres.assign(points.begin(), points.begin() + std::ptrdiff_t(o.patch_centres));
  t.surface_points = points;
  const SurfaceSampling cover = sample_surface(mesh, o.coverage_samples, o.seed ^ 0x5851f42d4c957f2dull);
  for (const auto& p : cover.samples) t.coverage_samples.push_back(p.position);

  std::vector<double> radii;
  for (double r : o.patch_radii) radii.push_back(r * t.box_diagonal);
  t.patches = compute_patches(points, o.patch_centres, radii, o.min_patch_points, o.tolerances, control, "target patches");

  // D_T's distances: surface voxels are those a lattice on the faces (finer
  // than half a voxel) touches, so a face crossing a voxel marks it.
  t.grid = VoxelGrid::around(t.bounds, o.field_resolution, o.field_margin * t.diagonal);
  t.surface = mark_points(t.grid, lattice_points_on_surface(mesh, 0.5 * t.grid.cell));
  poll(control, "target field", 0.3);
  const std::vector<float> d2 = squared_distance_transform(t.surface, t.grid.dims);
  const std::vector<std::uint8_t> inside = inside_voxels(mesh, t.grid);
  poll(control, "target field", 0.8);
  t.signed_distance.resize(d2.size());
  double mu = 0.0;
  for (std::size_t v = 0; v < d2.size(); ++v) {
    const double d = t.surface[v] ? 0.0 : std::sqrt(double(d2[v])) * t.grid.cell;
    t.signed_distance[v] = float(inside[v] && !t.surface[v] ? -d : d);
    if (inside[v] && !t.surface[v]) mu = std::max(mu, d);
  }
  // A target with no interior (a single sheet) still gets a narrow inside band.
  t.max_depth = mu > 0.0 ? mu : t.grid.cell;
  t.inner_value.resize(d2.size());
  t.outside_x.resize(d2.size());
  const double sigma = 0.01 * t.max_depth;
  for (std::size_t v = 0; v < d2.size(); ++v) {
    const double d = double(t.signed_distance[v]);
    if (t.surface[v]) {
      t.inner_value[v] = 1.0f, t.outside_x[v] = -1.0f;
    } else if (d < 0.0) {
      t.inner_value[v] = float(std::exp(-d * d / (2.0 * sigma * sigma))), t.outside_x[v] = -1.0f;
    } else {
      t.inner_value[v] = 0.0f, t.outside_x[v] = float(d / t.diagonal);
    }
  }
  poll(control, "target", 1.0);
  return t;
}

double biased_field(const CollageTarget& t, const Vec3& p, double alpha) {
  double beyond = 0.0;
  const glm::ivec3 v = t.grid.locate(p, &beyond);
  const std::size_t i = t.grid.index(v.x, v.y, v.z);
  if (beyond == 0.0 && t.surface[i]) return 1.0;
  const double d = double(t.signed_distance[i]);
  if (d < 0.0 && beyond == 0.0) {
    const double sigma = 0.01 * t.max_depth;
    return std::exp(-d * d / (2.0 * sigma * sigma));
  }
  // Beyond the grid: the distance at the border voxel plus the way out to p.
  return 1.0 - alpha * (std::max(d, 0.0) + beyond) / t.diagonal;
}

}  // namespace tools
