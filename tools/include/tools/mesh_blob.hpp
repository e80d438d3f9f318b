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

/// 64-bit FNV-1a of the bytes, as 16 hex digits: the content hash by which
/// compositions reference library components. Not cryptographic: it names
/// content, it does not authenticate it.
[[nodiscard]] std::string content_hash(std::span<const std::uint8_t> bytes);

}  // namespace tools
