#include "tools/planar_regions.hpp"
#include "tools/polygon2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace tools {

namespace {

using Index = PlanarRegion::Index;
constexpr Index kNone = NormalTable::kNone;

void check_options(const PlanarRegionOptions& options) {
  if (!(options.normal_tolerance_radians > 0.0) || !(options.normal_tolerance_radians <= std::numbers::pi / 4.0))
    throw std::invalid_argument("planar region normal tolerance must be in (0, pi/4] radians, got " +
                                std::to_string(options.normal_tolerance_radians));
  if (!(options.plane_offset_tolerance >= 0.0) || !std::isfinite(options.plane_offset_tolerance))
    throw std::invalid_argument("planar region plane offset tolerance must be finite and >= 0, got " +
                                std::to_string(options.plane_offset_tolerance));
}

// Area and area-weighted centroid of a face with unit normal n, in one pass:
// fan triangles from the first vertex, weighted by their area signed along n
// so that the reflex parts of non-convex faces count negatively (the same
// construction as PolygonMesh::face_centroid, without a second Newell pass).
struct FaceMoments {
  double area = 0.0;
  Vec3 centroid{0.0};
};

FaceMoments face_moments(const PolygonMesh& mesh, Index f, const Vec3& n) {
  const auto verts = mesh.face(f);
  const Vec3 origin = mesh.position(verts[0]);
  Vec3 weighted(0.0);
  double twice_area = 0.0;
  Vec3 a = mesh.position(verts[1]) - origin;
  for (std::size_t i = 2; i < verts.size(); ++i) {
    const Vec3 b = mesh.position(verts[i]) - origin;
    const double w = glm::dot(glm::cross(a, b), n);
    weighted += w * (a + b);
    twice_area += w;
    a = b;
  }
  FaceMoments m;
  m.area = 0.5 * twice_area;
  m.centroid = twice_area > 0.0 && std::isfinite(twice_area) ? origin + weighted / (3.0 * twice_area) : origin;
  return m;
}

}  // namespace

// The region grower, writing straight into the flat arrays of the set.
// Scratch arrays are sized once per mesh and reset only where a region
// touched them, so finding all regions stays linear.
class PlanarRegionSetBuilder {
 public:
  PlanarRegionSetBuilder(const PolygonMesh& mesh, const EdgeTopology& topo, const PlanarRegionOptions& options)
      : mesh_(mesh), topo_(topo), region_of_face_(set_.region_of_face_), out_head_(mesh.vertex_count(), kNone) {
    region_of_face_.assign(mesh.face_count(), kNone);
    check_options(options);
    if (topo.corner_edge.size() != mesh.corner_count())
      throw std::invalid_argument("edge topology does not belong to this mesh (corner count " +
                                  std::to_string(topo.corner_edge.size()) + " vs " +
                                  std::to_string(mesh.corner_count()) + ")");
    cos_tolerance_ = std::cos(options.normal_tolerance_radians);
    plane_tolerance_ = options.plane_offset_tolerance * mesh.bounding_box().diagonal();
    // The mesh's own normals serve unless one of them is not what the
    // metadata uses (only after set_face_normals with odd values): copying
    // them every time would cost more than the rest of a small region search.
    const std::vector<Vec3>& stored = mesh.face_normals();
    normals_ = stored.data();
    // A stored unit normal is what metadata_face_normal returns: only the
    // others need the call.
    for (Index f = 0; f < mesh.face_count(); ++f)
      if (!is_unit_normal(stored[f]) && metadata_face_normal(mesh, f) != stored[f]) {
        own_normals_.resize(mesh.face_count());
        for (Index g = 0; g < mesh.face_count(); ++g) own_normals_[g] = metadata_face_normal(mesh, g);
        normals_ = own_normals_.data();
        break;
      }
  }

  /// The set, once every region is described; the builder is spent.
  PlanarRegionSet take() { return std::move(set_); }
  /// Faces of every region, ascending within each: region r is faces[start[r], start[r+1]).
  void set_faces(std::vector<Index> start, std::vector<Index> faces) {
    set_.face_start_ = std::move(start);
    set_.faces_ = std::move(faces);
    // Loops have at most as many vertices as the faces have corners, and
    // there are usually as many as regions: growing these arrays is rare.
    const std::size_t regions = set_.face_start_.size() - 1;
    set_.summaries_.reserve(regions);
    set_.first_loop_.reserve(regions + 1);
    set_.loop_start_.reserve(regions + 1);
    std::size_t corners = 0;
    for (Index f : set_.faces_) corners += mesh_.valence(f);
    set_.loop_vertices_.reserve(corners);
  }

