#include "tools/snap_faces.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "tools/polygon2d.hpp"

#include "polygon_overlap.hpp"

namespace tools {

namespace {

using Loops2 = std::vector<std::vector<Vec2>>;
using Loops3 = std::vector<std::vector<Vec3>>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double elapsed_us(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - since).count();
}

// Angle in [0, 2 pi).
double wrap_two_pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

Vec2 rotate(const Vec2& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

struct Edge2 {
  double angle;  // of the edge vector, radians
  double length;
};

std::vector<Edge2> boundary_edges(const Loops2& loops) {
  std::vector<Edge2> edges;
  for (const auto& loop : loops) {
    if (loop.size() < 3) continue;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 e = loop[(i + 1) % loop.size()] - loop[i];
      const double len = glm::length(e);
      if (len > 0.0) edges.push_back({std::atan2(e.y, e.x), len});
    }
  }
  return edges;
}

// Central second moments of the area (Green's theorem over the loops, the
// largest taken counter-clockwise as the outer boundary, the rest clockwise
// as holes). Returns the major axis angle and the anisotropy (l1-l2)/(l1+l2).
std::pair<double, double> principal_axis(const Loops2& loops) {
  std::size_t outer = 0;
  for (std::size_t i = 1; i < loops.size(); ++i)
    if (std::abs(signed_area(loops[i])) > std::abs(signed_area(loops[outer]))) outer = i;
  double area = 0.0, cx = 0.0, cy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    if (loop.size() < 3) continue;
    const double sign = (signed_area(loop) >= 0.0) == (l == outer) ? 1.0 : -1.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 p = loop[i], q = loop[(i + 1) % loop.size()];
      const double c = sign * (p.x * q.y - q.x * p.y);
      area += c / 2.0;
      cx += (p.x + q.x) * c / 6.0;
      cy += (p.y + q.y) * c / 6.0;
      sxx += (p.x * p.x + p.x * q.x + q.x * q.x) * c / 12.0;
      syy += (p.y * p.y + p.y * q.y + q.y * q.y) * c / 12.0;
      sxy += (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y) * c / 24.0;
    }
  }
  if (!(area > 0.0)) return {0.0, 0.0};
  cx /= area;
  cy /= area;
  sxx -= area * cx * cx;
  syy -= area * cy * cy;
  sxy -= area * cx * cy;
  const double trace = sxx + syy;
  if (!(trace > 0.0)) return {0.0, 0.0};
  const double spread = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  return {0.5 * std::atan2(2.0 * sxy, sxx - syy), spread / trace};
}

Loops2 project(const Loops3& loops, const Vec3& origin, const Vec3& u, const Vec3& v) {
  Loops2 out;
  out.reserve(loops.size());
  for (const auto& loop : loops) {
    std::vector<Vec2> flat;
    flat.reserve(loop.size());
    for (const Vec3& p : loop) flat.emplace_back(glm::dot(p - origin, u), glm::dot(p - origin, v));
    out.push_back(std::move(flat));
  }
  return out;
}

// Bounding rectangle of the loops in a frame turned by `angle`.
Vec2 extent_along(const Loops2& loops, double angle) {
  Vec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& loop : loops)
    for (const Vec2& p : loop) {
      const Vec2 q = rotate(p, -angle);
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
  return lo.x <= hi.x ? hi - lo : Vec2(0.0);
}

double resize_factor(AutoResize mode, const Loops2& master, const Loops2& slave, double master_area, double slave_area,
                     double frame_angle) {
  double s = 1.0;
  if (mode == AutoResize::match_area) {
    s = std::sqrt(master_area / slave_area);
  } else if (mode == AutoResize::fit_inside) {
    const Vec2 em = extent_along(master, frame_angle), es = extent_along(slave, frame_angle);
    const double rx = es.x > 0.0 ? em.x / es.x : std::numeric_limits<double>::infinity();
    const double ry = es.y > 0.0 ? em.y / es.y : std::numeric_limits<double>::infinity();
    s = std::min(rx, ry);
  }
  return std::isfinite(s) && s > 0.0 ? s : 1.0;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

FitScore fit_score(const Loops2& master, const Loops2& slave, double master_area, double slave_area) {
  FitScore fit;
  if (const auto overlap = detail::intersection_area(master, slave)) {
    fit.master_covered = std::clamp(*overlap / master_area, 0.0, 1.0);
    fit.slave_covered = std::clamp(*overlap / slave_area, 0.0, 1.0);
  } else {
    fit.master_covered = fit.slave_covered = kNaN;
  }

  // Residual angle: each slave edge against the nearest master edge line.
  std::vector<double> master_lines;
  for (const Edge2& e : boundary_edges(master)) master_lines.push_back(std::fmod(wrap_two_pi(e.angle), std::numbers::pi));
  std::sort(master_lines.begin(), master_lines.end());
  double weighted = 0.0, total = 0.0;
  for (const Edge2& e : boundary_edges(slave)) {
    if (master_lines.empty()) break;
    const double a = std::fmod(wrap_two_pi(e.angle), std::numbers::pi);
    auto it = std::lower_bound(master_lines.begin(), master_lines.end(), a);
    // Neighbours on both sides, wrapping at pi.
    const double above = it == master_lines.end() ? master_lines.front() + std::numbers::pi : *it;
    const double below = it == master_lines.begin() ? master_lines.back() - std::numbers::pi : *(it - 1);
    weighted += e.length * std::min(above - a, a - below);
    total += e.length;
  }
  fit.residual_angle = total > 0.0 ? weighted / total : 0.0;

  // Residual offset: slave outline vertices to the master outline.
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& sloop : slave)
    for (const Vec2& p : sloop) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& mloop : master)
        for (std::size_t i = 0; i < mloop.size(); ++i)
          best = std::min(best, point_segment_distance(p, mloop[i], mloop[(i + 1) % mloop.size()]));
      if (std::isfinite(best)) {
        sum += best;
        ++count;
      }
    }
  fit.residual_offset = count > 0 ? sum / static_cast<double>(count) : 0.0;
  return fit;
}

