// Greedy collage assembly (paper section 4), its edits, and the one-call pipeline.
#include <bit>
#include <chrono>
#include <cstring>
#include <numeric>

#include <glm/gtc/quaternion.hpp>

#include "collage_internal.hpp"

namespace tools {

using namespace collage_detail;

namespace {

void check_params(const AssemblyParams& p, const CollageLibrary& lib) {
  const auto in01 = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!(p.alpha >= 0.0 && p.alpha <= 1e4)) throw CollageError("collage: alpha must be in [0, 1e4]");
  if (!in01(p.min_size)) throw CollageError("collage: min_size must be in [0, 1]");
  if (!in01(p.visibility)) throw CollageError("collage: visibility must be in [0, 1]");
  if (!in01(p.overlap)) throw CollageError("collage: overlap must be in [0, 1]");
  if (!(p.proportion_tolerance >= 0.0 && p.proportion_tolerance <= 100.0))
    throw CollageError("collage: proportion_tolerance must be in [0, 100]");
  if (!(p.target_coverage > 0.0 && p.target_coverage <= 1.0)) throw CollageError("collage: target_coverage must be in (0, 1]");
  if (!std::isfinite(p.min_score)) throw CollageError("collage: min_score must be finite");
  if (p.proportions.size() > lib.elements.size()) throw CollageError("collage: more proportions than elements");
  for (double v : p.proportions)
    if (!(v >= 0.0) || !std::isfinite(v)) throw CollageError("collage: proportions must be finite and >= 0");
}

void check_matches(const CollageMatches& m) {
  if (!m.target || !m.library) throw CollageError("collage: matches without target or library");
}

// The collage being built: covered samples and occupied voxels.
struct State {
  const CollageMatches& m;
  std::vector<std::uint64_t> covered;
  std::vector<std::uint8_t> occupied;
  std::vector<PlacedElement> placed;

  explicit State(const CollageMatches& matches)
      : m(matches), covered(matches.words, 0), occupied(matches.target->grid.count(), 0) {}

  std::size_t covered_count(const std::vector<std::uint8_t>* mask) const {
    std::size_t n = 0;
    const std::size_t samples = m.target->coverage_samples.size();
    for (std::size_t k = 0; k < samples; ++k)
      if ((covered[k >> 6] >> (k & 63)) & 1) n += (!mask || (*mask)[k]) ? 1 : 0;
    return n;
  }

  std::size_t shared_with_covered(std::uint32_t c) const {
    const auto bits = m.covered_bits(c);
    std::size_t n = 0;
    for (std::size_t w = 0; w < m.words; ++w) n += std::size_t(std::popcount(bits[w] & covered[w]));
    return n;
  }

  // Share of the candidate's inside voxels that land on occupied target voxels.
  double overlap(std::uint32_t c) const {
    const Candidate& cand = m.candidates[c];
    const CollageElement& e = m.library->elements[cand.element];
    if (e.inside_count == 0) return 0.0;
    const glm::dmat3 mat = glm::mat3_cast(cand.transform.rotation) * cand.transform.scale.x;
    const VoxelGrid& g = m.target->grid;
    std::size_t in_grid = 0, hit = 0;
    for (int k = 0; k < e.grid.dims.z; ++k)
      for (int j = 0; j < e.grid.dims.y; ++j)
        for (int i = 0; i < e.grid.dims.x; ++i) {
          if (!e.inside[e.grid.index(i, j, k)]) continue;
          const Vec3 p = mat * e.grid.centre(i, j, k) + cand.transform.translation;
          double beyond = 0.0;
          const glm::ivec3 v = g.locate(p, &beyond);
          ++in_grid;
          if (beyond == 0.0 && occupied[g.index(v.x, v.y, v.z)]) ++hit;
        }
    return in_grid ? double(hit) / double(in_grid) : 0.0;
  }

  void place(std::uint32_t c, const PlacedElement& pe) {
    const auto bits = m.covered_bits(c);
    for (std::size_t w = 0; w < m.words; ++w) covered[w] |= bits[w];
    mark_volume(m.candidates[c]);
    placed.push_back(pe);
  }

