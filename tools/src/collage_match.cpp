// The collage library's index and the matching of a target against it.
#include <chrono>
#include <unordered_set>

#include <thread>

#include <glm/gtc/quaternion.hpp>
#include <nanoflann.hpp>

#include "collage_internal.hpp"

namespace tools {

using namespace collage_detail;

CollageLibrary build_library(std::vector<CollageElement> elements, const LibraryOptions& options) {
  if (elements.empty()) throw CollageError("build_library: no elements");
  CollageLibrary lib;
  lib.options = options;
  lib.elements = std::move(elements);
  for (FrameMode mode : {FrameMode::upright, FrameMode::free}) {
    std::vector<Descriptor> data;
    auto& entries = mode == FrameMode::upright ? lib.upright_entries : lib.free_entries;
    for (std::size_t e = 0; e < lib.elements.size(); ++e) {
      const auto& patches = lib.elements[e].patches.of(mode);
      for (std::size_t p = 0; p < patches.size(); ++p) {
        Descriptor d = patches[p].moments;
        apply_weighting(d, options.weighting);
        data.push_back(d);
        entries.push_back({std::uint32_t(e), std::uint32_t(p)});
      }
    }
    try {
      (mode == FrameMode::upright ? lib.upright_index : lib.free_index) = DescriptorIndex(std::move(data), options.index);
    } catch (const std::invalid_argument& err) {
      throw CollageError(std::string("build_library: ") + err.what());
    }
  }
  return lib;
}

namespace {

std::uint64_t mix(std::uint64_t h, std::int64_t v) {
  std::uint64_t x = h ^ (std::uint64_t(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
  x ^= x >> 31;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 29;
  return x;
}

struct Scorer {
  const CollageTarget& target;
  double coverage_distance;  // world units

  // Fills the candidate's score sums and coverage bits.
  void score(const CollageElement& e, Candidate& c, std::uint64_t* bits) const {
    const double s = c.transform.scale.x;
    const glm::dmat3 r = glm::mat3_cast(c.transform.rotation);
    const glm::dmat3 m = r * s;
    const Vec3 t = c.transform.translation;
    const double sample_area = s * s * e.area / double(e.score_samples.size()) / target.area;
    double surface = 0.0, out_area = 0.0, out_moment = 0.0, protrude = 0.0;
    const double protrude_x = coverage_distance / target.diagonal;
    const VoxelGrid& g = target.grid;
    const Vec3 gmax_t = g.origin + Vec3(g.dims) * g.cell;
    for (const Vec3& x : e.score_samples) {
      const Vec3 p = m * x + t;
      double beyond = 0.0;
      std::size_t i;
      if (p.x >= g.origin.x && p.y >= g.origin.y && p.z >= g.origin.z && p.x < gmax_t.x && p.y < gmax_t.y && p.z < gmax_t.z) {
        const Vec3 f = (p - g.origin) / g.cell;
        i = g.index(std::min(int(f.x), g.dims.x - 1), std::min(int(f.y), g.dims.y - 1), std::min(int(f.z), g.dims.z - 1));
      } else {
        const glm::ivec3 v = g.locate(p, &beyond);
        i = g.index(v.x, v.y, v.z);
      }
      const float ox = target.outside_x[i];
      if (beyond == 0.0 && ox < 0.0f) {
        surface += sample_area * double(target.inner_value[i]);
      } else {
        const double out = std::max(double(ox), 0.0) + beyond / target.diagonal;
        out_area += sample_area;
        out_moment += sample_area * out;
        if (out > protrude_x) protrude += sample_area;
      }
    }
    c.surface_term = surface;
    c.outside_area = out_area;
    c.outside_moment = out_moment;
    c.protruding_area = protrude;
    c.placed_area = s * s * e.area / target.area;
    c.proportion = s * e.diagonal / target.box_diagonal;

    // Coverage: target samples near the placed element's surface, measured in
    // the element's own distance grid.
    Aabb placed;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? e.bounds.max.x : e.bounds.min.x, (k & 2) ? e.bounds.max.y : e.bounds.min.y,
                        (k & 4) ? e.bounds.max.z : e.bounds.min.z);
      placed.extend(m * corner + t);
    }
    placed.min -= Vec3(coverage_distance);
    placed.max += Vec3(coverage_distance);
    const glm::dmat3 rt = glm::transpose(r);
    const double local_limit = coverage_distance / s;
    const Vec3 gmin = e.grid.origin, gmax = e.grid.origin + Vec3(e.grid.dims) * e.grid.cell;
    std::uint32_t count = 0;
    const auto& samples = target.coverage_samples;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Vec3& p = samples[k];
      if (p.x < placed.min.x || p.y < placed.min.y || p.z < placed.min.z || p.x > placed.max.x || p.y > placed.max.y ||
          p.z > placed.max.z)
        continue;
      const Vec3 q = (rt * (p - t)) / s;
      if (q.x < gmin.x || q.y < gmin.y || q.z < gmin.z || q.x > gmax.x || q.y > gmax.y || q.z > gmax.z) continue;
      const Vec3 f = (q - gmin) / e.grid.cell;
      const std::size_t vi = e.grid.index(std::min(int(f.x), e.grid.dims.x - 1), std::min(int(f.y), e.grid.dims.y - 1),
                                          std::min(int(f.z), e.grid.dims.z - 1));
      if (e.distance[vi] <= local_limit) {
        bits[k >> 6] |= std::uint64_t(1) << (k & 63);
        ++count;
      }
    }
    c.covered_count = count;
  }
};

struct Cloud {
  const std::vector<Vec3>* points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points->size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][int(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using CloudTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud, double, std::uint32_t>, Cloud, 3,
                                                      std::uint32_t>;

// Trimmed closest-point fit of an element's samples to the target's.
Transform refine(const CollageElement& e, const Transform& start, const CloudTree& tree, const std::vector<Vec3>& target_points,
                 double reach, int iterations, FrameMode mode) {
  Transform t = start;
  const std::size_t n = std::min<std::size_t>(e.score_samples.size(), 160);
  std::vector<std::pair<Vec3, Vec3>> pairs;
  std::vector<double> dist;
  for (int it = 0; it < iterations; ++it) {
    pairs.clear();
    dist.clear();
    const double r = reach * (it == 0 ? 2.0 : 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 x = e.score_samples[i];
      const Vec3 p = t.apply_point(x);
      std::uint32_t pick = 0;
      double best = 0.0;
      nanoflann::KNNResultSet<double, std::uint32_t> result(1);
      result.init(&pick, &best);
      const double query[3] = {p.x, p.y, p.z};
      tree.findNeighbors(result, query, nanoflann::SearchParams());
      if (result.size() == 0 || best > r * r) continue;
      pairs.emplace_back(x, target_points[pick]);
      dist.push_back(best);
    }
    if (pairs.size() < 8) return t;
    // Keep the closest 90 %: the part of the element that lies on the target.
    std::vector<double> sorted = dist;
    const std::size_t keep = std::max<std::size_t>(8, pairs.size() * 9 / 10);
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(keep - 1), sorted.end());
    const double cut = sorted[keep - 1];
    Vec3 xm(0.0), ym(0.0);
    std::size_t used = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (dist[i] <= cut) xm += pairs[i].first, ym += pairs[i].second, ++used;
    xm /= double(used);
    ym /= double(used);
    const glm::dmat3 r0 = glm::mat3_cast(t.rotation);
    double a = 0.0, b = 0.0, yy = 0.0, xx = 0.0, dot = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (dist[i] > cut) continue;
      const Vec3 x = r0 * (pairs[i].first - xm), y = pairs[i].second - ym;  // x already turned by the current rotation
      a += y.x * x.x + y.z * x.z;
      b += y.x * x.z - y.z * x.x;
      yy += y.y * x.y;
      xx += glm::dot(x, x);
      dot += glm::dot(x, y);
    }
    if (!(xx > 0.0)) return t;
    Quat turn(1, 0, 0, 0);
    double s_num = dot;
    if (mode == FrameMode::upright) {
      const double theta = std::atan2(b, a);
      turn = glm::angleAxis(theta, Vec3(0, 1, 0));
      s_num = std::cos(theta) * a + std::sin(theta) * b + yy;
    }
    const double s = s_num / xx;
    if (!(s > 0.0)) return t;
    Transform next;
    next.rotation = glm::normalize(turn * t.rotation);
    next.scale = Vec3(s);
    next.translation = ym - next.rotation * (xm * s);
    t = next;
  }
  return t;
}

}  // namespace

