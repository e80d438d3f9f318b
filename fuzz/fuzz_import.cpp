// Model import through the worker process: the first byte picks the format
// (the file's extension), the rest is the file. Whatever the reader does in
// the worker (crash, hang, run out of memory), the caller gets a model or
// one MeshIoError naming the file; a model it gets is sound.
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>

#include <cmath>
#include <iterator>

#include "fuzz_support.hpp"
#include "tools/isolated_import.hpp"

namespace {
constexpr const char* kExtensions[] = {".obj", ".gltf", ".glb", ".dae", ".ply", ".stl", ".fbx", ".3ds", ".off"};
}

// The worker is a fork of this process. A reader that crashes there is the
// worker's to report (the parent turns its death into a MeshIoError, which
// is what is tested), so the child must not write libFuzzer's crash report
// of the parent's input as if the target had crashed.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pthread_atfork(nullptr, nullptr, [] { __sanitizer_set_death_callback(nullptr); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const char* extension = kExtensions[data[0] % std::size(kExtensions)];
  const auto path = fuzz::write_input(data + 1, size - 1, std::string("model") + extension);
  tools::IsolationLimits limits;
  limits.time = std::chrono::seconds(10);
  tools::ImportedModel model;
  try {
    model = tools::import_mesh_isolated(path, {}, limits);
  } catch (const tools::MeshIoError& e) {
    if (e.path() != path) fuzz::fail(std::string("error names another file: ") + e.what());
    return 0;
  }
  if (model.mesh.face_count() == 0) fuzz::fail("a model without faces");
  for (const tools::Vec3& p : model.mesh.positions())
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fuzz::fail("non-finite position");
  for (tools::PolygonMesh::Index f = 0; f < model.mesh.face_count(); ++f)
    for (auto v : model.mesh.face(f))
      if (v >= model.mesh.vertex_count()) fuzz::fail("corner index out of range");
  return 0;
}