  [[nodiscard]] bool degenerate(Index f) const { return normals_[f] == Vec3(0.0); }
  [[nodiscard]] bool assigned(Index f) const { return region_of_face_[f] != kNone; }
  [[nodiscard]] const std::vector<Index>& labels() const { return region_of_face_; }

  /// Labels the faces of the region grown from `seed` with `id` and appends them to `faces` (in growth order).
  void label(Index seed, Index id, std::vector<Index>& faces) { collect_faces(seed, id, faces); }

  /// Describes region `id` (the next one) from the faces set_faces gave it.
  /// Every region touching it must be labelled already.
  void describe(Index seed, Index id) {
    const std::span<const Index> faces(set_.faces_.data() + set_.face_start_[id],
                                       set_.face_start_[id + 1] - set_.face_start_[id]);
    PlanarRegionSet::Summary summary;
    Vec3 normal_sum(0.0), weighted(0.0);
    for (Index f : faces) {
      const FaceMoments m = face_moments(mesh_, f, normals_[f]);
      normal_sum += m.area * normals_[f];
      weighted += m.area * m.centroid;
      summary.area += m.area;
    }
    const double len = glm::length(normal_sum);
    summary.normal = len > 0.0 ? normal_sum / len : normals_[seed];
    summary.centroid = summary.area > 0.0 ? weighted / summary.area : mesh_.face_centroid(seed);

    if (faces.size() == 1 && is_simple_face(seed)) {
      const auto verts = mesh_.face(seed);
      set_.loop_vertices_.insert(set_.loop_vertices_.end(), verts.begin(), verts.end());
      set_.loop_start_.push_back(static_cast<Index>(set_.loop_vertices_.size()));
    } else {
      summary.dropped_boundary_chains = trace_boundary(faces, summary.normal, id);
    }
    set_.first_loop_.push_back(static_cast<Index>(set_.loop_start_.size() - 1));
    set_.summaries_.push_back(summary);
  }

 private:
  // A lone face is its own boundary loop unless it visits a vertex twice
  // (keyholes, spikes), which the general tracing sorts out. Regions of one
  // face are the common case on curved or triangulated surfaces.
  [[nodiscard]] bool is_simple_face(Index f) const {
    const auto verts = mesh_.face(f);
    if (verts.size() > 16) return false;
    for (std::size_t i = 0; i < verts.size(); ++i)
      for (std::size_t j = i + 1; j < verts.size(); ++j)
        if (verts[i] == verts[j]) return false;
    return true;
  }

  void collect_faces(Index seed, Index id, std::vector<Index>& faces) {
    const Vec3 n = normals_[seed];
    const Vec3 origin = mesh_.position(mesh_.face(seed)[0]);
    auto joins = [&](Index g) {
      if (region_of_face_[g] != kNone || glm::dot(normals_[g], n) < cos_tolerance_) return false;
      for (Index v : mesh_.face(g))
        if (!(std::abs(glm::dot(mesh_.position(v) - origin, n)) <= plane_tolerance_)) return false;
      return true;
    };
    region_of_face_[seed] = id;
    faces.push_back(seed);
    for (std::size_t next = 0; next < faces.size(); ++next) {
      const Index f = faces[next];
      const std::size_t base = mesh_.first_corner(f), valence = mesh_.valence(f);
      for (std::size_t i = 0; i < valence; ++i) {
        const Index e = topo_.corner_edge[base + i];
        const auto around = topo_.faces_of(e);
        // Whether a face joins depends only on the seed, so one look at the
        // faces of an edge per region is enough. Where many faces share an
        // edge (coincident copies of a face) looking again from each of
        // them would be quadratic in their number.
        if (around.size() > 2 && !first_visit(scanned_edge_, e, id)) continue;
        for (Index g : around)
          if (g != f && joins(g)) {
            region_of_face_[g] = id;
            faces.push_back(g);
          }
      }
    }
  }

  // True the first time edge e is seen for region id (marks live in `marks`,
  // made on first use: manifold meshes never need them).
  bool first_visit(std::vector<Index>& marks, Index e, Index id) {
    if (marks.empty()) marks.assign(topo_.edge_count(), kNone);
    if (marks[e] == id) return false;
    marks[e] = id;
    return true;
  }

