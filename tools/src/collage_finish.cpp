// Architectural finish: nearly touching collage elements snapped onto each other.
#include "tools/collage_finish.hpp"

#include <chrono>
#include <map>
#include <memory>

#include <glm/gtc/quaternion.hpp>

#include "collage_internal.hpp"
#include "tools/attachable_face.hpp"
#include "tools/snap_faces.hpp"

namespace tools {

using namespace collage_detail;

namespace {

std::array<Vec3, 8> box_corners(const Aabb& b) {
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k)
    c[std::size_t(k)] = Vec3((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
  return c;
}

Aabb world_box(const Aabb& local, const Transform& t) {
  Aabb w;
  for (const Vec3& c : box_corners(local)) w.extend(t.apply_point(c));
  return w;
}

double box_gap(const Aabb& a, const Aabb& b) {
  double g2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = std::max({0.0, a.min[i] - b.max[i], b.min[i] - a.max[i]});
    g2 += d * d;
  }
  return std::sqrt(g2);
}

}  // namespace

FinishReport finish_architectural(CollageResult& result, const CollageMatches& matches, std::span<const PolygonMesh> elements,
                                  const FinishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!matches.target || !matches.library) throw CollageError("finish_architectural: matches without target or library");
  if (!(options.snap_distance >= 0.0 && options.snap_distance <= 1.0))
    throw CollageError("finish_architectural: snap_distance must be in [0, 1]");
  if (!(options.max_angle_radians >= 0.0 && options.max_angle_radians <= 3.2))
    throw CollageError("finish_architectural: max_angle_radians must be in [0, pi]");
  for (const PlacedElement& pe : result.placed)
    if (pe.element >= elements.size()) throw CollageError("finish_architectural: an element has no mesh");

  const CollageTarget& target = *matches.target;
  const double reach = options.snap_distance * target.diagonal;
  SnapOptions snap;
  snap.align_edges = false;
  snap.auto_resize = AutoResize::off;
  snap.compute_fit = false;

  // One snap component per element used, shared by its copies.
  std::map<std::uint32_t, std::unique_ptr<SnapComponent>> components;
  for (const PlacedElement& pe : result.placed)
    if (!components.count(pe.element)) {
      try {
        components[pe.element] = std::make_unique<SnapComponent>(make_snap_component(elements[pe.element]));
      } catch (const std::invalid_argument& e) {
        throw CollageError(std::string("finish_architectural: ") + e.what());
      }
    }
  // The ground: a slab whose top face is the plane y = ground, wider than the target.
  PolygonMesh ground_mesh;
  {
    const Aabb& b = target.bounds;
    const Vec3 c = b.center();
    const double half = target.diagonal * 2.0, y = target.ground, thick = 0.1 * target.diagonal;
    PolygonMesh& m = ground_mesh;
    const double xs[2] = {c.x - half, c.x + half}, zs[2] = {c.z - half, c.z + half}, ys[2] = {y - thick, y};
    PolygonMesh::Index v[8];
    for (int k = 0; k < 8; ++k) v[k] = m.add_vertex(Vec3(xs[k & 1], ys[(k >> 1) & 1], zs[(k >> 2) & 1]));
    m.add_face({v[2], v[6], v[7], v[3]});  // top, +y
    m.add_face({v[0], v[1], v[5], v[4]});  // bottom
    m.add_face({v[0], v[4], v[6], v[2]});  // -x
    m.add_face({v[1], v[3], v[7], v[5]});  // +x
    m.add_face({v[0], v[2], v[3], v[1]});  // -z
    m.add_face({v[4], v[5], v[7], v[6]});  // +z
  }
  const SnapComponent ground = make_snap_component(ground_mesh);

  FinishReport report;
  for (std::size_t i = 0; i < result.placed.size(); ++i) {
    PlacedElement& slave_pe = result.placed[i];
    const CollageElement& se = matches.library->elements[slave_pe.element];
    const Aabb slave_box = world_box(se.bounds, slave_pe.transform);
    struct Option {
      const SnapComponent* master;
      Transform master_transform;
      std::int32_t onto;
      double gap;
    };
    std::vector<Option> options_here;
    if (options.ground && std::abs(slave_box.min.y - target.ground) <= reach)
      options_here.push_back({&ground, Transform{}, -1, std::abs(slave_box.min.y - target.ground)});
    for (std::size_t j = 0; j < i; ++j) {
      const PlacedElement& m = result.placed[j];
      const double gap = box_gap(slave_box, world_box(matches.library->elements[m.element].bounds, m.transform));
      if (gap <= reach) options_here.push_back({components[m.element].get(), m.transform, std::int32_t(j), gap});
    }
    std::stable_sort(options_here.begin(), options_here.end(), [](const Option& a, const Option& b) { return a.gap < b.gap; });

    const SnapComponent& slave = *components[slave_pe.element];
    FinishMove best;
    Transform best_transform;
    bool found = false;
    for (const Option& o : options_here) {
      SnapResult r;
      try {
        const AttachableFaces faces = find_attachable_faces(*o.master, o.master_transform, slave, slave_pe.transform);
        r = snap_attachable_faces(faces, slave_pe.transform, snap);
      } catch (const std::exception&) {
        continue;  // no usable faces between these two: not a snap
      }
      Transform moved = r.slave_transform;
      if (!options.in_plane_move) {
        const Vec3 n = r.faces.master.normal, cs = r.faces.slave.centroid, cm = r.faces.master.centroid;
        Transform delta;
        delta.rotation = r.rotation;
        delta.translation = cs + n * glm::dot(cm - cs, n) - r.rotation * cs;
        moved = compose(delta, slave_pe.transform);
      }
      double distance = 0.0;
      for (const Vec3& c : box_corners(se.bounds))
        distance = std::max(distance, glm::length(moved.apply_point(c) - slave_pe.transform.apply_point(c)));
      const double angle = 2.0 * std::acos(std::clamp(std::abs(double(r.rotation.w)), 0.0, 1.0));
      if (distance > reach || angle > options.max_angle_radians) continue;
      if (!found || distance < best.distance) {
        found = true;
        best = {std::uint32_t(i), o.onto, distance, angle};
        best_transform = moved;
      }
    }
    if (found) {
      slave_pe.transform = best_transform;
      report.moves.push_back(best);
    }
  }
  report.snapped = report.moves.size();
  report.seconds = seconds_since(t0);
  result.times.finish = report.seconds;
  return report;
}

}  // namespace tools