Candidate score_placement(const CollageTarget& target, const CollageElement& element, const Transform& placement,
                          double coverage_distance, std::vector<std::uint8_t>* covered) {
  if (!(coverage_distance > 0.0 && coverage_distance <= 0.5)) throw CollageError("score_placement: coverage_distance must be in (0, 0.5]");
  if (!(placement.scale.x > 0.0) || !placement.has_uniform_scale() || !std::isfinite(placement.scale.x))
    throw CollageError("score_placement: the placement needs a positive uniform scale");
  const Scorer scorer{target, coverage_distance * target.diagonal};
  Candidate c;
  c.transform = placement;
  std::vector<std::uint64_t> bits((target.coverage_samples.size() + 63) / 64, 0);
  scorer.score(element, c, bits.data());
  if (covered) {
    covered->assign(target.coverage_samples.size(), 0);
    for (std::size_t k = 0; k < covered->size(); ++k) (*covered)[k] = std::uint8_t((bits[k >> 6] >> (k & 63)) & 1);
  }
  return c;
}

namespace {

// Which library elements may be placed (MatchOptions::elements, else all);
// the options checked.
std::vector<std::uint8_t> check_match_request(const CollageTarget& target, const CollageLibrary& library,
                                              const MatchOptions& options) {
  if (library.elements.empty()) throw CollageError("match_target: the library has no elements");
  if (target.coverage_samples.empty() || !(target.area > 0.0)) throw CollageError("match_target: the target has no surface");
  if (options.neighbours < 1 || options.neighbours > 256) throw CollageError("match_target: neighbours must be in [1, 256]");
  if (!(options.coverage_distance > 0.0 && options.coverage_distance <= 0.5))
    throw CollageError("match_target: coverage_distance must be in (0, 0.5]");
  std::vector<std::uint8_t> allowed(library.elements.size(), options.elements.empty() ? 1 : 0);
  for (std::uint32_t e : options.elements) {
    if (e >= library.elements.size()) throw CollageError("match_target: element index out of range");
    allowed[e] = 1;
  }
  return allowed;
}

// Queries: every target patch in each frame its ambiguity allows, with its
// weighted descriptor.
struct MatchQueries {
  struct Query {
    PatchFrame frame;
    std::uint32_t origin;
  };
  std::vector<Query> queries;
  std::vector<Descriptor> descriptors;
};

MatchQueries match_queries(const CollageTarget& target, const CollageLibrary& library, FrameMode mode) {
  MatchQueries q;
  for (const PatchRecord& p : target.patches.of(mode)) {
    for (const PatchFrame& f : frame_variants(p.frame, mode)) {
      Descriptor d = variant_moments(p.moments, p.frame, f);
      apply_weighting(d, library.options.weighting);
      q.descriptors.push_back(d);
      q.queries.push_back({f, p.centre});
    }
  }
  return q;
}

// The candidates the nearest descriptors give, one per element pose.
void gather_candidates(const CollageTarget& target, const CollageLibrary& library, const MatchOptions& options,
                       const std::vector<std::uint8_t>& allowed, const MatchQueries& queries_and_descriptors,
                       const std::vector<Neighbour>& hits, const CollageControl& control, CollageMatches& out) {
  const FrameMode mode = options.mode;
  const std::size_t k = options.neighbours;
  const auto& queries = queries_and_descriptors.queries;
  const auto& entries = library.entries(mode);
  // Candidates that land on the same element pose (centre within a coverage
  // distance, scale within 3%, turn within 5 degrees) are one candidate.
  std::unordered_set<std::uint64_t> seen;
  const double pos_bin = options.coverage_distance * target.diagonal;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    if ((q & 63) == 0) poll(control, "match", 0.3 + 0.7 * double(q) / double(queries.size()));
    for (std::size_t j = 0; j < k; ++j) {
      const Neighbour& n = hits[q * k + j];
      if (n.id == ~0u) break;
      const CollageLibrary::Entry& entry = entries[n.id];
      if (!allowed[entry.element]) continue;
      const CollageElement& e = library.elements[entry.element];
      Candidate c;
      c.element = entry.element;
      c.origin = queries[q].origin;
      c.descriptor_distance2 = n.distance2;
      c.transform = placement_from_frames(e.patches.of(mode)[entry.patch].frame, queries[q].frame);
      const double s = c.transform.scale.x;
      if (!(s > 0.0) || !std::isfinite(s)) continue;
      const Vec3 centre = c.transform.apply_point(e.bounds.center());
      Quat rot = c.transform.rotation;
      if (rot.w < 0) rot = -rot;
      std::uint64_t key = mix(0, c.element);
      for (int a = 0; a < 3; ++a) key = mix(key, std::llround(centre[a] / pos_bin));
      key = mix(key, std::llround(std::log(s) / 0.03));
      if (mode == FrameMode::upright) {
        key = mix(key, std::llround(2.0 * std::atan2(rot.y, rot.w) / (5.0 * 3.14159265358979 / 180.0)));
      } else {
        for (int a = 0; a < 4; ++a) key = mix(key, std::llround(rot[a] / 0.05));
      }
      if (!seen.insert(key).second) continue;
      const std::size_t id = out.candidates.size();
      out.candidates.push_back(c);
      out.per_origin[c.origin].push_back(std::uint32_t(id));
    }
  }
}