void check_face(const AttachableFace& face, const char* side) {
  const bool ok = face.area > 0.0 && std::isfinite(face.area) && glm::length(face.normal) > 0.5 && !face.boundary.empty();
  if (!ok)
    throw std::invalid_argument(std::string("the ") + side +
                                "'s attachable face has no area or no boundary, so there is nothing to align it by");
}

}  // namespace

FaceDirection dominant_direction(const Loops2& loops, const SnapOptions& options) {
  FaceDirection dir;
  const std::vector<Edge2> edges = boundary_edges(loops);
  const double total = std::accumulate(edges.begin(), edges.end(), 0.0, [](double s, const Edge2& e) { return s + e.length; });
  if (!(total > 0.0)) return dir;

  const int bins = std::max(8, options.histogram_bins);
  std::vector<double> histogram(bins);
  std::vector<int> bin_of(edges.size());
  for (int k = 2; k <= options.max_symmetry_order; k += 2) {
    // Beyond 4-fold, only near-regular polygons qualify: with many orders to
    // try, a lower bar would find chance coincidences between few edges.
    const double needed = k <= 4 ? options.peak_share : std::max(options.peak_share, 0.9);
    std::fill(histogram.begin(), histogram.end(), 0.0);
    for (std::size_t i = 0; i < edges.size(); ++i) {
      bin_of[i] = std::min(bins - 1, static_cast<int>(wrap_two_pi(k * edges[i].angle) / kTwoPi * bins));
      histogram[bin_of[i]] += edges[i].length;
    }
    int peak = 0;
    double peak_mass = -1.0;
    for (int b = 0; b < bins; ++b) {
      const double mass = histogram[(b + bins - 1) % bins] + histogram[b] + histogram[(b + 1) % bins];
      if (mass > peak_mass) {
        peak_mass = mass;
        peak = b;
      }
    }
    if (peak_mass < needed * total) continue;
    // Refine: circular mean of k * angle over the edges inside the peak window.
    double c = 0.0, s = 0.0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const int d = (bin_of[i] - peak + bins) % bins;
      if (d == 0 || d == 1 || d == bins - 1) {
        c += edges[i].length * std::cos(k * edges[i].angle);
        s += edges[i].length * std::sin(k * edges[i].angle);
      }
    }
    dir.angle = std::atan2(s, c) / k;
    dir.order = k;
    dir.source = DirectionSource::edge_histogram;
    dir.peak_share = peak_mass / total;
    return dir;
  }

  const auto [axis, anisotropy] = principal_axis(loops);
  if (anisotropy > options.min_anisotropy) {
    dir.angle = axis;
    dir.order = 2;
    dir.source = DirectionSource::pca;
  }
  return dir;
}