  // Target voxels whose centres fall in the element's inside mask.
  void mark_volume(const Candidate& cand) {
    const CollageElement& e = m.library->elements[cand.element];
    if (e.inside_count == 0) return;
    const VoxelGrid& g = m.target->grid;
    const double s = cand.transform.scale.x;
    const glm::dmat3 r = glm::mat3_cast(cand.transform.rotation);
    const glm::dmat3 mat = r * s, rt = glm::transpose(r);
    Aabb box;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? e.bounds.max.x : e.bounds.min.x, (k & 2) ? e.bounds.max.y : e.bounds.min.y,
                        (k & 4) ? e.bounds.max.z : e.bounds.min.z);
      box.extend(mat * corner + cand.transform.translation);
    }
    const glm::ivec3 lo = g.locate(box.min), hi = g.locate(box.max);
    for (int k = lo.z; k <= hi.z; ++k)
      for (int j = lo.y; j <= hi.y; ++j)
        for (int i = lo.x; i <= hi.x; ++i) {
          const Vec3 q = (rt * (g.centre(i, j, k) - cand.transform.translation)) / s;
          double beyond = 0.0;
          const glm::ivec3 v = e.grid.locate(q, &beyond);
          if (beyond == 0.0 && e.inside[e.grid.index(v.x, v.y, v.z)]) occupied[g.index(i, j, k)] = 1;
        }
  }
};

std::vector<std::uint32_t> alternatives(const CollageMatches& m, std::uint32_t origin, double alpha) {
  std::vector<std::uint32_t> ids = m.per_origin[origin];
  std::stable_sort(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double qa = m.candidates[a].score(alpha), qb = m.candidates[b].score(alpha);
    return qa > qb || (qa == qb && a < b);
  });
  return ids;
}

PlacedElement make_placed(const CollageMatches& m, std::uint32_t c, double alpha, std::size_t new_count) {
  const Candidate& cand = m.candidates[c];
  PlacedElement pe;
  pe.element = cand.element;
  pe.candidate = c;
  pe.transform = cand.transform;
  pe.score = cand.score(alpha);
  const double n = double(m.target->coverage_samples.size());
  pe.share = double(cand.covered_count) / n;
  pe.new_share = double(new_count) / n;
  pe.alternatives = alternatives(m, cand.origin, alpha);
  return pe;
}

void finish_result(const CollageMatches& m, const State& st, CollageResult& r) {
  r.placed = st.placed;
  const std::size_t n = m.target->coverage_samples.size();
  r.covered.assign(n, 0);
  std::vector<std::uint64_t> covered(m.words, 0);
  for (const PlacedElement& pe : r.placed) {
    const auto bits = m.covered_bits(pe.candidate);
    for (std::size_t w = 0; w < m.words; ++w) covered[w] |= bits[w];
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    r.covered[k] = std::uint8_t((covered[k >> 6] >> (k & 63)) & 1);
    count += r.covered[k];
  }
  r.coverage = double(count) / double(n);
  double protruding = 0.0, area = 0.0;
  for (const PlacedElement& pe : r.placed) {
    protruding += m.candidates[pe.candidate].protruding_area;
    area += m.candidates[pe.candidate].placed_area;
  }
  r.protrusion = area > 0.0 ? protruding / area : 0.0;
}