// body(i) for i in [0, count), in fixed slices over up to `threads` threads
// (fewer for small counts), so the threads change nothing but the time.
template <class Body>
void parallel_for(unsigned threads, std::size_t count, const Body& body) {
  const unsigned n = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(count / 64, 1)));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < n; ++w)
    pool.emplace_back([&, w] {
      for (std::size_t i = count * w / n; i < count * (w + 1) / n; ++i) body(i);
    });
  for (std::size_t i = 0; i < count / n; ++i) body(i);
  for (auto& th : pool) th.join();
}

// The best few candidates of each target patch centre (by the refine score),
// fitted to the target's surface and scored again.
void refine_best_candidates(const CollageTarget& target, const CollageLibrary& library, const MatchOptions& options,
                            const Scorer& scorer, unsigned threads, CollageMatches& out) {
  const FrameMode mode = options.mode;
  const double reach = 3.0 * options.coverage_distance * target.diagonal;
  const Cloud cloud{&target.surface_points};
  const CloudTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  std::vector<std::uint32_t> chosen;
  for (std::size_t o = 0; o < out.per_origin.size(); ++o) {
    std::vector<std::uint32_t> ids = out.per_origin[o];
    std::stable_sort(ids.begin(), ids.end(), [&](std::uint32_t x, std::uint32_t y) {
      return out.candidates[x].score(options.refine_alpha) > out.candidates[y].score(options.refine_alpha);
    });
    for (std::size_t j = 0; j < std::min(ids.size(), options.refine_per_origin); ++j)
      if (out.candidates[ids[j]].covered_count > 0) chosen.push_back(ids[j]);
  }
  parallel_for(threads, chosen.size(), [&](std::size_t j) {
    Candidate& c = out.candidates[chosen[j]];
    const CollageElement& e = library.elements[c.element];
    c.transform = refine(e, c.transform, tree, target.surface_points, reach, options.refine_iterations, mode);
    std::uint64_t* bits = out.coverage.data() + std::size_t(chosen[j]) * out.words;
    std::fill(bits, bits + out.words, 0);
    scorer.score(e, c, bits);
  });
  out.refined = chosen.size();
}

}  // namespace

