// Helpers the collage sources share (not installed: tools/src only).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "tools/collage.hpp"

namespace tools::collage_detail {

inline void poll(const CollageControl& control, std::string_view stage, double fraction) {
  if (control.cancel && control.cancel->load(std::memory_order_relaxed)) throw CollageCancelled();
  if (control.progress && !control.progress(stage, fraction)) throw CollageCancelled();
}

inline void check_mesh(const PolygonMesh& mesh, const char* what) {
  if (mesh.face_count() == 0) throw CollageError(std::string(what) + ": the mesh is empty (no faces)");
  for (const Vec3& p : mesh.positions())
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw CollageError(std::string(what) + ": a vertex coordinate is not finite");
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Points bucketed in a uniform grid, for sphere queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
    for (const Vec3& p : points) box_.extend(p);
    for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, int(std::floor(box_.size()[a] / cell)) + 1);
    const std::size_t n = std::size_t(dims_[0]) * dims_[1] * dims_[2];
    start_.assign(n + 1, 0);
    std::vector<std::uint32_t> cell_of(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell_of[i] = std::uint32_t(cell_index(points[i]));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < n; ++c) start_[c + 1] += start_[c];
    order_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) order_[fill[cell_of[i]]++] = std::uint32_t(i);
  }

  /// Indices of the points within r of c, ascending by index.
  void within(const Vec3& c, double r, std::vector<std::uint32_t>& out) const {
    out.clear();
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(int(std::floor((c[a] - r - box_.min[a]) / cell_)), 0, dims_[a] - 1);
      hi[a] = std::clamp(int(std::floor((c[a] + r - box_.min[a]) / cell_)), 0, dims_[a] - 1);
    }
    const double r2 = r * r;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t cidx = (std::size_t(k) * dims_[1] + j) * dims_[0] + i;
          for (std::uint32_t s = start_[cidx]; s < start_[cidx + 1]; ++s) {
            const Vec3 d = points_[order_[s]] - c;
            if (glm::dot(d, d) <= r2) out.push_back(order_[s]);
          }
        }
    std::sort(out.begin(), out.end());
  }

 private:
  std::size_t cell_index(const Vec3& p) const {
    int ijk[3];
    for (int a = 0; a < 3; ++a) ijk[a] = std::clamp(int(std::floor((p[a] - box_.min[a]) / cell_)), 0, dims_[a] - 1);
    return (std::size_t(ijk[2]) * dims_[1] + ijk[1]) * dims_[0] + ijk[0];
  }
  const std::vector<Vec3>& points_;
  double cell_;
  Aabb box_;
  int dims_[3]{1, 1, 1};
  std::vector<std::uint32_t> start_, order_;
};

/// Patches around each centre for each radius (absolute), both frame modes.
/// Points of a patch are in ascending sample order, so the moments sum in a fixed order.
inline PatchSet compute_patches(const std::vector<Vec3>& samples, std::size_t centres, const std::vector<double>& radii,
                                std::size_t min_points, const FrameTolerances& tol, const CollageControl& control,
                                std::string_view stage) {
  PatchSet set;
  if (radii.empty() || samples.empty()) return set;
  const double rmax = *std::max_element(radii.begin(), radii.end());
  const PointGrid grid(samples, rmax * 0.5);
  std::vector<std::uint32_t> ids;
  std::vector<Vec3> pts;
  centres = std::min(centres, samples.size());
  for (std::size_t c = 0; c < centres; ++c) {
    if ((c & 31) == 0) poll(control, stage, double(c) / double(centres));
    for (std::size_t r = 0; r < radii.size(); ++r) {
      grid.within(samples[c], radii[r], ids);
      if (ids.size() < min_points) continue;
      pts.clear();
      for (std::uint32_t i : ids) pts.push_back(samples[i]);
      for (FrameMode mode : {FrameMode::upright, FrameMode::free}) {
        PatchRecord rec;
        if (!canonical_frame(pts, mode, rec.frame, tol)) continue;
        rec.moments = moment_descriptor(pts, rec.frame);
        rec.centre = std::uint32_t(c);
        rec.radius = std::uint8_t(r);
        (mode == FrameMode::upright ? set.upright : set.free).push_back(rec);
      }
    }
  }
  return set;
}

inline void check_radii(const std::vector<double>& radii, const char* what) {
  if (radii.empty() || radii.size() > 32) throw CollageError(std::string(what) + ": need 1 to 32 patch radii");
  for (double r : radii)
    if (!(r > 0.0 && r <= 1.0)) throw CollageError(std::string(what) + ": patch radii must be in (0, 1]");
}

/// Trilinear interpolation of a per-voxel field at p (voxel values sit at voxel centres); p clamped into the grid.
inline double trilinear(const VoxelGrid& g, const std::vector<float>& f, const Vec3& p) {
  const Vec3 t = (p - g.origin) / g.cell - 0.5;
  int i0[3];
  double w[3];
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(t[a], 0.0, double(g.dims[a] - 1));
    i0[a] = std::min(int(std::floor(c)), std::max(g.dims[a] - 2, 0));
    w[a] = g.dims[a] > 1 ? c - i0[a] : 0.0;
  }
  double v = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int i = std::min(i0[0] + dx, g.dims[0] - 1), j = std::min(i0[1] + dy, g.dims[1] - 1),
                  k = std::min(i0[2] + dz, g.dims[2] - 1);
        const double wt = (dx ? w[0] : 1 - w[0]) * (dy ? w[1] : 1 - w[1]) * (dz ? w[2] : 1 - w[2]);
        v += wt * double(f[g.index(i, j, k)]);
      }
  return v;
}

}  // namespace tools::collage_detail
