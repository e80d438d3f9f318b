// The collage pipeline end to end: the known-answer reassembly, the score on
// analytic cases, each constraint, determinism, region edits, the byte form,
// the architectural finish and the errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "collage_meshes.hpp"
#include "tools/collage.hpp"
#include "tools/collage_finish.hpp"
#include "tools/distance_field.hpp"

using namespace collagetest;
using tools::AssemblyParams;
using tools::CollageError;
using tools::CollageLibrary;
using tools::CollageMatches;
using tools::CollageResult;
using tools::CollageTarget;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<PolygonMesh> library_meshes() {
  return {
      l_block(6, 5, 3),            // 0: the three the target is made of
      gabled_house(4, 2.5, 4, 5),  // 1
      polygon_tower(8, 1.2, 7),    // 2
      box(3, 3, 3),                // 3: distractors
      wedge(3, 2, 3),              // 4
      stairs(4, 1, 0.7, 2),        // 5
      plus_block(5, 1.5),          // 6
      t_block(5, 2.5),             // 7
      spire_tower(2, 4, 2),        // 8
  };
}

struct KnownAnswer {
  PolygonMesh target;
  std::vector<Transform> truth;  // of library elements 0, 1, 2
};

// Three components at random upright similarity transforms (turn about +Y,
// scale 0.8 to 1.25), side by side on the ground.
KnownAnswer known_answer(std::uint32_t seed) {
  const auto lib = library_meshes();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(0.0, 2.0 * kPi), scale(0.8, 1.25);
  KnownAnswer k;
  const double xs[3] = {0.0, 9.0, 16.0};
  for (int i = 0; i < 3; ++i) {
    Transform t;
    t.rotation = glm::angleAxis(yaw(rng), Vec3(0, 1, 0));
    t.scale = Vec3(scale(rng));
    const tools::Aabb b = transformed(lib[std::size_t(i)], t).bounding_box();
    t.translation = Vec3(xs[i] - b.center().x, -b.min.y, -b.center().z);
    k.truth.push_back(t);
    k.target.append(transformed(lib[std::size_t(i)], t));
  }
  return k;
}

struct Pipeline {
  std::vector<PolygonMesh> meshes = library_meshes();
  CollageLibrary library;
  CollageTarget target;
  CollageMatches matches;
};

std::unique_ptr<Pipeline> run_pipeline(const PolygonMesh& target_mesh, const tools::LibraryOptions& lib_opts = {},
                                       const tools::MatchOptions& match_opts = {}) {
  auto p = std::make_unique<Pipeline>();
  std::vector<tools::CollageElement> pre;
  for (const PolygonMesh& m : p->meshes) pre.push_back(tools::preprocess_element(m));
  p->library = tools::build_library(std::move(pre), lib_opts);
  p->target = tools::prepare_target(target_mesh);
  p->matches = tools::match_target(p->target, p->library, match_opts);
  return p;
}

// The known-answer pipeline, built once for the tests that read it.
class CollageKnown : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    answer_ = new KnownAnswer(known_answer(11));
    pipeline_ = run_pipeline(answer_->target).release();
  }
  static void TearDownTestSuite() {
    delete pipeline_;
    delete answer_;
  }
  static KnownAnswer* answer_;
  static Pipeline* pipeline_;
};
KnownAnswer* CollageKnown::answer_ = nullptr;
Pipeline* CollageKnown::pipeline_ = nullptr;

// For each true part, whether a placed copy of the right element lies within
// `tolerance` (vertex Hausdorff distance, so symmetric parts count in any of
// their equivalent poses).
std::vector<bool> parts_found(const KnownAnswer& k, const Pipeline& p, const CollageResult& r, double tolerance) {
  std::vector<bool> found(3, false);
  for (int i = 0; i < 3; ++i) {
    const PolygonMesh truth = transformed(p.meshes[std::size_t(i)], k.truth[std::size_t(i)]);
    for (const auto& pe : r.placed)
      if (pe.element == std::uint32_t(i) && vertex_hausdorff(transformed(p.meshes[pe.element], pe.transform), truth) <= tolerance)
        found[std::size_t(i)] = true;
  }
  return found;
}

