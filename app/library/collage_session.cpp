#include "collage_session.hpp"

#include <chrono>
#include <stdexcept>

#include "collage_cache.hpp"
#include "component_library.hpp"

namespace app {

struct CollageSession::State {
  std::filesystem::path library_path;
  std::unique_ptr<ComponentLibrary> library;
  // Pre-processed elements by mesh hash: a component is pre-processed once a session.
  std::map<std::string, tools::CollageElement> elements;
  std::map<std::int64_t, std::string> hash_of;
  std::map<std::int64_t, tools::PolygonMesh> meshes;

  // What the last run built, and what it was built from.
  std::vector<std::int64_t> library_ids;   // the elements of `collage_library`, in order
  std::optional<tools::CollageLibrary> collage_library;
  std::vector<std::uint8_t> target_key;    // the target mesh's blob: a new target means a new field
  std::optional<tools::CollageTarget> target;
  std::optional<tools::CollageMatches> matches;
  tools::MatchOptions match_options;
  std::optional<tools::CollageResult> result;
  bool finish = true;
};

namespace {

// The architectural finish on `result` when `on`; `ids` are the elements in
// the matches' order, `meshes` their meshes by library id.
std::optional<tools::FinishReport> finished(bool on, const std::vector<std::int64_t>& ids,
                                            const std::map<std::int64_t, tools::PolygonMesh>& meshes,
                                            const tools::CollageMatches& matches, tools::CollageResult& result) {
  if (!on) return std::nullopt;
  std::vector<tools::PolygonMesh> in_order;
  for (std::int64_t id : ids) in_order.push_back(meshes.at(id));
  return tools::finish_architectural(result, matches, in_order);
}

}  // namespace

CollageSession::CollageSession(std::filesystem::path library_path) : state_(std::make_unique<State>()) {
  state_->library_path = std::move(library_path);
}

CollageSession::~CollageSession() = default;

namespace {

bool same_match_options(const tools::MatchOptions& a, const tools::MatchOptions& b) {
  return a.mode == b.mode && a.neighbours == b.neighbours && a.coverage_distance == b.coverage_distance &&
         a.refine_per_origin == b.refine_per_origin && a.refine_iterations == b.refine_iterations &&
         a.refine_alpha == b.refine_alpha && a.elements == b.elements;
}

std::vector<std::uint8_t> mesh_key(const tools::PolygonMesh& mesh) {
  std::vector<std::uint8_t> key;
  for (const tools::Vec3& p : mesh.positions()) {
    const auto* b = reinterpret_cast<const std::uint8_t*>(&p);
    key.insert(key.end(), b, b + sizeof p);
  }
  const auto faces = mesh.face_count();
  key.insert(key.end(), reinterpret_cast<const std::uint8_t*>(&faces),
             reinterpret_cast<const std::uint8_t*>(&faces) + sizeof faces);
  return key;
}

CollageOutcome outcome_of(const tools::CollageResult& result, const tools::CollageMatches& matches,
                          const std::vector<std::int64_t>& ids, const tools::FinishReport* finish) {
  CollageOutcome out;
  out.coverage = result.coverage;
  out.protrusion = result.protrusion;
  out.times = result.times;
  for (const tools::PlacedElement& p : result.placed) {
    CollagePart part{ids.at(p.element), p.transform, p.score, p.share, std::nullopt, {}, p.kept};
    for (std::uint32_t c : p.alternatives) {
      const tools::Candidate& cand = matches.candidates.at(c);
      part.alternatives.push_back({c, ids.at(cand.element), cand.transform, cand.score(result.params.alpha)});
      if (part.alternatives.size() >= 8) break;
    }
    out.parts.push_back(std::move(part));
  }
  if (finish) {
    out.snapped = finish->snapped;
    for (const tools::FinishMove& m : finish->moves)
      if (m.onto >= 0 && m.placed < out.parts.size()) out.parts[m.placed].onto = std::size_t(m.onto);
  }
  return out;
}

}  // namespace

CollageOutcome CollageSession::run(const CollageRequest& request, const tools::CollageControl& control) {
  State& s = *state_;
  if (request.components.empty()) throw tools::CollageError("collage: no elements (choose at least one component)");
  if (!s.library) s.library = std::make_unique<ComponentLibrary>(s.library_path);

  // Elements: pre-processed once a session, in the order asked.
  const bool same_elements = s.collage_library && s.library_ids == request.components;
  if (!same_elements) {
    std::vector<tools::CollageElement> elements;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < request.components.size(); ++k) {
      const std::int64_t id = request.components[k];
      if (!s.hash_of.count(id)) {
        s.hash_of[id] = s.library->summary(id).mesh_hash;
        s.meshes[id] = s.library->mesh(id);
      }
      auto it = s.elements.find(s.hash_of[id]);
      if (it == s.elements.end()) {
        // From the library's cache (computed and stored when missing), as `collage` does.
        tools::CollageControl inner;
        inner.cancel = control.cancel;
        it = s.elements.emplace(s.hash_of[id], collage_element_for(*s.library, id, library_preprocess_options(), inner))
                 .first;
      }
      elements.push_back(it->second);
      if (control.progress && !control.progress("pre-processing the elements", double(k + 1) / request.components.size()))
        throw tools::CollageCancelled();
      if (control.cancel && control.cancel->load()) throw tools::CollageCancelled();
    }
    s.collage_library = tools::build_library(std::move(elements));
    s.library_ids = request.components;
    s.matches.reset();
    (void)start;
  }
  const std::vector<std::uint8_t> key = mesh_key(request.target);
  if (!s.target || key != s.target_key) {
    s.target = tools::prepare_target(request.target, {}, control);
    s.target_key = key;
    s.matches.reset();
  }
  CollageOutcome out;
  if (!s.matches || !same_match_options(s.match_options, request.match)) {
    s.matches = tools::match_target(*s.target, *s.collage_library, request.match, control);
    s.match_options = request.match;
  } else {
    out.reassembled_only = true;
  }
  s.result = tools::assemble_collage(*s.matches, request.assembly, control);
  s.finish = request.finish;
  const std::optional<tools::FinishReport> finish = finished(s.finish, s.library_ids, s.meshes, *s.matches, *s.result);
  const bool reused = out.reassembled_only;
  out = outcome_of(*s.result, *s.matches, s.library_ids, finish ? &*finish : nullptr);
  out.reassembled_only = reused;
  return out;
}