SnapResult snap_attachable_faces(const AttachableFaces& faces, const Transform& slave_transform,
                                 const SnapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_face(faces.master, "master");
  check_face(faces.slave, "slave");
  SnapResult result;
  result.faces = faces;
  const AttachableFace& m = faces.master;
  const AttachableFace& s = faces.slave;

  // The master face's 2D frame (u, v, normal right-handed).
  const Vec3 n = m.normal;
  const auto [u, v] = plane_frame(n);

  // Phase 1: slave normal onto the reversed master normal.
  const Quat phase1 = rotation_between(s.normal, -n, u);
  result.phase1_angle = std::acos(std::clamp(glm::dot(s.normal, -n), -1.0, 1.0));

  const Loops2 master2 = project(m.boundary, m.centroid, u, v);
  Loops3 turned;
  turned.reserve(s.boundary.size());
  for (const auto& loop : s.boundary) {
    // After phase 1 the slave's loops wind clockwise about n: reverse them so
    // both faces' loops share one orientation in the frame.
    std::vector<Vec3> t;
    t.reserve(loop.size());
    for (auto it = loop.rbegin(); it != loop.rend(); ++it) t.push_back(phase1 * (*it - s.centroid));
    turned.push_back(std::move(t));
  }
  Loops2 slave2 = project(turned, Vec3(0.0), u, v);

  // Phase 2: turn about n so the dominant directions agree.
  result.master_face.direction = dominant_direction(master2, options);
  FaceDirection slave_dir = dominant_direction(slave2, options);
  double phi = 0.0;
  const FaceDirection& md = result.master_face.direction;
  if (options.align_edges && md.source != DirectionSource::none && slave_dir.source != DirectionSource::none) {
    const int period_order = std::lcm(md.order, slave_dir.order);
    phi = std::remainder(md.angle - slave_dir.angle, kTwoPi / period_order);
  }
  result.phase2_angle = phi;
  slave_dir.angle += phi;
  for (auto& loop : slave2)
    for (Vec2& p : loop) p = rotate(p, phi);

  result.scale = resize_factor(options.auto_resize, master2, slave2, m.area, s.area, md.angle);
  for (auto& loop : slave2)
    for (Vec2& p : loop) p *= result.scale;

  // One similarity about the slave face centroid: p -> c_m + k R (p - c_s).
  result.rotation = glm::normalize(glm::angleAxis(phi, n) * phase1);
  result.translation = m.centroid - s.centroid;
  result.delta.rotation = result.rotation;
  result.delta.scale = Vec3(result.scale);
  result.delta.translation = m.centroid - result.scale * (result.rotation * s.centroid);
  result.slave_transform = compose(result.delta, slave_transform);

  result.master_face.normal = m.normal;
  result.master_face.centroid = m.centroid;
  result.master_face.area = m.area;
  result.master_face.boundary = m.boundary;
  result.slave_face.normal = glm::normalize(result.rotation * s.normal);
  result.slave_face.centroid = result.delta.apply_point(s.centroid);
  result.slave_face.area = s.area * result.scale * result.scale;
  result.slave_face.direction = slave_dir;
  for (const auto& loop : s.boundary) {
    std::vector<Vec3> moved;
    moved.reserve(loop.size());
    for (const Vec3& p : loop) moved.push_back(result.delta.apply_point(p));
    result.slave_face.boundary.push_back(std::move(moved));
  }
  result.timings.align_us = elapsed_us(start);

  if (options.compute_fit) {
    const auto fit_start = std::chrono::steady_clock::now();
    result.fit = fit_score(master2, slave2, m.area, result.slave_face.area);
    result.timings.fit_us = elapsed_us(fit_start);
  } else {
    result.fit = {kNaN, kNaN, kNaN, kNaN};
  }
  result.timings.total_us = elapsed_us(start);
  return result;
}

SnapResult snap_faces(const SnapComponent& master, const SnapComponent& slave, const SnapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const AttachableFaces faces = find_attachable_faces(master, slave);
  const double find_us = elapsed_us(start);
  SnapResult result = snap_attachable_faces(faces, slave.transform, options);
  result.timings.find_faces_us = find_us;
  result.timings.total_us = elapsed_us(start);
  return result;
}

std::optional<DragSnap> snap_while_dragging(const SnapComponent& master, const SnapComponent& slave,
                                            const Transform& tentative_slave_transform, const SnapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  AttachableFaces faces;
  try {
    faces = find_attachable_faces(master, master.transform, slave, tentative_slave_transform);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // no centroid line, or nothing facing: not a pose that snaps
  }
  const double find_us = elapsed_us(start);
  const double size = std::min(faces.master.diameter, faces.slave.diameter);
  if (!(glm::length(faces.slave.centroid - faces.master.centroid) <= options.drag_distance_fraction * size))
    return std::nullopt;
  if (glm::dot(faces.slave.normal, -faces.master.normal) < std::cos(options.drag_max_normal_angle_radians))
    return std::nullopt;
  if (!(faces.master.area > 0.0) || !(faces.slave.area > 0.0) || faces.master.boundary.empty() ||
      faces.slave.boundary.empty())
    return std::nullopt;

  DragSnap drag;
  SnapOptions drag_options = options;
  drag_options.compute_fit = options.compute_fit && options.fit_while_dragging;
  drag.snap = snap_attachable_faces(faces, tentative_slave_transform, drag_options);
  drag.snap.timings.find_faces_us = find_us;
  drag.snap.timings.total_us = elapsed_us(start);
  drag.master_outline = drag.snap.master_face.boundary;
  drag.slave_outline = drag.snap.slave_face.boundary;
  return drag;
}

}  // namespace tools
