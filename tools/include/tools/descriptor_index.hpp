// k-nearest-neighbour search over 120-dimensional moment descriptors
// (3D Collage, section 5: all element patches' descriptors in one k-NN
// structure, queried with each target patch's).
//
// Backends (measured in docs/collage.md, where the default was chosen):
//  - brute_force: every distance, partially sorted; exact. The reference the
//    others are tested against, and the baseline of the benchmarks.
//  - kd_tree: nanoflann's k-d tree; exact with eps = 0, (1 + eps)-approximate above.
//  - faiss_flat: FAISS IndexFlatL2 (exhaustive, through BLAS); exact.
//  - faiss_hnsw: FAISS IndexHNSWFlat (graph search); approximate, recall set by ef_search.
// The libraries stay in the .cpp: nothing including this header sees them.
//
// Distances are squared Euclidean, in float. Ties are broken by the lower
// id, so exact backends agree with brute_force except where two distances
// differ by float rounding alone.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tools/moment_descriptor.hpp"

namespace tools {

enum class IndexKind : std::uint8_t { brute_force, kd_tree, faiss_flat, faiss_hnsw };

struct IndexOptions {
  IndexKind kind = IndexKind::kd_tree;
  double kd_eps = 0.0;        ///< kd_tree: 0 exact; > 0 returns neighbours within (1 + eps) of the true ones
  int kd_leaf_size = 16;
  int hnsw_m = 32;            ///< faiss_hnsw: graph degree
  int hnsw_ef_construction = 80;
  int hnsw_ef_search = 64;    ///< faiss_hnsw: larger is slower and closer to exact
};

struct Neighbour {
  std::uint32_t id = 0;       ///< position of the descriptor in the build set
  float distance2 = 0.0f;     ///< squared Euclidean distance
};

class DescriptorIndex {
 public:
  DescriptorIndex();
  /// Builds over a copy of the descriptors; ids are their positions.
  /// faiss_hnsw builds single-threaded so that the graph, and so every
  /// result, is the same on every run.
  /// \throw std::invalid_argument on a non-finite value or options out of range.
  DescriptorIndex(std::vector<Descriptor> descriptors, const IndexOptions& options = {});
  DescriptorIndex(DescriptorIndex&&) noexcept;
  DescriptorIndex& operator=(DescriptorIndex&&) noexcept;
  ~DescriptorIndex();

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] const IndexOptions& options() const;

  /// The k nearest neighbours of each query, nearest first, into
  /// out[q * k .. q * k + k) (fewer than k in the index: the rest have
  /// id ~0u and infinite distance). Safe to call from several threads.
  void search(std::span<const Descriptor> queries, std::size_t k, std::vector<Neighbour>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Exact search by computing every distance: the oracle for the others.
void brute_force_knn(std::span<const Descriptor> data, std::span<const Descriptor> queries, std::size_t k,
                     std::vector<Neighbour>& out);

}  // namespace tools