  // How a region's faces run along a shared edge: the corners going v0 -> v1
  // minus those going v1 -> v0 (counting each face once, as the edge lists
  // a face once per corner on it), and the first corner in each direction.
  struct EdgeWinding {
    int net = 0;
    std::size_t first_corner[2] = {~std::size_t(0), ~std::size_t(0)};
  };

  const EdgeWinding& edge_winding(Index e, Index id) {
    if (winding_.empty()) winding_.resize(topo_.edge_count());
    if (!first_visit(winding_edge_, e, id)) return winding_[e];
    if (face_mark_.empty()) face_mark_.assign(mesh_.face_count(), 0);
    ++face_pass_;
    EdgeWinding w;
    const Index v0 = topo_.edges[e].v0;
    for (Index g : topo_.faces_of(e)) {
      if (region_of_face_[g] != id || face_mark_[g] == face_pass_) continue;
      face_mark_[g] = face_pass_;
      const auto gv = mesh_.face(g);
      const std::size_t gbase = mesh_.first_corner(g);
      for (std::size_t j = 0; j < gv.size(); ++j) {
        if (topo_.corner_edge[gbase + j] != e || gv[j] == gv[(j + 1) % gv.size()]) continue;
        const int dir = gv[j] == v0 ? 0 : 1;
        if (w.first_corner[dir] == ~std::size_t(0)) w.first_corner[dir] = gbase + j;
        w.net += dir == 0 ? 1 : -1;
      }
    }
    winding_[e] = w;
    return winding_[e];
  }

  // The half-edges of a region's faces that are not cancelled by an opposite
  // half-edge of the region on the same edge. Counting per edge (rather than
  // "the edge has one region face") handles non-manifold edges and faces
  // that run along one edge twice (keyhole polygons describing a hole).
  void collect_boundary_half_edges(std::span<const Index> faces, Index id) {
    half_edges_.clear();
    for (Index f : faces) {
      const auto verts = mesh_.face(f);
      const std::size_t base = mesh_.first_corner(f);
      for (std::size_t i = 0; i < verts.size(); ++i) {
        const Index a = verts[i], b = verts[(i + 1) % verts.size()];
        if (a == b) continue;
        const Index e = topo_.corner_edge[base + i];
        const auto around = topo_.faces_of(e);
        // The common case, an edge between f and one other face: whether it
        // bounds the region needs no counting unless both are in it.
        // And inside a region: when g runs along the edge the other way (one
        // corner each, as the edge lists each face once), the two cancel.
        if (around.size() == 2 && around[0] != around[1]) {
          const Index g = around[0] == f ? around[1] : around[0];
          if (region_of_face_[g] != id) {
            half_edges_.push_back({a, b, 1});
            continue;
          }
          const auto gv = mesh_.face(g);
          const std::size_t gbase = mesh_.first_corner(g);
          std::size_t j = 0;
          while (j < gv.size() && topo_.corner_edge[gbase + j] != e) ++j;
          if (j < gv.size() && gv[j] == b) continue;
        }
        // Several faces on the edge: the net winding, once per edge, goes to
        // the first corner running the way it points.
        const EdgeWinding& w = edge_winding(e, id);
        const int dir = a == topo_.edges[e].v0 ? 0 : 1;
        const int net = dir == 0 ? w.net : -w.net;
        if (net > 0 && w.first_corner[dir] == base + i) half_edges_.push_back({a, b, Index(net)});
      }
    }
  }

