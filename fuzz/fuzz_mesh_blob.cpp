// The mesh-blob reader (library rows, meshes embedded in compositions): any
// bytes give a mesh or a MeshBlobError; a mesh it gives encodes and decodes
// back to the same bytes.
#include <cmath>
#include <span>

#include "fuzz_support.hpp"
#include "tools/mesh_blob.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tools::PolygonMesh mesh;
  try {
    mesh = tools::decode_mesh_blob(std::span(data, size));
  } catch (const tools::MeshBlobError&) {
    return 0;
  }
  for (const tools::Vec3& p : mesh.positions())
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fuzz::fail("non-finite position accepted");
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    for (auto v : mesh.face(f))
      if (v >= mesh.vertex_count()) fuzz::fail("corner index out of range accepted");
    if (mesh.face_material(f) >= std::max<std::size_t>(1, mesh.materials().size()))
      fuzz::fail("face material out of range accepted");
  }
  const auto again = tools::encode_mesh_blob(mesh);
  if (tools::encode_mesh_blob(tools::decode_mesh_blob(again)) != again) fuzz::fail("blob does not round-trip");
  return 0;
}
