// An instance's face deformations, in the order they apply (each names faces
// of the mesh the previous ones produced): typed, parsed and checked once
// when a document is loaded (deformation_from_json, composition_geometry.hpp),
// written back in the same form when it is saved.
//
// The list is immutable and shared by the copies of a document state (the
// undo stack keeps many), and it carries a version: copies share it, every
// list made anew gets a new one. Whoever caches what a list produces (the
// composer's meshes) compares one number a frame to know it is still current.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tools/bezier_patch.hpp"

namespace app {

class Deformations {
 public:
  Deformations() = default;
  explicit Deformations(std::vector<tools::BezierDeformation> list);

  [[nodiscard]] const std::vector<tools::BezierDeformation>& list() const;
  [[nodiscard]] std::size_t size() const { return list().size(); }
  [[nodiscard]] bool empty() const { return list().empty(); }
  [[nodiscard]] auto begin() const { return list().begin(); }
  [[nodiscard]] auto end() const { return list().end(); }
  [[nodiscard]] const tools::BezierDeformation& operator[](std::size_t k) const { return list()[k]; }
  /// The list with `d` in place of entry `k`, or appended when `k` is past the end.
  [[nodiscard]] Deformations with(std::size_t k, const tools::BezierDeformation& d) const;
  /// Equal for copies of one list; new for every list made (0: the empty list).
  [[nodiscard]] std::uint64_t version() const { return version_; }

  /// Same deformations, field by field (what a file holds of them).
  bool operator==(const Deformations& other) const;

 private:
  std::shared_ptr<const std::vector<tools::BezierDeformation>> list_;
  std::uint64_t version_ = 0;
};

/// The fields a composition file keeps of a deformation are equal.
[[nodiscard]] bool same_deformation(const tools::BezierDeformation& a, const tools::BezierDeformation& b);

}  // namespace app
