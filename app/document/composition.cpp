#include "composition.hpp"

#include <algorithm>
#include <set>
#include <span>

#include "base64.hpp"
#include "texture_images.hpp"
#include "tools/atomic_file.hpp"
#include "tools/image_probe.hpp"
#include "tools/mesh_blob.hpp"

namespace app {

const Instance* Composition::find(InstanceId id) const {
  for (const Instance& i : state_.instances)
    if (i.id == id) return &i;
  return nullptr;
}

const Instance& Composition::instance(InstanceId id) const {
  if (const Instance* i = find(id)) return *i;
  throw CompositionError("the composition has no instance " + std::to_string(id));
}

std::vector<InstanceId> Composition::slaves_of(InstanceId master) const {
  std::vector<InstanceId> out;
  for (const Instance& i : state_.instances)
    if (i.master == master) out.push_back(i.id);
  return out;
}

std::vector<InstanceId> descendants_of(const CompositionState& state, InstanceId id) {
  std::vector<InstanceId> out{id};
  // Breadth first over the forest; check_forest keeps it free of cycles.
  for (std::size_t next = 0; next < out.size(); ++next)
    for (const Instance& i : state.instances)
      if (i.master == out[next]) out.push_back(i.id);
  out.erase(out.begin());
  return out;
}

tools::Transform carried_pose(const tools::Transform& master_from, const tools::Transform& master_to,
                              const tools::Transform& slave) {
  if (master_from.has_uniform_scale() && master_to.has_uniform_scale())
    return tools::compose(tools::compose(master_to, tools::inverse(master_from)), slave);
  tools::Transform t = slave;
  t.translation = master_to.apply_point(master_from.apply_inverse_point(slave.translation));
  t.rotation = glm::normalize(master_to.rotation * glm::conjugate(master_from.rotation) * slave.rotation);
  return t;
}

namespace {

// A document's meshes may name only the images the document carries ("*N"):
// a file name in a shared document could point anywhere on the reader's
// machine, and an image over the limits would take gigabytes to draw. Such
// materials are drawn in their colour.
void keep_only_embedded_textures(tools::PolygonMesh& mesh, const std::vector<tools::EmbeddedTexture>& textures) {
  std::vector<bool> usable(textures.size());
  for (std::size_t t = 0; t < textures.size(); ++t) {
    try {
      if (textures[t].compressed())
        (void)tools::probe_image(textures[t].bytes);
      usable[t] = textures[t].compressed() || (textures[t].width <= tools::ImageLimits{}.max_side &&
                                                textures[t].height <= tools::ImageLimits{}.max_side);
    } catch (const tools::ImageError&) {
      usable[t] = false;
    }
  }
  for (tools::Material& m : mesh.materials()) {
    const auto n = tools::embedded_texture_index(m.texture_path);
    if (!m.texture_path.empty() && (!n || *n >= usable.size() || !usable[*n])) m.texture_path.clear();
  }
}

// A component's key: its mesh blob's hash, and where it carries images,
// theirs too (a kit model in two colourways is one mesh with two textures).
// `hash` is tools::content_hash, or tools::legacy_content_hash to check files from before SHA-256.
std::string asset_key(std::span<const std::uint8_t> blob, const std::vector<tools::EmbeddedTexture>& textures,
                      std::string (*hash)(std::span<const std::uint8_t>) = tools::content_hash) {
  if (textures.empty()) return hash(blob);
  std::vector<std::uint8_t> keyed(blob.begin(), blob.end());
  for (const tools::EmbeddedTexture& t : textures) {
    const std::string h = hash(t.bytes);
    keyed.insert(keyed.end(), h.begin(), h.end());
  }
  return hash(keyed);
}

}  // namespace

ComponentAsset make_component_asset(std::string name, std::string label, std::optional<std::int64_t> library_id,
                                    tools::PolygonMesh mesh, const std::vector<tools::EmbeddedTexture>& model_textures) {
  ComponentAsset asset{"", std::move(name), std::move(label), library_id, nullptr, {}};
  std::map<std::string, std::string> renamed;  // the model's "*N" or a file -> the asset's "*N"
  for (tools::Material& m : mesh.materials()) {
    if (m.texture_path.empty()) continue;
    auto [it, inserted] = renamed.try_emplace(m.texture_path);
    if (!inserted) {
    } else if (const auto n = tools::embedded_texture_index(m.texture_path)) {
      if (*n >= model_textures.size())
        throw CompositionError("component '" + asset.name + "': material '" + m.name + "' names texture " +
                               m.texture_path + ", which its model does not have");
      it->second = tools::embedded_texture_path(asset.textures.size());
      asset.textures.push_back(encoded_texture(model_textures[*n]));
    } else {
      // A file name (a library entry from before the library kept images):
      // never read, since a file a document names could be any file on this
      // machine; the part is drawn in its colour.
      it->second.clear();
    }
    m.texture_path = it->second;
  }
  asset.mesh = std::make_shared<const tools::PolygonMesh>(std::move(mesh));
  return asset;
}

std::string Composition::add_asset(ComponentAsset asset) {
  if (!asset.mesh) throw CompositionError("component '" + asset.name + "' has no mesh");
  if (asset.hash.empty()) asset.hash = asset_key(tools::encode_mesh_blob(*asset.mesh), asset.textures);
  const std::string hash = asset.hash;
  assets_.try_emplace(hash, std::move(asset));
  return hash;
}

const ComponentAsset& Composition::asset(const std::string& hash) const {
  const auto it = assets_.find(hash);
  if (it == assets_.end()) throw CompositionError("the composition has no component with hash " + hash);
  return it->second;
}

tools::Vec3 Composition::world_centroid(InstanceId id) const {
  const Instance& i = instance(id);
  return i.transform.apply_point(asset(i.component).mesh->vertex_centroid());
}

std::vector<std::pair<InstanceId, InstanceId>> Composition::master_slave_pairs() const {
  std::vector<std::pair<InstanceId, InstanceId>> out;
  for (const Instance& i : state_.instances)
    if (i.master) out.emplace_back(*i.master, i.id);
  return out;
}

tools::PolygonMesh transformed(const tools::PolygonMesh& mesh, const tools::Transform& t) {
  tools::PolygonMesh out = mesh;
  for (tools::Vec3& p : out.positions()) p = t.apply_point(p);
  // Scales are positive (check_forest), so no transform mirrors and the face
  // winding stays outward.
  out.invalidate_normals();
  return out;
}

void check_forest(const CompositionState& state) {
  std::set<InstanceId> ids;
  for (const Instance& i : state.instances) {
    if (i.id == 0 || i.id >= state.next_id)
      throw CompositionError("instance id " + std::to_string(i.id) + " is outside the document's id range");
    if (!ids.insert(i.id).second) throw CompositionError("instance id " + std::to_string(i.id) + " is used twice");
    for (double s : {i.transform.scale.x, i.transform.scale.y, i.transform.scale.z})
      if (!(s > 0.0) || !std::isfinite(s))
        throw CompositionError("instance " + std::to_string(i.id) + " has a scale that is not a positive number");
    const tools::Vec3& t = i.transform.translation;
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
      throw CompositionError("instance " + std::to_string(i.id) + " has a translation that is not finite");
    // A rotation must be a unit quaternion: [2,0,0,0] would scale the part by
    // 4 and [0,0,0,0] make it vanish, silently.
    const tools::Quat& q = i.transform.rotation;
    const double length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(std::abs(length - 1.0) <= 1e-3))
      throw CompositionError("instance " + std::to_string(i.id) + " has a rotation that is not a unit quaternion (length " +
                             std::to_string(length) + ")");
  }
  // Every master first: the walks below may then follow any chain.
  for (const Instance& i : state.instances)
    if (i.master && !ids.count(*i.master))
      throw CompositionError("instance " + std::to_string(i.id) + " names a master " + std::to_string(*i.master) +
                             " that does not exist");
  for (const Instance& i : state.instances) {
    if (!i.master) continue;
    // Walk up: a chain longer than the instance count means a cycle.
    std::optional<InstanceId> at = i.master;
    for (std::size_t steps = 0; at; ++steps) {
      if (*at == i.id || steps > state.instances.size())
        throw CompositionError("instance " + std::to_string(i.id) + " would be its own master (a cycle)");
      const auto it = std::find_if(state.instances.begin(), state.instances.end(),
                                   [&](const Instance& x) { return x.id == *at; });
      at = it->master;
    }
  }
  if (state.active_master && !ids.count(*state.active_master))
    throw CompositionError("the active master " + std::to_string(*state.active_master) + " does not exist");
}