CollageMatches match_target(const CollageTarget& target, const CollageLibrary& library, const MatchOptions& options,
                            const CollageControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::uint8_t> allowed = check_match_request(target, library, options);
  poll(control, "match", 0.0);

  CollageMatches out;
  out.target = &target;
  out.library = &library;
  out.options = options;
  out.words = (target.coverage_samples.size() + 63) / 64;
  out.per_origin.resize(target.patch_centres.size());

  const MatchQueries queries = match_queries(target, library, options.mode);
  out.queries = queries.queries.size();
  std::vector<Neighbour> hits;
  library.index(options.mode).search(queries.descriptors, options.neighbours, hits);
  poll(control, "match", 0.3);

  gather_candidates(target, library, options, allowed, queries, hits, control, out);
  const Scorer scorer{target, options.coverage_distance * target.diagonal};
  out.coverage.assign(out.candidates.size() * out.words, 0);
  // Candidates are independent: scored in fixed slices.
  const unsigned threads = std::max(1u, options.threads ? options.threads : std::thread::hardware_concurrency());
  parallel_for(threads, out.candidates.size(), [&](std::size_t id) {
    Candidate& c = out.candidates[id];
    scorer.score(library.elements[c.element], c, out.coverage.data() + id * out.words);
  });
  poll(control, "match", 0.7);
  if (options.refine_per_origin > 0 && !target.surface_points.empty())
    refine_best_candidates(target, library, options, scorer, threads, out);
  out.seconds = seconds_since(t0);
  poll(control, "match", 1.0);
  return out;
}

}  // namespace tools
