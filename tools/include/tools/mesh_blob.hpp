// A compact, versioned binary form of PolygonMesh, for the component library
// (SQLite BLOBs) and for meshes embedded in composition files.
//
// Layout (little-endian): "ACMESH" magic, u16 version, counts, then positions
// (f64), face valences, corner vertex indices, face materials, materials and
// optional corner uvs. Reading validates everything (sizes, index ranges,
// finite coordinates), so a damaged blob is an error, never a crash.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct MeshBlobError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::vector<std::uint8_t> encode_mesh_blob(const PolygonMesh& mesh);

/// \throw MeshBlobError naming what is wrong (truncated, bad magic, newer version, index out of range, NaN).
[[nodiscard]] PolygonMesh decode_mesh_blob(std::span<const std::uint8_t> bytes);

/// SHA-256 of the bytes, as 64 lower-case hex digits: the content hash by
/// which compositions key their components and images and libraries check
/// their meshes. Cryptographic, so that no crafted mesh or image can pose as
/// another (a 64-bit hash could be collided on purpose).
[[nodiscard]] std::string content_hash(std::span<const std::uint8_t> bytes);

/// The hash files from before SHA-256 carry: 64-bit FNV-1a as 16 hex digits.
/// Only for checking those files; never written.
[[nodiscard]] std::string legacy_content_hash(std::span<const std::uint8_t> bytes);

/// True when `hash` is the bytes' content_hash, or (16 hex digits) their
/// legacy_content_hash.
[[nodiscard]] bool matches_content_hash(std::span<const std::uint8_t> bytes, const std::string& hash);

}  // namespace tools