void Composition::replace_state(CompositionState state) {
  check_forest(state);
  for (const Instance& i : state.instances)
    if (!assets_.count(i.component))
      throw CompositionError("instance " + std::to_string(i.id) + " uses unknown component " + i.component);
  state_ = std::move(state);
}

// --- JSON ------------------------------------------------------------------

namespace {

nlohmann::json vec(const tools::Vec3& v) { return {v.x, v.y, v.z}; }

template <typename T>
T get(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw CompositionError(where + ": missing \"" + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw CompositionError(where + ": \"" + key + "\" has the wrong type");
  }
}

tools::Vec3 get_vec3(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto a = get<std::vector<double>>(j, key, where);
  if (a.size() != 3) throw CompositionError(where + ": \"" + key + "\" must have 3 numbers");
  return {a[0], a[1], a[2]};
}

}  // namespace

nlohmann::json composition_to_json(const Composition& doc) {
  nlohmann::json components = nlohmann::json::object();
  // Images by content hash: parts of one model share its texture, stored once.
  nlohmann::json textures = nlohmann::json::object();
  for (const auto& [hash, a] : doc.assets()) {
    const auto blob = tools::encode_mesh_blob(*a.mesh);
    nlohmann::json texture_keys = nlohmann::json::array();
    for (const tools::EmbeddedTexture& t : a.textures) {
      const std::string key = tools::content_hash(t.bytes);
      if (!textures.contains(key)) textures[key] = {{"name", t.name}, {"format", t.format_hint}, {"data", base64_encode(t.bytes)}};
      texture_keys.push_back(key);
    }
    components[hash] = {{"name", a.name},
                        {"label", a.label},
                        {"library_id", a.library_id ? nlohmann::json(*a.library_id) : nlohmann::json()},
                        {"mesh", base64_encode(blob)},
                        {"textures", texture_keys}};
  }
  nlohmann::json instances = nlohmann::json::array();
  for (const Instance& i : doc.instances()) {
    const auto& q = i.transform.rotation;
    instances.push_back({{"id", i.id},
                         {"component", i.component},
                         {"name", i.name},
                         {"translation", vec(i.transform.translation)},
                         {"rotation", {q.w, q.x, q.y, q.z}},
                         {"scale", vec(i.transform.scale)},
                         {"master", i.master ? nlohmann::json(*i.master) : nlohmann::json()},
                         {"texture", i.texture},
                         {"deformations", deformations_to_json(i.deformations)}});
  }
  const auto& s = doc.state();
  return {{"format", "archcollage-composition"},
          {"version", kCompositionFormatVersion},
          {"components", components},
          {"textures", textures},
          {"instances", instances},
          {"active_master", s.active_master ? nlohmann::json(*s.active_master) : nlohmann::json()},
          {"next_id", s.next_id}};
}