CollageOutcome CollageSession::adjust_region(const std::vector<std::size_t>& region, const std::vector<std::size_t>& keep,
                                             const std::vector<std::size_t>& disregard,
                                             const tools::AssemblyParams& params,
                                             const std::vector<std::int64_t>& elements,
                                             const tools::CollageControl& control) {
  State& s = *state_;
  if (!s.result || !s.matches) throw std::logic_error("collage: run it once before adjusting a region");
  tools::RegionEdit edit;
  edit.params = params;
  // The region: the target samples the chosen parts cover.
  std::vector<std::uint8_t> in_region(s.target->coverage_samples.size(), 0);
  for (std::size_t k : region) {
    const auto bits = s.matches->covered_bits(s.result->placed.at(k).candidate);
    for (std::size_t i = 0; i < in_region.size(); ++i)
      if (bits[i / 64] >> (i % 64) & 1u) in_region[i] = 1;
  }
  for (std::size_t i = 0; i < in_region.size(); ++i)
    if (in_region[i]) edit.region.push_back(std::uint32_t(i));
  if (edit.region.empty()) throw tools::CollageError("collage: the chosen parts cover no part of the target");
  for (std::int64_t id : elements)
    for (std::size_t k = 0; k < s.library_ids.size(); ++k)
      if (s.library_ids[k] == id) edit.elements.push_back(std::uint32_t(k));
  for (std::size_t k : keep) edit.keep.push_back(std::uint32_t(k));
  for (std::size_t k : disregard) edit.disregard.push_back(std::uint32_t(k));
  s.result = tools::recompute_region(*s.matches, *s.result, edit, control);
  const std::optional<tools::FinishReport> finish = finished(s.finish, s.library_ids, s.meshes, *s.matches, *s.result);
  return outcome_of(*s.result, *s.matches, s.library_ids, finish ? &*finish : nullptr);
}

CollageOutcome CollageSession::reassemble(const tools::AssemblyParams& params, bool adopt) {
  State& s = *state_;
  if (!s.result || !s.matches) throw std::logic_error("collage: run it once before changing its parameters");
  tools::CollageResult result = tools::assemble_collage(*s.matches, params);
  const std::optional<tools::FinishReport> finish = finished(s.finish, s.library_ids, s.meshes, *s.matches, result);
  CollageOutcome out = outcome_of(result, *s.matches, s.library_ids, finish ? &*finish : nullptr);
  out.reassembled_only = true;
  if (adopt) s.result = std::move(result);
  return out;
}

CollageOutcome CollageSession::swap(std::size_t part, std::size_t alternative) {
  State& s = *state_;
  if (!s.result || !s.matches) throw std::logic_error("collage: nothing to swap before a run");
  const tools::PlacedElement& placed = s.result->placed.at(part);
  const std::uint32_t candidate = placed.alternatives.at(alternative);
  s.result = tools::swap_candidate(*s.matches, *s.result, part, candidate);
  return outcome_of(*s.result, *s.matches, s.library_ids, nullptr);
}

}  // namespace app