// The greedy: candidates in order of Q, each placed when the constraints
// hold against the collage so far. A candidate rejected once stays rejected
// (visibility and overlap only grow as elements are added; size, proportion
// and Q do not change), so one pass in score order is the paper's greedy.
void greedy(State& st, const AssemblyParams& p, const std::vector<std::uint8_t>& eligible,
            const std::vector<std::uint8_t>* region, const CollageControl& control, std::size_t& considered) {
  const CollageMatches& m = st.m;
  const std::size_t n = m.target->coverage_samples.size();
  std::vector<std::uint32_t> order;
  std::vector<double> q(m.candidates.size());
  for (std::uint32_t c = 0; c < m.candidates.size(); ++c) {
    if (!eligible[c]) continue;
    const Candidate& cand = m.candidates[c];
    q[c] = cand.score(p.alpha);
    if (!(q[c] > p.min_score)) continue;
    if (double(cand.covered_count) < p.min_size * double(n) || cand.covered_count == 0) continue;
    const double prop = cand.element < p.proportions.size() ? p.proportions[cand.element] : 0.0;
    if (prop > 0.0 && std::abs(cand.proportion / prop - 1.0) > p.proportion_tolerance) continue;
    order.push_back(c);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return q[a] > q[b] || (q[a] == q[b] && a < b); });
  considered += order.size();
  std::size_t region_total = n;
  if (region) region_total = std::size_t(std::count(region->begin(), region->end(), std::uint8_t(1)));
  std::size_t covered_now = st.covered_count(region);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if ((i & 255) == 0) poll(control, "assemble", double(i) / double(order.size()));
    if (double(covered_now) >= p.target_coverage * double(region_total) || st.placed.size() >= p.max_elements) break;
    const std::uint32_t c = order[i];
    const Candidate& cand = m.candidates[c];
    const std::size_t shared = st.shared_with_covered(c);
    const std::size_t fresh = cand.covered_count - shared;
    if (fresh == 0 || double(shared) > p.visibility * double(cand.covered_count)) continue;
    if (region) {  // it must add to the region
      std::size_t fresh_in_region = 0;
      const auto bits = m.covered_bits(c);
      for (std::size_t k = 0; k < n; ++k)
        if ((*region)[k] && ((bits[k >> 6] >> (k & 63)) & 1) && !((st.covered[k >> 6] >> (k & 63)) & 1)) ++fresh_in_region;
      if (fresh_in_region == 0) continue;
    }
    if (st.overlap(c) > p.overlap) continue;
    st.place(c, make_placed(m, c, p.alpha, fresh));
    covered_now = st.covered_count(region);
  }
}

}  // namespace

CollageResult assemble_collage(const CollageMatches& m, const AssemblyParams& params, const CollageControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  check_matches(m);
  check_params(params, *m.library);
  poll(control, "assemble", 0.0);
  State st(m);
  std::vector<std::uint8_t> eligible(m.candidates.size(), 1);
  CollageResult r;
  r.params = params;
  greedy(st, params, eligible, nullptr, control, r.candidates_considered);
  finish_result(m, st, r);
  r.times.match = m.seconds;
  r.times.assemble = seconds_since(t0);
  poll(control, "assemble", 1.0);
  return r;
}

CollageResult recompute_region(const CollageMatches& m, const CollageResult& previous, const RegionEdit& edit,
                               const CollageControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  check_matches(m);
  check_params(edit.params, *m.library);
  const std::size_t n = m.target->coverage_samples.size();
  std::vector<std::uint8_t> region(n, edit.region.empty() ? 1 : 0);
  for (std::uint32_t k : edit.region) {
    if (k >= n) throw CollageError("recompute_region: region sample index out of range");
    region[k] = 1;
  }
  std::vector<std::uint8_t> allowed(m.library->elements.size(), edit.elements.empty() ? 1 : 0);
  for (std::uint32_t e : edit.elements) {
    if (e >= allowed.size()) throw CollageError("recompute_region: element index out of range");
    allowed[e] = 1;
  }
  std::vector<std::uint8_t> keep(previous.placed.size(), 0), drop(previous.placed.size(), 0);
  for (std::uint32_t i : edit.keep) {
    if (i >= keep.size()) throw CollageError("recompute_region: keep index out of range");
    keep[i] = 1;
  }
  for (std::uint32_t i : edit.disregard) {
    if (i >= drop.size()) throw CollageError("recompute_region: disregard index out of range");
    drop[i] = 1;
  }
  for (const PlacedElement& pe : previous.placed)
    if (pe.candidate >= m.candidates.size()) throw CollageError("recompute_region: the result is not from these matches");
  poll(control, "assemble", 0.0);

  // A candidate belongs to the region when most of what it covers lies there.
  const auto in_region = [&](std::uint32_t c) {
    const auto bits = m.covered_bits(c);
    std::size_t inside = 0, total = 0;
    for (std::size_t k = 0; k < n; ++k)
      if ((bits[k >> 6] >> (k & 63)) & 1) {
        ++total;
        inside += region[k];
      }
    return total > 0 && 2 * inside > total;
  };

  State st(m);
  std::vector<std::uint8_t> eligible(m.candidates.size(), 0);
  for (std::uint32_t c = 0; c < m.candidates.size(); ++c)
    eligible[c] = allowed[m.candidates[c].element] && in_region(c) ? 1 : 0;
  for (std::size_t i = 0; i < previous.placed.size(); ++i) {
    const PlacedElement& pe = previous.placed[i];
    if (drop[i]) {
      eligible[pe.candidate] = 0;
      continue;
    }
    if (keep[i] || !in_region(pe.candidate)) {
      PlacedElement kept = pe;
      kept.kept = true;
      st.place(pe.candidate, kept);
      eligible[pe.candidate] = 0;
    }
  }
  CollageResult r;
  r.params = edit.params;
  greedy(st, edit.params, eligible, edit.region.empty() ? nullptr : &region, control, r.candidates_considered);
  finish_result(m, st, r);
  r.times.match = m.seconds;
  r.times.assemble = seconds_since(t0);
  return r;
}

