// The collage pipeline end to end: the known-answer reassembly, determinism,
// the constraints, region edits and the result's bookkeeping.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "collage_meshes.hpp"
#include "tools/collage.hpp"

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
      l_block(6, 5, 3),              // 0: the three the target is made of
      gabled_house(4, 2.5, 4, 5),    // 1
      polygon_tower(8, 1.2, 7),      // 2
      box(3, 3, 3),                  // 3: distractors
      wedge(3, 2, 3),                // 4
      stairs(4, 1, 0.7, 2),          // 5
      plus_block(5, 1.5),            // 6
      t_block(5, 2.5),               // 7
      spire_tower(2, 4, 2),          // 8
  };
}

struct KnownAnswer {
  PolygonMesh target;
  std::vector<Transform> truth;  // of library elements 0, 1, 2
};

// Three components at random upright similarity transforms, side by side on the ground.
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
    // Centre the part's footprint on its slot.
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

std::unique_ptr<Pipeline> run_pipeline(const PolygonMesh& target_mesh, tools::LibraryOptions lib_opts = {},
                                       tools::MatchOptions match_opts = {}) {
  auto p = std::make_unique<Pipeline>();
  std::vector<tools::CollageElement> pre;
  auto t0 = std::chrono::steady_clock::now();
  const auto lap = [&](const char* what) {
    const auto t1 = std::chrono::steady_clock::now();
    std::printf("%s %.3f s\n", what, std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
  };
  for (const PolygonMesh& m : p->meshes) pre.push_back(tools::preprocess_element(m));
  lap("preprocess");
  p->library = tools::build_library(std::move(pre), lib_opts);
  lap("library");
  p->target = tools::prepare_target(target_mesh);
  lap("target");
  p->matches = tools::match_target(p->target, p->library, match_opts);
  lap("match");
  return p;
}

}  // namespace

TEST(CollageAssembly, ProbeIndexSpeed) {
  const KnownAnswer k = known_answer(11);
  auto p = run_pipeline(k.target);
  std::vector<tools::Descriptor> queries;
  for (const auto& rec : p->target.patches.upright) {
    tools::Descriptor d = rec.moments;
    tools::apply_weighting(d, tools::DescriptorWeighting::per_order);
    queries.push_back(d);
  }
  std::vector<tools::Descriptor> data;
  for (const auto& e : p->library.elements)
    for (const auto& rec : e.patches.upright) {
      tools::Descriptor d = rec.moments;
      tools::apply_weighting(d, tools::DescriptorWeighting::per_order);
      data.push_back(d);
    }
  std::printf("data %zu queries %zu\n", data.size(), queries.size());
  for (auto kind : {tools::IndexKind::brute_force, tools::IndexKind::kd_tree, tools::IndexKind::faiss_flat, tools::IndexKind::faiss_hnsw}) {
    tools::IndexOptions io;
    io.kind = kind;
    auto t0 = std::chrono::steady_clock::now();
    tools::DescriptorIndex index(data, io);
    auto t1 = std::chrono::steady_clock::now();
    std::vector<tools::Neighbour> out;
    index.search(queries, 6, out);
    auto t2 = std::chrono::steady_clock::now();
    std::printf("kind %d build %.3f s search %.3f s\n", int(kind), std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count());
  }
}

TEST(CollageAssembly, KnownAnswerReassemblesThreeParts) {
  const KnownAnswer k = known_answer(std::getenv("SEED") ? std::uint32_t(std::atoi(std::getenv("SEED"))) : 11u);
  auto t0 = std::chrono::steady_clock::now();
  tools::MatchOptions mo;
  if (const char* it = std::getenv("REFINE_IT")) mo.refine_iterations = std::atoi(it);
  AssemblyParams ap;
  if (const char* a = std::getenv("ALPHA")) ap.alpha = mo.refine_alpha = std::atof(a);
  auto p = run_pipeline(k.target, {}, mo);
  const CollageResult r = tools::assemble_collage(p->matches, ap);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double u = k.target.bounding_box().diagonal();
  std::printf("candidates %zu queries %zu placed %zu coverage %.3f protrusion %.3f (%.2f s)\n", p->matches.candidates.size(),
              p->matches.queries, r.placed.size(), r.coverage, r.protrusion, secs);
  for (const auto& pe : r.placed) {
    double best = 1e300;
    int which = -1;
    for (int i = 0; i < 3; ++i) {
      const double h = vertex_hausdorff(transformed(p->meshes[pe.element], pe.transform),
                                        transformed(p->meshes[std::size_t(i)], k.truth[std::size_t(i)]));
      if (h < best) best = h, which = i;
    }
    std::printf("  element %u score %.3f share %.3f  nearest truth %d at %.4f u  s %.4f t %.3f %.3f %.3f yaw %.3f | truth s %.4f t %.3f %.3f %.3f yaw %.3f\n", pe.element, pe.score, pe.share, which,
                best / u, pe.transform.scale.x, pe.transform.translation.x, pe.transform.translation.y, pe.transform.translation.z,
                2 * std::atan2(pe.transform.rotation.y, pe.transform.rotation.w), k.truth[which].scale.x, k.truth[which].translation.x,
                k.truth[which].translation.y, k.truth[which].translation.z, 2 * std::atan2(k.truth[which].rotation.y, k.truth[which].rotation.w));
  }
  for (int i = 0; i < 3; ++i) {
    const PolygonMesh truth = transformed(p->meshes[std::size_t(i)], k.truth[std::size_t(i)]);
    bool found = false;
    for (const auto& pe : r.placed)
      if (pe.element == std::uint32_t(i) && vertex_hausdorff(transformed(p->meshes[pe.element], pe.transform), truth) <= 0.02 * u)
        found = true;
    EXPECT_TRUE(found) << "component " << i;
  }
}