  // Appends the region's loops to the set; returns the chains it dropped.
  // A half-edge with a count of k stands for k coincident ones (stacked
  // copies of faces): each copy closes its own loop, so the k loops cost k
  // times one, not k squared as walking k parallel candidates would.
  std::size_t trace_boundary(std::span<const Index> faces, const Vec3& n, Index id) {
    collect_boundary_half_edges(faces, id);
    std::size_t dropped = 0;
    const std::size_t h_count = half_edges_.size();
    remaining_.resize(h_count);
    next_out_.assign(h_count, kNone);
    std::size_t total = 0;
    for (Index h = 0; h < h_count; ++h) {
      remaining_[h] = half_edges_[h].count;
      total += half_edges_[h].count;
      next_out_[h] = out_head_[half_edges_[h].from];
      out_head_[half_edges_[h].from] = h;
    }

    // In-plane frame for choosing among several outgoing edges at a vertex.
    const PlaneFrame frame = plane_frame(n);
    auto flat = [&](Index from, Index to) { return frame.flat(mesh_.position(to) - mesh_.position(from)); };
    // With the region on the left, the region's corner at v spans clockwise
    // from the edge we came in on to the next boundary edge leaving v; taking
    // that edge keeps loops from crossing at bowtie vertices.
    auto clockwise_angle = [](Vec2 back, Vec2 out) {
      const double cross = back.x * out.y - back.y * out.x;
      double a = std::atan2(-cross, back.x * out.x + back.y * out.y);
      if (a <= 1e-12) a += 2.0 * std::numbers::pi;
      return a;
    };

    loop_vertices_.clear();
    loops_.clear();
    for (Index start = 0; start < h_count; ++start)
      while (remaining_[start] > 0) {
        const std::size_t loop_begin = loop_vertices_.size();
        Index h = start;
        bool closed = false;
        --remaining_[h];
        for (std::size_t steps = 0; steps <= total; ++steps) {
          loop_vertices_.push_back(half_edges_[h].from);
          const Index v = half_edges_[h].to;
          Index chosen = kNone;
          double best = 1e300;
          for (Index c = out_head_[v]; c != kNone; c = next_out_[c]) {
            const bool closes = c == start;
            if (remaining_[c] == 0 && !closes) continue;
            if (chosen == kNone) {
              chosen = c;
              continue;
            }
            // Several candidates: only a vertex where the region touches itself.
            const Vec2 back = flat(v, half_edges_[h].from);
            if (best == 1e300) best = clockwise_angle(back, flat(v, half_edges_[chosen].to));
            const double a = clockwise_angle(back, flat(v, half_edges_[c].to));
            // On a tie (a coincident copy of the start) the loop closes.
            if (a < best || (closes && a <= best)) {
              best = a;
              chosen = c;
            }
          }
          if (chosen == kNone) break;
          if (chosen == start) {
            closed = true;
            break;
          }
          --remaining_[chosen];
          h = chosen;
        }
        const std::size_t loop_size = loop_vertices_.size() - loop_begin;
        if (!closed || loop_size < 3) {
          ++dropped;
          loop_vertices_.resize(loop_begin);
          continue;
        }
        Vec3 newell(0.0);
        const Index* loop = loop_vertices_.data() + loop_begin;
        const Vec3 origin = mesh_.position(loop[0]);
        for (std::size_t i = 0; i < loop_size; ++i)
          newell += glm::cross(mesh_.position(loop[i]) - origin, mesh_.position(loop[(i + 1) % loop_size]) - origin);
        loops_.push_back({loop_begin, loop_size, 0.5 * glm::dot(newell, n)});
      }
    for (const HalfEdge& he : half_edges_) out_head_[he.from] = kNone;

    // Outer loop: the largest counter-clockwise one; then holes by size.
    auto outer = std::max_element(loops_.begin(), loops_.end(),
                                  [](const LoopRange& a, const LoopRange& b) { return a.signed_area < b.signed_area; });
    if (outer != loops_.end()) std::iter_swap(loops_.begin(), outer);
    if (loops_.size() > 2)
      std::sort(loops_.begin() + 1, loops_.end(), [](const LoopRange& a, const LoopRange& b) {
        return std::abs(a.signed_area) > std::abs(b.signed_area);
      });
    for (const LoopRange& l : loops_) {
      set_.loop_vertices_.insert(set_.loop_vertices_.end(), loop_vertices_.begin() + std::ptrdiff_t(l.begin),
                                 loop_vertices_.begin() + std::ptrdiff_t(l.begin + l.size));
      set_.loop_start_.push_back(static_cast<Index>(set_.loop_vertices_.size()));
    }
    return dropped;
  }

  struct LoopRange {
    std::size_t begin, size;
    double signed_area;
  };
  struct HalfEdge {
    Index from, to;
    Index count;  // coincident copies
  };