CollageResult swap_candidate(const CollageMatches& m, const CollageResult& previous, std::size_t placed, std::uint32_t candidate) {
  check_matches(m);
  if (placed >= previous.placed.size()) throw CollageError("swap_candidate: placed index out of range");
  if (candidate >= m.candidates.size()) throw CollageError("swap_candidate: candidate index out of range");
  State st(m);
  for (std::size_t i = 0; i < previous.placed.size(); ++i) {
    if (i == placed) {
      PlacedElement pe = make_placed(m, candidate, previous.params.alpha, 0);
      pe.alternatives = previous.placed[i].alternatives;  // the spot's list stays the same
      st.placed.push_back(pe);
    } else {
      st.placed.push_back(previous.placed[i]);
    }
  }
  CollageResult r = previous;
  finish_result(m, st, r);
  return r;
}

std::vector<std::uint8_t> encode_collage_result(const CollageResult& r) {
  std::vector<std::uint8_t> out;
  const auto put = [&](const auto& v) {
    const std::size_t at = out.size();
    out.resize(at + sizeof(v));
    std::memcpy(out.data() + at, &v, sizeof(v));
  };
  put(std::uint64_t(r.placed.size()));
  for (const PlacedElement& pe : r.placed) {
    put(pe.element), put(pe.candidate);
    put(pe.transform.translation.x), put(pe.transform.translation.y), put(pe.transform.translation.z);
    put(pe.transform.rotation.w), put(pe.transform.rotation.x), put(pe.transform.rotation.y), put(pe.transform.rotation.z);
    put(pe.transform.scale.x), put(pe.transform.scale.y), put(pe.transform.scale.z);
    put(pe.score), put(pe.share);
  }
  put(r.coverage), put(r.protrusion);
  return out;
}

CollageResult make_collage(const PolygonMesh& target, std::span<const PolygonMesh> elements, const CollageOptions& options,
                           const CollageControl& control) {
  if (elements.empty()) throw CollageError("make_collage: no elements");
  CollageTimes times;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<CollageElement> pre;
  pre.reserve(elements.size());
  for (const PolygonMesh& e : elements) pre.push_back(preprocess_element(e, options.preprocess, control));
  times.preprocess = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const CollageLibrary library = build_library(std::move(pre), options.library);
  times.library = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const CollageTarget t = prepare_target(target, options.target, control);
  times.target = seconds_since(t0);
  const CollageMatches matches = match_target(t, library, options.match, control);
  CollageResult r = assemble_collage(matches, options.assembly, control);
  const double assemble = r.times.assemble;
  r.times = times;
  r.times.match = matches.seconds;
  r.times.assemble = assemble;
  return r;
}

}  // namespace tools
