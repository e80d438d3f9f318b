// An instance's face deformations, in the order they apply (each names faces
// of the mesh the previous ones produced): typed, parsed and checked once
// when a document is loaded (deformations_from_json), written back in the
// same form when it is saved.
//
// The list is immutable and shared by the copies of a document state (the
// undo stack keeps many), and it carries a version: copies share it, every
// list made anew gets a new one. Whoever caches what a list produces (the
// composer's meshes) compares one number a frame to know it is still current.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/bezier_patch.hpp"

namespace app {

/// A deformation in a file is malformed; the message names the field.
struct DeformationFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

/// A Bezier deformation as stored in an instance's "deformations" list:
/// {"type": "bezier", "seed_face", "region_faces", "corners", "offsets": 16 [x,y,z]
/// row-major by (i, j), "resolution": [N, M]}. Offsets are in the component's
/// own frame, so moving or snapping the instance keeps the deformation.
[[nodiscard]] nlohmann::json deformation_to_json(const tools::BezierDeformation& d);
/// Every field is checked: the type, face and vertex indices (non-negative
/// integers), 16 finite offsets, resolutions in [1, kMaxBezierResolution].
/// \throw DeformationFormatError naming the field and what is wrong with it.
[[nodiscard]] tools::BezierDeformation deformation_from_json(const nlohmann::json& j);
/// An instance's "deformations" list. \throw DeformationFormatError naming the entry (from 1) and the field.
[[nodiscard]] Deformations deformations_from_json(const nlohmann::json& list);
[[nodiscard]] nlohmann::json deformations_to_json(const Deformations& list);

}  // namespace app