  PlanarRegionSet set_;
  const PolygonMesh& mesh_;
  const EdgeTopology& topo_;
  double cos_tolerance_ = 1.0;
  double plane_tolerance_ = 0.0;
  const Vec3* normals_ = nullptr;  // the mesh's face normals, or own_normals_
  std::vector<Vec3> own_normals_;
  std::vector<Index>& region_of_face_;  // the set's own
  std::vector<Index> out_head_;  // per vertex: first outgoing boundary half-edge of the current region
  std::vector<HalfEdge> half_edges_;
  std::vector<Index> next_out_;
  std::vector<Index> remaining_;  // per half-edge: copies not yet in a loop
  std::vector<Index> scanned_edge_;  // per edge: last region whose growth looked at its faces
  std::vector<Index> winding_edge_;  // per edge: region winding_ was computed for
  std::vector<EdgeWinding> winding_;
  std::vector<std::uint32_t> face_mark_;  // per face: pass that counted it in edge_winding
  std::uint32_t face_pass_ = 0;
  std::vector<Index> loop_vertices_;  // loops of the current region, back to back
  std::vector<LoopRange> loops_;
};

PlanarRegionSet::View PlanarRegionSet::operator[](std::size_t r) const {
  const Summary& s = summaries_[r];
  return View{{faces_.data() + face_start_[r], face_start_[r + 1] - face_start_[r]},
              s.normal,
              s.centroid,
              s.area,
              Loops(loop_start_.data() + first_loop_[r], loop_vertices_.data(), first_loop_[r + 1] - first_loop_[r]),
              s.dropped_boundary_chains};
}

PlanarRegion PlanarRegionSet::region(std::size_t r) const {
  const View v = (*this)[r];
  PlanarRegion out;
  out.faces.assign(v.faces.begin(), v.faces.end());
  out.normal = v.normal;
  out.centroid = v.centroid;
  out.area = v.area;
  out.boundary_loops.reserve(v.boundary_loops.size());
  for (const auto loop : v.boundary_loops) out.boundary_loops.emplace_back(loop.begin(), loop.end());
  out.dropped_boundary_chains = v.dropped_boundary_chains;
  return out;
}

PlanarRegion grow_planar_region(const PolygonMesh& mesh, const EdgeTopology& topo, PlanarRegion::Index seed,
                                const PlanarRegionOptions& options) {
  if (seed >= mesh.face_count())
    throw std::out_of_range("seed face " + std::to_string(seed) + " is out of range (mesh has " +
                            std::to_string(mesh.face_count()) + " faces)");
  PlanarRegionSetBuilder builder(mesh, topo, options);
  if (builder.degenerate(seed))
    throw std::invalid_argument("face " + std::to_string(seed) +
                                " is degenerate (zero area or non-finite coordinates): it has no normal to grow a "
                                "planar region from");
  std::vector<Index> faces;
  builder.label(seed, 0, faces);
  std::sort(faces.begin(), faces.end());
  const Index count = static_cast<Index>(faces.size());
  builder.set_faces({0, count}, std::move(faces));
  builder.describe(seed, 0);
  return builder.take().region(0);
}

PlanarRegionSet find_planar_regions(const PolygonMesh& mesh, const EdgeTopology& topo,
                                    const PlanarRegionOptions& options) {
  PlanarRegionSetBuilder builder(mesh, topo, options);
  // Label every face first, then list each region's faces by counting the
  // labels in face order, which sorts them without sorting.
  std::vector<Index> seeds, grown;
  seeds.reserve(mesh.face_count());  // at most one region per face; untouched pages cost nothing
  for (Index f = 0; f < mesh.face_count(); ++f)
    if (!builder.assigned(f) && !builder.degenerate(f)) {
      seeds.push_back(f);
      grown.clear();
      builder.label(f, static_cast<Index>(seeds.size() - 1), grown);
    }
  const std::vector<Index>& region_of = builder.labels();
  std::vector<Index> start(seeds.size() + 1, 0);
  for (Index r : region_of)
    if (r != kNone) ++start[r + 1];
  for (std::size_t r = 0; r < seeds.size(); ++r) start[r + 1] += start[r];
  std::vector<Index> faces(start.back()), fill(start.begin(), start.end() - 1);
  for (Index f = 0; f < mesh.face_count(); ++f)
    if (region_of[f] != kNone) faces[fill[region_of[f]]++] = f;
  builder.set_faces(std::move(start), std::move(faces));
  for (std::size_t r = 0; r < seeds.size(); ++r) builder.describe(seeds[r], static_cast<Index>(r));
  return builder.take();
}

}  // namespace tools