Composition composition_from_json(const nlohmann::json& j) {
  if (!j.is_object() || j.value("format", "") != "archcollage-composition")
    throw CompositionError("not an archcollage composition (no \"format\": \"archcollage-composition\")");
  const int version = get<int>(j, "version", "composition");
  if (version > kCompositionFormatVersion)
    throw CompositionError("composition format version " + std::to_string(version) +
                           " is newer than this build reads (" + std::to_string(kCompositionFormatVersion) + ")");
  Composition doc;
  const auto& components = j.at("components");
  if (!components.is_object()) throw CompositionError("\"components\" must be an object");
  // Files from before textures were carried have none.
  const nlohmann::json no_textures = nlohmann::json::object();
  const nlohmann::json& textures = j.contains("textures") ? j.at("textures") : no_textures;
  if (!textures.is_object()) throw CompositionError("\"textures\" must be an object");
  auto texture = [&](const std::string& key, const std::string& where) {
    if (!textures.contains(key)) throw CompositionError(where + ": texture " + key + " is not in the file");
    const nlohmann::json& t = textures.at(key);
    const std::string at = "texture " + key;
    tools::EmbeddedTexture out;
    out.name = get<std::string>(t, "name", at);
    out.format_hint = get<std::string>(t, "format", at);
    try {
      out.bytes = base64_decode(get<std::string>(t, "data", at));
    } catch (const std::invalid_argument& e) {
      throw CompositionError(at + ": data is not valid base64 (" + e.what() + ")");
    }
    if (!tools::matches_content_hash(out.bytes, key))
      throw CompositionError(at + ": data does not match its hash (the file is damaged)");
    return out;
  };
  std::map<std::string, std::string> rekeyed;  // the file's component keys -> SHA-256 keys
  for (const auto& [hash, c] : components.items()) {
    const std::string where = "component " + hash;
    std::vector<std::uint8_t> blob;
    try {
      blob = base64_decode(get<std::string>(c, "mesh", where));
    } catch (const std::invalid_argument& e) {
      throw CompositionError(where + ": mesh is not valid base64 (" + e.what() + ")");
    }
    ComponentAsset a;
    if (c.contains("textures"))
      for (const std::string& key : get<std::vector<std::string>>(c, "textures", where)) a.textures.push_back(texture(key, where));
    // Files saved before the key covered the images keyed textured parts by
    // their mesh alone; the images are checked against their own hashes.
    const auto hash_of = hash.size() == 16 ? tools::legacy_content_hash : tools::content_hash;
    if (asset_key(blob, a.textures, hash_of) != hash && hash_of(blob) != hash)
      throw CompositionError(where + ": mesh does not match its hash (the file is damaged)");
    // A file from before SHA-256 is keyed anew, so it is saved back with
    // cryptographic keys; its instances follow.
    a.hash = hash.size() == 16 ? asset_key(blob, a.textures) : hash;
    rekeyed[hash] = a.hash;
    a.name = get<std::string>(c, "name", where);
    a.label = get<std::string>(c, "label", where);
    if (c.contains("library_id") && !c["library_id"].is_null()) a.library_id = get<std::int64_t>(c, "library_id", where);
    try {
      tools::PolygonMesh mesh = tools::decode_mesh_blob(blob);
      keep_only_embedded_textures(mesh, a.textures);
      a.mesh = std::make_shared<const tools::PolygonMesh>(std::move(mesh));
    } catch (const tools::MeshBlobError& e) {
      throw CompositionError(where + ": " + e.what());
    }
    doc.add_asset(std::move(a));
  }
  CompositionState state;
  state.next_id = get<InstanceId>(j, "next_id", "composition");
  for (const auto& ji : j.at("instances")) {
    Instance i;
    i.id = get<InstanceId>(ji, "id", "instance");
    const std::string where = "instance " + std::to_string(i.id);
    i.component = get<std::string>(ji, "component", where);
    if (const auto it = rekeyed.find(i.component); it != rekeyed.end()) i.component = it->second;
    i.name = get<std::string>(ji, "name", where);
    i.transform.translation = get_vec3(ji, "translation", where);
    const auto q = get<std::vector<double>>(ji, "rotation", where);
    if (q.size() != 4) throw CompositionError(where + ": \"rotation\" must be a quaternion [w, x, y, z]");
    i.transform.rotation = tools::Quat(q[0], q[1], q[2], q[3]);
    i.transform.scale = get_vec3(ji, "scale", where);
    if (!ji.at("master").is_null()) i.master = get<InstanceId>(ji, "master", where);
    i.texture = get<std::string>(ji, "texture", where);
    if (ji.contains("deformations")) {
      try {
        i.deformations = deformations_from_json(ji.at("deformations"));
      } catch (const DeformationFormatError& e) {
        throw CompositionError(where + ": " + e.what());
      }
    }
    state.instances.push_back(std::move(i));
  }
  if (!j.at("active_master").is_null()) state.active_master = get<InstanceId>(j, "active_master", "composition");
  doc.replace_state(std::move(state));
  return doc;
}

void save_composition(const Composition& doc, const std::filesystem::path& path) {
  const std::string text = composition_to_json(doc).dump(1) + "\n";
  tools::write_file_atomically(path, text);
}

Composition load_composition(const std::filesystem::path& path) {
  const std::string text = tools::read_file(path);
  if (text.empty()) throw CompositionError(path.string() + ": the file is empty");
  // A composition nests a few levels; values nested deeper than this are
  // never built (a million nested arrays would overflow the stack when
  // copied), and the file is refused.
  constexpr int kMaxDepth = 64;
  bool too_deep = false;
  const nlohmann::json j = nlohmann::json::parse(
      text,
      [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxDepth) too_deep = true;
        return depth <= kMaxDepth;
      },
      false);
  if (too_deep)
    throw CompositionError(path.string() + ": values nest deeper than " + std::to_string(kMaxDepth) +
                           " levels, which no composition does (the file is damaged or not a composition)");
  if (j.is_discarded()) throw CompositionError(path.string() + ": not valid JSON (truncated or damaged?)");
  try {
    return composition_from_json(j);
  } catch (const CompositionError& e) {
    throw CompositionError(path.string() + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw CompositionError(path.string() + ": " + e.what());
  }
}

}  // namespace app
