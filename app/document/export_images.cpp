#include "export_images.hpp"

#include <algorithm>
#include <cctype>

#include "texture_images.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_blob.hpp"

namespace app {

ExportImages::ExportImages(const std::filesystem::path& model_path)
    : model_path_(model_path), folder_(model_path.parent_path() / (model_path.stem().string() + "-textures")) {}

std::string ExportImages::add(const std::string& name, std::vector<std::uint8_t> bytes) {
  auto [it, inserted] = path_of_hash_.try_emplace(tools::content_hash(bytes));
  if (inserted) {
    std::filesystem::path file = std::filesystem::path(name).filename();
    if (file.empty() || file == "." || file == "..") file = "texture.png";
    const std::string stem = file.stem().string(), ext = file.extension().string();
    for (int k = 2; !used_names_.insert(file.string()).second; ++k) file = stem + "-" + std::to_string(k) + ext;
    it->second = std::filesystem::absolute(folder_ / file).string();
    files_.emplace_back(it->second, std::move(bytes));
  }
  return it->second;
}

void ExportImages::take_textures_of(tools::PolygonMesh& mesh, const std::vector<tools::EmbeddedTexture>& embedded) {
  for (tools::Material& m : mesh.materials()) {
    if (m.texture_path.empty()) continue;
    try {
      // Only images the mesh carries ("*N"): a file name is never read (it
      // could name any file on this machine) and is left out.
      const auto n = tools::embedded_texture_index(m.texture_path);
      if (!n) throw std::runtime_error("not an embedded texture");
      const bool raw = !embedded.at(*n).compressed();  // then its name's extension is not what it becomes
      tools::EmbeddedTexture t = encoded_texture(embedded[*n]);
      std::string ext = t.format_hint.empty() ? std::string("png") : t.format_hint;
      ext.insert(0, 1, '.');  // (not "." + ...: GCC 12 warns falsely on that)
      std::string name;
      if (t.name.empty())
        name = m.name + ext;  // (a material name may hold dots: no extension to replace)
      else if (raw)
        name = std::filesystem::path(t.name).stem().string() + ext;
      else
        name = std::filesystem::path(t.name).extension().empty() ? t.name + ext : t.name;
      m.texture_path = add(name, std::move(t.bytes));
    } catch (const std::exception&) {
      m.texture_path.clear();  // nothing to refer to: the material's colour stays
    }
  }
}

void ExportImages::export_with(const tools::PolygonMesh& mesh) const {
  tools::export_mesh(mesh, model_path_);
  std::string ext = model_path_.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (files_.empty() || ext == ".stl" || ext == ".ply") return;
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw tools::FileError("cannot create " + folder_.string() + " for the texture images: " + ec.message());
  for (const auto& [path, bytes] : files_)
    tools::write_file_atomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

void export_with_textures(tools::PolygonMesh mesh, const std::vector<tools::EmbeddedTexture>& embedded,
                          const std::filesystem::path& path) {
  ExportImages images(path);
  images.take_textures_of(mesh, embedded);
  images.export_with(mesh);
}

}  // namespace app