bool bit(const CollageMatches& m, std::uint32_t c, std::size_t k) { return (m.covered_bits(c)[k >> 6] >> (k & 63)) & 1; }

}  // namespace

TEST_F(CollageKnown, ReassemblesThreePartsFromNineWithinTwoPercent) {
  const CollageResult r = tools::assemble_collage(pipeline_->matches);
  const double u = answer_->target.bounding_box().diagonal();
  const auto found = parts_found(*answer_, *pipeline_, r, 0.02 * u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(found[std::size_t(i)]) << "component " << i;
  EXPECT_EQ(r.placed.size(), 3u);
  EXPECT_GT(r.coverage, 0.95);
  EXPECT_LT(r.protrusion, 0.05);
  for (const auto& pe : r.placed) {
    EXPECT_FALSE(pe.alternatives.empty());
    EXPECT_NE(std::find(pe.alternatives.begin(), pe.alternatives.end(), pe.candidate), pe.alternatives.end());
    EXPECT_TRUE(pe.transform.has_uniform_scale());
    EXPECT_NEAR(pe.transform.rotation.x, 0.0, 1e-9);  // upright: a turn about +Y only
    EXPECT_NEAR(pe.transform.rotation.z, 0.0, 1e-9);
  }
}

TEST(CollageAssembly, KnownAnswerOtherSeedsAndPlainNorm) {
  for (std::uint32_t seed : {3u}) {
    const KnownAnswer k = known_answer(seed);
    auto p = run_pipeline(k.target);
    const CollageResult r = tools::assemble_collage(p->matches);
    const auto found = parts_found(k, *p, r, 0.02 * k.target.bounding_box().diagonal());
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(found[std::size_t(i)]) << "seed " << seed << " component " << i;
  }
  // The paper's plain 2-norm (reported, not required: see docs/collage.md).
  const KnownAnswer k = known_answer(11);
  tools::LibraryOptions plain;
  plain.weighting = tools::DescriptorWeighting::plain;
  auto p = run_pipeline(k.target, plain);
  const CollageResult r = tools::assemble_collage(p->matches);
  const auto found = parts_found(k, *p, r, 0.02 * k.target.bounding_box().diagonal());
  std::printf("plain 2-norm: %d of 3 parts found, %zu placed, coverage %.3f\n", int(found[0] + found[1] + found[2]),
              r.placed.size(), r.coverage);
}

TEST_F(CollageKnown, DeterministicForASeed) {
  // Everything again from the meshes: the same bytes.
  auto again = run_pipeline(answer_->target);
  const auto ra = tools::assemble_collage(pipeline_->matches), rb = tools::assemble_collage(again->matches);
  EXPECT_EQ(tools::encode_collage_result(ra), tools::encode_collage_result(rb));
  EXPECT_EQ(again->matches.candidates.size(), pipeline_->matches.candidates.size());
  EXPECT_EQ(tools::encode_collage_element(again->library.elements[0]), tools::encode_collage_element(pipeline_->library.elements[0]));
  // Threads change the time, not the result.
  tools::MatchOptions one;
  one.threads = 1;
  const auto c = tools::match_target(pipeline_->target, pipeline_->library, one);
  EXPECT_EQ(tools::encode_collage_result(tools::assemble_collage(c)), tools::encode_collage_result(ra));
}

TEST(CollageScore, AnalyticCases) {
  const PolygonMesh target_mesh = box(4, 3, 2);
  const CollageTarget t = tools::prepare_target(target_mesh);
  const tools::CollageElement e = tools::preprocess_element(target_mesh);
  const double u = t.diagonal;
  const double alpha = 80.0;
  // The element equal to the target covers all of it, on its surface: Q = 1.
  const tools::Candidate same = tools::score_placement(t, e, Transform{});
  EXPECT_NEAR(same.score(alpha), 1.0, 1e-9);
  EXPECT_EQ(same.covered_count, t.coverage_samples.size());
  // Moved outward (up, off the target) it scores lower the farther it goes.
  double last = same.score(alpha);
  for (double off : {0.03, 0.06, 0.12}) {
    const double q = tools::score_placement(t, e, Transform::from_translation(Vec3(0, off * u, 0))).score(alpha);
    EXPECT_LT(q, last) << off;
    last = q;
  }
  // A copy 30% larger protrudes everywhere: its score falls as alpha grows.
  Transform big = Transform::from_uniform_scale(1.3);
  big.translation = Vec3(0, -0.45, 0);  // same centre
  const tools::Candidate grown = tools::score_placement(t, e, big);
  EXPECT_GT(grown.protruding_area, 0.9 * grown.placed_area);
  EXPECT_LT(grown.score(160.0), grown.score(80.0));
  EXPECT_LT(grown.score(80.0), grown.score(10.0));
  EXPECT_LT(grown.score(10.0), same.score(10.0) + 1e-12 + 0.7);  // bounded by its area share
  // And a copy sunk inside (70%) covers nothing and scores about 0.
  Transform small = Transform::from_uniform_scale(0.7);
  small.translation = Vec3(0, 0.45, 0);
  const tools::Candidate sunk = tools::score_placement(t, e, small);
  EXPECT_LT(sunk.score(alpha), 0.05);
  EXPECT_EQ(sunk.covered_count, 0u);
}

TEST_F(CollageKnown, SizeConstraint) {
  AssemblyParams p;
  p.min_size = 0.3;
  const CollageResult r = tools::assemble_collage(pipeline_->matches, p);
  for (const auto& pe : r.placed) EXPECT_GE(pe.share, 0.3);
  // The tower's true share is about 17%: it cannot be placed now.
  for (const auto& pe : r.placed) EXPECT_NE(pe.element, 2u);
  p.min_size = 0.9;
  EXPECT_TRUE(tools::assemble_collage(pipeline_->matches, p).placed.empty());
}

TEST_F(CollageKnown, VisibilityConstraint) {
  const CollageMatches& m = pipeline_->matches;
  for (double visibility : {0.0, 0.1, 0.5}) {
    AssemblyParams p;
    p.visibility = visibility;
    p.overlap = 1.0;
    p.target_coverage = 1.0;
    const CollageResult r = tools::assemble_collage(m, p);
    std::vector<bool> covered(pipeline_->target.coverage_samples.size(), false);
    for (const auto& pe : r.placed) {
      std::size_t mine = 0, shared = 0;
      for (std::size_t k = 0; k < covered.size(); ++k)
        if (bit(m, pe.candidate, k)) {
          ++mine;
          shared += covered[k] ? 1 : 0;
        }
      EXPECT_LE(double(shared), visibility * double(mine) + 1e-9) << visibility;
      for (std::size_t k = 0; k < covered.size(); ++k) covered[k] = covered[k] || bit(m, pe.candidate, k);
    }
  }
}

TEST_F(CollageKnown, OverlapConstraint) {
  // Oracle: each placed element's inside voxels by the six-ray vote on its
  // placed mesh, counted on the target's grid independently of the assembly.
  const CollageMatches& m = pipeline_->matches;
  for (double overlap : {0.0, 0.2}) {
    AssemblyParams p;
    p.overlap = overlap;
    p.visibility = 1.0;
    p.target_coverage = 1.0;
    const CollageResult r = tools::assemble_collage(m, p);
    ASSERT_GE(r.placed.size(), 2u);
    std::vector<std::uint8_t> occupied(pipeline_->target.grid.count(), 0);
    for (const auto& pe : r.placed) {
      const auto inside = tools::inside_voxels(transformed(pipeline_->meshes[pe.element], pe.transform), pipeline_->target.grid);
      std::size_t mine = 0, shared = 0;
      for (std::size_t v = 0; v < inside.size(); ++v)
        if (inside[v]) {
          ++mine;
          shared += occupied[v];
        }
      // One voxel layer of discretisation between the two counts: 10 % slack.
      if (mine > 0) {
        EXPECT_LE(double(shared) / double(mine), overlap + 0.1) << overlap;
      }
      for (std::size_t v = 0; v < inside.size(); ++v) occupied[v] |= inside[v];
    }
  }
}

TEST(CollageConstraints, OverlappingCopiesNeedLooseVisibilityAndOverlap) {
  // The case built to violate both: a target made of two copies of one box
  // overlapping by 3/8 of their length, the box the only element. The second
  // copy shares coverage and volume with the first; only the loose settings let it in.
  const PolygonMesh b = box(4, 3, 2);
  PolygonMesh target = b;
  target.append(transformed(b, Transform::from_translation(Vec3(2.5, 0, 0))));
  const CollageTarget t = tools::prepare_target(target);
  std::vector<tools::CollageElement> els{tools::preprocess_element(b)};
  const CollageLibrary lib = tools::build_library(std::move(els));
  const CollageMatches m = tools::match_target(t, lib);
  AssemblyParams loose;
  loose.visibility = 1.0;
  loose.overlap = 1.0;
  // How many copies a result has at each of the two true poses (within 2% of the diagonal and 5% in scale).
  const double tol = 0.02 * t.diagonal;
  const auto positions = [tol](const CollageResult& r) {
    int at[2] = {0, 0};
    for (const auto& pe : r.placed)
      for (int i = 0; i < 2; ++i)
        if (glm::length(pe.transform.translation - Vec3(2.5 * i, 0, 0)) < tol && std::abs(pe.transform.scale.x - 1.0) < 0.05) ++at[i];
    return std::pair<int, int>(at[0], at[1]);
  };
  const CollageResult both = tools::assemble_collage(m, loose);
  // Loose: both positions (and, at visibility 1, near-duplicates adding a sliver each).
  EXPECT_GE(positions(both).first, 1);
  EXPECT_GE(positions(both).second, 1);
  EXPECT_GT(both.coverage, 0.95);
  AssemblyParams visibility = loose;
  visibility.visibility = 0.1;
  const auto pv = positions(tools::assemble_collage(m, visibility));
  EXPECT_EQ(std::min(pv.first, 1) + std::min(pv.second, 1), 1);
  AssemblyParams overlap = loose;
  overlap.overlap = 0.1;
  const auto po = positions(tools::assemble_collage(m, overlap));
  EXPECT_EQ(std::min(po.first, 1) + std::min(po.second, 1), 1);
  std::size_t first = 0, second = 0;
  while (glm::length(both.placed[first].transform.translation) > tol) ++first;
  while (glm::length(both.placed[second].transform.translation - Vec3(2.5, 0, 0)) > tol) ++second;
  // The second copy really overlaps the first by about 3/8 of its volume (oracle: six-ray vote on the placed meshes).
  const auto a = tools::inside_voxels(transformed(b, both.placed[first].transform), t.grid);
  const auto c = tools::inside_voxels(transformed(b, both.placed[second].transform), t.grid);
  std::size_t vol = 0, shared = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
    if (c[v]) ++vol, shared += a[v];
  EXPECT_NEAR(double(shared) / double(vol), 1.5 / 4.0, 0.1);
}

TEST_F(CollageKnown, ProportionConstraint) {
  AssemblyParams p;
  p.proportions.assign(pipeline_->library.elements.size(), 0.0);
  p.proportions[0] = 0.2;  // the L block's true proportion is about 0.45
  p.proportion_tolerance = 0.1;
  p.visibility = 1.0;
  const CollageResult r = tools::assemble_collage(pipeline_->matches, p);
  for (const auto& pe : r.placed)
    if (pe.element == 0) {
      EXPECT_NEAR(pipeline_->matches.candidates[pe.candidate].proportion, 0.2, 0.02 + 1e-12);
    }
  const auto found = parts_found(*answer_, *pipeline_, r, 0.02 * answer_->target.bounding_box().diagonal());
  EXPECT_FALSE(found[0]);
}

TEST_F(CollageKnown, ReassemblyAfterAParameterChangeReusesMatches) {
  AssemblyParams p;
  const CollageResult a = tools::assemble_collage(pipeline_->matches, p);
  p.alpha = 40.0;
  p.visibility = 0.2;
  const CollageResult b = tools::assemble_collage(pipeline_->matches, p);
  EXPECT_FALSE(b.placed.empty());
  EXPECT_EQ(b.params.alpha, 40.0);
  // Scores follow alpha without matching again.
  for (const auto& pe : b.placed) EXPECT_DOUBLE_EQ(pe.score, pipeline_->matches.candidates[pe.candidate].score(40.0));
  (void)a;
}

TEST_F(CollageKnown, RegionEditsKeepAndDisregard) {
  const CollageMatches& m = pipeline_->matches;
  const CollageResult base = tools::assemble_collage(m);
  ASSERT_EQ(base.placed.size(), 3u);
  // Region: the right-hand third (the tower's), with the tower disallowed there.
  tools::RegionEdit edit;
  for (std::uint32_t k = 0; k < pipeline_->target.coverage_samples.size(); ++k)
    if (pipeline_->target.coverage_samples[k].x > 13.0) edit.region.push_back(k);
  edit.elements = {3, 4, 5, 6, 7, 8};
  const CollageResult r = tools::recompute_region(m, base, edit);
  std::size_t kept = 0;
  for (const auto& pe : r.placed) {
    if (pe.kept) {
      ++kept;
      EXPECT_NE(pe.element, 2u);  // the tower was in the region: not kept
    } else {
      EXPECT_NE(std::find(edit.elements.begin(), edit.elements.end(), pe.element), edit.elements.end());
    }
  }
  EXPECT_EQ(kept, 2u);
  // Keep and disregard: disregarding the first drops it and its candidate.
  tools::RegionEdit edit2;
  edit2.disregard = {0};
  edit2.keep = {1, 2};
  const CollageResult r2 = tools::recompute_region(m, base, edit2);
  for (const auto& pe : r2.placed) EXPECT_NE(pe.candidate, base.placed[0].candidate);
  std::size_t kept2 = 0;
  for (const auto& pe : r2.placed) kept2 += pe.kept ? 1 : 0;
  EXPECT_EQ(kept2, 2u);
  // Swap: the first element for its second-best alternative.
  ASSERT_GE(base.placed[0].alternatives.size(), 2u);
  const std::uint32_t other = base.placed[0].alternatives[1];
  const CollageResult s = tools::swap_candidate(m, base, 0, other);
  EXPECT_EQ(s.placed[0].candidate, other);
  EXPECT_EQ(s.placed[0].alternatives, base.placed[0].alternatives);
  EXPECT_LE(s.coverage, base.coverage + 1e-12);
  EXPECT_THROW((void)tools::swap_candidate(m, base, 9, other), CollageError);
  tools::RegionEdit bad;
  bad.keep = {7};
  EXPECT_THROW((void)tools::recompute_region(m, base, bad), CollageError);
}

TEST_F(CollageKnown, ArchitecturalFinishSnapsOntoTheGround) {
  CollageResult r = tools::assemble_collage(pipeline_->matches);
  ASSERT_FALSE(r.placed.empty());
  const double u = pipeline_->target.diagonal;
  // Lift the first element 1% of the diagonal: the finish puts it back down.
  r.placed[0].transform.translation.y += 0.01 * u;
  const tools::FinishReport report = tools::finish_architectural(r, pipeline_->matches, pipeline_->meshes);
  bool moved_first = false;
  for (const auto& mv : report.moves)
    if (mv.placed == 0) {
      moved_first = true;
      EXPECT_EQ(mv.onto, -1);
      EXPECT_NEAR(mv.distance, 0.01 * u, 0.005 * u);
    }
  EXPECT_TRUE(moved_first);
  const PolygonMesh placed = transformed(pipeline_->meshes[r.placed[0].element], r.placed[0].transform);
  EXPECT_NEAR(placed.bounding_box().min.y, pipeline_->target.ground, 1e-6 * u);
  EXPECT_EQ(report.snapped, report.moves.size());
  for (const auto& mv : report.moves) EXPECT_LE(mv.distance, 0.03 * u + 1e-12);
}

TEST(CollageElementBytes, RoundTripAndBadBytes) {
  const tools::CollageElement e = tools::preprocess_element(l_block(6, 5, 3));
  const auto bytes = tools::encode_collage_element(e);
  std::printf("encoded element: %zu bytes (%zu + %zu patches)\n", bytes.size(), e.patches.upright.size(), e.patches.free.size());
  const tools::CollageElement back = tools::decode_collage_element(bytes);
  EXPECT_EQ(tools::encode_collage_element(back), bytes);
  EXPECT_EQ(back.patches.upright.size(), e.patches.upright.size());
  EXPECT_EQ(back.score_samples, e.score_samples);
  auto truncated = bytes;
  truncated.resize(bytes.size() / 2);
  EXPECT_THROW((void)tools::decode_collage_element(truncated), CollageError);
  auto magic = bytes;
  magic[0] = 'X';
  EXPECT_THROW((void)tools::decode_collage_element(magic), CollageError);
  auto version = bytes;
  version[6] = 99;
  try {
    (void)tools::decode_collage_element(version);
    FAIL() << "version accepted";
  } catch (const CollageError& err) {
    EXPECT_NE(std::string(err.what()).find("version"), std::string::npos);
  }
  auto trailing = bytes;
  trailing.push_back(0);
  EXPECT_THROW((void)tools::decode_collage_element(trailing), CollageError);
  EXPECT_THROW((void)tools::decode_collage_element({}), CollageError);
}

TEST(CollageErrors, BadInputs) {
  const PolygonMesh good = box(1, 1, 1);
  EXPECT_THROW((void)tools::prepare_target(PolygonMesh{}), CollageError);  // empty target
  PolygonMesh flat;  // faces, but no area
  for (int i = 0; i < 3; ++i) flat.add_vertex(Vec3(i, 0, 0));
  flat.add_face({0, 1, 2});
  EXPECT_THROW((void)tools::prepare_target(flat), CollageError);     // no surface
  EXPECT_THROW((void)tools::preprocess_element(flat), CollageError);
  PolygonMesh nan = good;
  nan.position(3).y = std::nan("");
  EXPECT_THROW((void)tools::prepare_target(nan), CollageError);
  EXPECT_THROW((void)tools::preprocess_element(nan), CollageError);
  EXPECT_THROW((void)tools::build_library({}), CollageError);         // no elements
  EXPECT_THROW((void)tools::make_collage(good, std::span<const PolygonMesh>{}), CollageError);
  tools::TargetOptions to;
  to.field_resolution = 2;
  EXPECT_THROW((void)tools::prepare_target(good, to), CollageError);
  tools::PreprocessOptions po;
  po.patch_radii = {0.1, -0.2};
  EXPECT_THROW((void)tools::preprocess_element(good, po), CollageError);

  const CollageTarget t = tools::prepare_target(good);
  std::vector<tools::CollageElement> els{tools::preprocess_element(good)};
  const CollageLibrary lib = tools::build_library(std::move(els));
  tools::MatchOptions mo;
  mo.elements = {5};
  EXPECT_THROW((void)tools::match_target(t, lib, mo), CollageError);
  const CollageMatches m = tools::match_target(t, lib);
  using Edit = void (*)(AssemblyParams&);
  const Edit edits[] = {[](AssemblyParams& p) { p.alpha = -1; }, [](AssemblyParams& p) { p.min_size = 2; },
                        [](AssemblyParams& p) { p.visibility = std::nan(""); }, [](AssemblyParams& p) { p.overlap = -0.1; },
                        [](AssemblyParams& p) { p.target_coverage = 0; }, [](AssemblyParams& p) { p.proportions = {1, 2, 3}; }};
  for (Edit bad : edits) {
    AssemblyParams p;
    bad(p);
    EXPECT_THROW((void)tools::assemble_collage(m, p), CollageError);
  }
  // Cancelling from the progress callback or the flag.
  tools::CollageControl stop;
  stop.progress = [](std::string_view, double) { return false; };
  EXPECT_THROW((void)tools::prepare_target(good, {}, stop), tools::CollageCancelled);
  std::atomic<bool> flag{true};
  tools::CollageControl flagged;
  flagged.cancel = &flag;
  EXPECT_THROW((void)tools::match_target(t, lib, {}, flagged), tools::CollageCancelled);
}

TEST(CollageAssembly, MakeCollageReportsStages) {
  const auto meshes = library_meshes();
  const KnownAnswer k = known_answer(11);
  std::size_t calls = 0;
  tools::CollageControl control;
  control.progress = [&](std::string_view, double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    ++calls;
    return true;
  };
  const CollageResult r = tools::make_collage(k.target, meshes, {}, control);
  EXPECT_EQ(r.placed.size(), 3u);
  EXPECT_GT(calls, 10u);
  EXPECT_GT(r.times.preprocess, 0.0);
  EXPECT_GT(r.times.target, 0.0);
  EXPECT_GT(r.times.match, 0.0);
  EXPECT_GT(r.times.assemble, 0.0);
}
