#include "tools/descriptor_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <faiss/IndexFlat.h>
#include <faiss/IndexHNSW.h>
#include <nanoflann.hpp>
#include <omp.h>

namespace tools {
namespace {

constexpr int kDim = int(kDescriptorSize);
using FaissId = faiss::Index::idx_t;

struct DescriptorSet {
  const std::vector<Descriptor>* data = nullptr;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return data->size(); }
  [[nodiscard]] float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*data)[i][d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, DescriptorSet, float, std::uint32_t>,
                                                   DescriptorSet, kDim, std::uint32_t>;

float distance2(const Descriptor& a, const Descriptor& b) {
  float s = 0.0f;
  for (int i = 0; i < kDim; ++i) {
    const float d = a[i] - b[i];
    s += d * d;
  }
  return s;
}

bool nearer(const Neighbour& a, const Neighbour& b) {
  return a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.id < b.id);
}

// Sorts each query's k results and fills missing slots.
void finish_row(Neighbour* row, std::size_t found, std::size_t k) {
  std::sort(row, row + found, nearer);
  for (std::size_t i = found; i < k; ++i) row[i] = {~0u, std::numeric_limits<float>::infinity()};
}

}  // namespace

struct DescriptorIndex::Impl {
  IndexOptions options;
  std::vector<Descriptor> data;
  DescriptorSet set;
  std::unique_ptr<KdTree> kd;
  std::unique_ptr<faiss::IndexFlatL2> flat;
  std::unique_ptr<faiss::IndexHNSWFlat> hnsw;
};

DescriptorIndex::DescriptorIndex() : impl_(std::make_unique<Impl>()) {}
DescriptorIndex::DescriptorIndex(DescriptorIndex&&) noexcept = default;
DescriptorIndex& DescriptorIndex::operator=(DescriptorIndex&&) noexcept = default;
DescriptorIndex::~DescriptorIndex() = default;

DescriptorIndex::DescriptorIndex(std::vector<Descriptor> descriptors, const IndexOptions& options)
    : impl_(std::make_unique<Impl>()) {
  for (const Descriptor& d : descriptors)
    for (float v : d)
      if (!std::isfinite(v)) throw std::invalid_argument("DescriptorIndex: a descriptor value is not finite");
  if (!(options.kd_eps >= 0.0) || options.kd_leaf_size < 1 || options.hnsw_m < 2 || options.hnsw_ef_search < 1 ||
      options.hnsw_ef_construction < 1)
    throw std::invalid_argument("DescriptorIndex: options out of range");
  impl_->options = options;
  impl_->data = std::move(descriptors);
  impl_->set.data = &impl_->data;
  if (impl_->data.empty()) return;
  const auto* raw = reinterpret_cast<const float*>(impl_->data.data());
  switch (options.kind) {
    case IndexKind::brute_force: break;
    case IndexKind::kd_tree:
      impl_->kd = std::make_unique<KdTree>(kDim, impl_->set,
                                           nanoflann::KDTreeSingleIndexAdaptorParams(std::size_t(options.kd_leaf_size)));
      break;
    case IndexKind::faiss_flat:
      impl_->flat = std::make_unique<faiss::IndexFlatL2>(kDim);
      impl_->flat->add(FaissId(impl_->data.size()), raw);
      break;
    case IndexKind::faiss_hnsw: {
      impl_->hnsw = std::make_unique<faiss::IndexHNSWFlat>(kDim, options.hnsw_m);
      impl_->hnsw->hnsw.efConstruction = options.hnsw_ef_construction;
      impl_->hnsw->hnsw.efSearch = options.hnsw_ef_search;
      // Parallel insertion makes the graph depend on thread timing.
      const int threads = omp_get_max_threads();
      omp_set_num_threads(1);
      impl_->hnsw->add(FaissId(impl_->data.size()), raw);
      omp_set_num_threads(threads);
      break;
    }
  }
}

std::size_t DescriptorIndex::size() const { return impl_->data.size(); }
const IndexOptions& DescriptorIndex::options() const { return impl_->options; }

void DescriptorIndex::search(std::span<const Descriptor> queries, std::size_t k, std::vector<Neighbour>& out) const {
  out.assign(queries.size() * k, Neighbour{});
  if (k == 0) return;
  const std::size_t n = impl_->data.size();
  if (n == 0) {
    for (std::size_t q = 0; q < queries.size(); ++q) finish_row(out.data() + q * k, 0, k);
    return;
  }
  switch (impl_->options.kind) {
    case IndexKind::brute_force: brute_force_knn(impl_->data, queries, k, out); return;
    case IndexKind::kd_tree: {
      std::vector<std::uint32_t> ids(k);
      std::vector<float> d2(k);
      const nanoflann::SearchParams params(32, float(impl_->options.kd_eps), true);
      for (std::size_t q = 0; q < queries.size(); ++q) {
        nanoflann::KNNResultSet<float, std::uint32_t> result(k);
        result.init(ids.data(), d2.data());
        impl_->kd->findNeighbors(result, queries[q].data(), params);
        const std::size_t found = result.size();
        Neighbour* row = out.data() + q * k;
        for (std::size_t i = 0; i < found; ++i) row[i] = {ids[i], d2[i]};
        finish_row(row, found, k);
      }
      return;
    }
    case IndexKind::faiss_flat:
    case IndexKind::faiss_hnsw: {
      std::vector<float> d2(queries.size() * k);
      std::vector<FaissId> ids(queries.size() * k);
      const auto* raw = reinterpret_cast<const float*>(queries.data());
      if (impl_->flat)
        impl_->flat->search(FaissId(queries.size()), raw, FaissId(k), d2.data(), ids.data());
      else
        impl_->hnsw->search(FaissId(queries.size()), raw, FaissId(k), d2.data(), ids.data());
      for (std::size_t q = 0; q < queries.size(); ++q) {
        Neighbour* row = out.data() + q * k;
        std::size_t found = 0;
        for (std::size_t i = 0; i < k; ++i)
          if (ids[q * k + i] >= 0) row[found++] = {std::uint32_t(ids[q * k + i]), d2[q * k + i]};
        finish_row(row, found, k);
      }
      return;
    }
  }
}

void brute_force_knn(std::span<const Descriptor> data, std::span<const Descriptor> queries, std::size_t k,
                     std::vector<Neighbour>& out) {
  out.assign(queries.size() * k, Neighbour{});
  std::vector<Neighbour> all(data.size());
  for (std::size_t q = 0; q < queries.size(); ++q) {
    for (std::size_t i = 0; i < data.size(); ++i) all[i] = {std::uint32_t(i), distance2(queries[q], data[i])};
    const std::size_t found = std::min(k, data.size());
    std::partial_sort(all.begin(), all.begin() + std::ptrdiff_t(found), all.end(), nearer);
    Neighbour* row = out.data() + q * k;
    std::copy(all.begin(), all.begin() + std::ptrdiff_t(found), row);
    finish_row(row, found, k);
  }
}

}  // namespace tools
