#include "gui_composer.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>

#include "add_placement.hpp"
#include "composition_geometry.hpp"
#include "gui_thumbnail.hpp"
#include "palette_filter.hpp"
#include "model_source.hpp"
#include "render_bridge.hpp"
#include "tools/mesh_io.hpp"
#include "tools/ray_cast.hpp"

namespace app {

namespace {

glm::vec3 to_glm(const tools::Vec3& v) { return glm::vec3(v); }
tools::Vec3 to_tools(const glm::vec3& v) { return tools::Vec3(v); }

constexpr float kPaletteWidth = 270.0f;
constexpr int kThumbnailWidth = 80, kThumbnailHeight = 60;
constexpr int kPreviewWidth = 240, kPreviewHeight = 180;  // the source model below the palette
constexpr float kInspectorWidth = 280.0f;

constexpr glm::vec4 kCentroidLine{0.15f, 0.35f, 0.95f, 1.0f};
constexpr glm::vec4 kMasterFace{1.0f, 0.55f, 0.0f, 1.0f};
constexpr glm::vec4 kSlaveFace{0.1f, 0.85f, 0.2f, 1.0f};
constexpr glm::vec4 kMasterWire{1.0f, 0.5f, 0.0f, 1.0f};
constexpr glm::vec4 kSelectedWire{0.1f, 0.45f, 1.0f, 1.0f};

}  // namespace

// What an instance needs for drawing, picking and snapping. Rebuilt only when
// the mesh changes (component or deformations) or its colour does.
struct Composer::Geometry {
  std::string component;                 // what the mesh was built from:
  nlohmann::json deformations;           //   the component and its deformations
  std::string colour_key;   // paint name or "" for the source colours
  std::unique_ptr<tools::PolygonMesh> local;  // stable address: the snap component points at it
  tools::SnapComponent snap;
  std::vector<std::unique_ptr<engine::GpuMesh>> gpu;
  std::vector<const engine::Texture*> gpu_texture;  // per GPU mesh: its material's texture, or null
  std::string error;  // a deformation that no longer applies
};

Composer::Composer(engine::Context& context, engine::Window& window, ComponentLibrary library)
    : context_(context), window_(window), library_(std::move(library)) {
  doc_ = std::make_unique<Composition>();
  undo_ = std::make_unique<UndoStack>(*doc_);
  library_changed();
  scene_.lines_on_top = true;
  scene_.line_width = 2.0f;
  scene_.point_size = 10.0f;
}

Composer::~Composer() { vkDeviceWaitIdle(context_.device()); }

void Composer::library_changed(std::optional<std::int64_t> model_id) {
  for (const std::string& label : component_labels()) palette_[label] = library_.list(label);
  if (!model_id) return;
  for (const ComponentSummary& c : library_.list())
    if (c.model_id == *model_id) {
      previewed_ = c.id;
      break;
    }
}

SegmentPanel& Composer::segment_panel() {
  if (!segment_) segment_ = std::make_unique<SegmentPanel>(context_, library_, start_folder());
  segment_open_ = true;
  return *segment_;
}

// Panel buttons run while the frame's commands are being recorded, so a GPU
// mesh that an edit replaces may already be bound: it is kept until the next
// frame begins and the device is idle.
void Composer::retire(std::unique_ptr<engine::GpuMesh> mesh) {
  if (mesh) retired_.push_back(std::move(mesh));
}

void Composer::retire(Geometry& g) {
  for (auto& mesh : g.gpu) retire(std::move(mesh));
  g.gpu_texture.clear();
  g.gpu.clear();
}

void Composer::drop_deform() {
  if (deform_) retire(std::move(deform_->preview));
  deform_.reset();
}

void Composer::release_retired() {
  if (retired_.empty()) return;
  vkDeviceWaitIdle(context_.device());
  retired_.clear();
}

void Composer::report(const std::string& message, bool error) {
  status_ = message;
  status_error_ = error;
  if (error) std::cerr << "archcollage gui: " << message << "\n";
}

void Composer::apply(const Command& command) {
  undo_->apply(command);
  report(command.name);
}

// --- documents --------------------------------------------------------------

void Composer::replace_document(std::unique_ptr<Composition> doc, std::optional<std::filesystem::path> path) {
  drag_.reset();
  drop_deform();
  selected_.reset();
  for (auto& [id, g] : geometry_) retire(*g);
  geometry_.clear();
  undo_.reset();
  doc_ = std::move(doc);
  undo_ = std::make_unique<UndoStack>(*doc_);
  undo_->mark_saved();
  autosave_.saved(undo_->revision());
  path_ = std::move(path);
  framed_once_ = false;
}

void Composer::recover() {
  if (recoverable_.empty()) throw std::runtime_error("there is no unsaved work to recover");
  const RecoverableWork work = recoverable_.front();
  replace_document(std::make_unique<Composition>(load_recovered(work)), work.document);
  undo_->mark_unsaved();  // recovered work is not in any file yet
  // Safe in this session's own recovery file before the old one goes.
  if (const auto failed = autosave_.flush(*doc_, path_)) report(*failed, true);
  for (const RecoverableWork& w : recoverable_) discard_recoverable(w);
  recoverable_.clear();
  report("Recovered unsaved work (" + std::to_string(doc_->instances().size()) + " parts): save it to keep it");
}

void Composer::decline_recovery() {
  for (const RecoverableWork& w : recoverable_) discard_recoverable(w);
  recoverable_.clear();
}

void Composer::new_document() {
  replace_document(std::make_unique<Composition>(), std::nullopt);
  report("New composition");
}

void Composer::open(const std::filesystem::path& path) { open(load_composition(path), path); }

void Composer::open(Composition doc, const std::filesystem::path& path) {
  replace_document(std::make_unique<Composition>(std::move(doc)), path);
  report("Opened " + path.string());
  if (const auto notes = unknown_paint_notes(*doc_); !notes.empty())
    report(notes[0] + (notes.size() > 1 ? " (and " + std::to_string(notes.size() - 1) + " more)" : std::string()), true);
}

void Composer::save(const std::filesystem::path& path) {
  save_composition(*doc_, path);
  undo_->mark_saved();
  autosave_.saved(undo_->revision());
  path_ = path;
  report("Saved " + path.string());
}

void Composer::export_model(const std::filesystem::path& path) {
  export_composition(*doc_, path);
  report("Exported " + path.string());
}

// --- editing -----------------------------------------------------------------

tools::Aabb Composer::world_box(InstanceId id) {
  const tools::Aabb local = geometry(id).local->bounding_box();
  const tools::Transform& t = doc_->instance(id).transform;
  tools::Aabb box;
  if (local.empty()) return box;
  for (int c = 0; c < 8; ++c)
    box.extend(t.apply_point({c & 1 ? local.max.x : local.min.x, c & 2 ? local.max.y : local.min.y,
                              c & 4 ? local.max.z : local.min.z}));
  return box;
}

InstanceId Composer::add_component(std::int64_t component_id) {
  const ComponentSummary summary = library_.summary(component_id);
  ComponentAsset asset = make_component_asset(summary.name, summary.label, component_id, library_.mesh(component_id),
                                              library_.textures(summary.model_id));
  const std::shared_ptr<const tools::PolygonMesh> mesh = asset.mesh;
  const std::string hash = doc_->add_asset(std::move(asset));
  // Held a little off the face it lands on, so it reads as not yet attached.
  const tools::Transform placement =
      place_added_part(*doc_, &library_, component_id, summary.label, *mesh, 0.05).transform;
  const InstanceId id = doc_->state().next_id;
  apply(add_instance(hash, summary.name, placement));
  selected_ = id;
  framed_once_ = false;  // show the new part too
  return id;
}

void Composer::select(std::optional<InstanceId> id) {
  if (id) (void)doc_->instance(*id);
  selected_ = id;
}

void Composer::make_master(InstanceId id) { apply(app::make_master(id)); }

void Composer::swap_with_master(InstanceId id) {
  if (!doc_->instance(id).master) throw CompositionError("instance " + std::to_string(id) + " has no master");
  apply(swap_roles(id));
}

void Composer::snap_to_master(InstanceId id) {
  const Instance& slave = doc_->instance(id);
  if (!slave.master) throw CompositionError("instance " + std::to_string(id) + " has no master to snap onto");
  const tools::SnapResult r = snap_instances(*doc_, *slave.master, id, snap_options_);
  Command c = move_with_slaves(id, r.slave_transform);
  c.name = "Snap " + slave.name + " onto " + doc_->instance(*slave.master).name;
  apply(c);
}

void Composer::turn(InstanceId id, double degrees) {
  Command c = move_with_slaves(id, turned_in_place(*doc_, id, tools::Vec3(0, 1, 0), degrees));
  c.name = "Turn " + doc_->instance(id).name;
  apply(c);
}

void Composer::scale(InstanceId id, double factor) {
  Command c = move_with_slaves(id, scaled_in_place(*doc_, id, factor));
  c.name = "Scale " + doc_->instance(id).name;
  apply(c);
}

void Composer::remove(InstanceId id) {
  apply(remove_instance(id));
  if (selected_ == id) selected_.reset();
}

void Composer::undo() {
  if (!undo_->can_undo()) return;
  const std::string name = *undo_->undo_name();
  drag_.reset();
  drop_deform();
  undo_->undo();
  if (selected_ && !doc_->find(*selected_)) selected_.reset();
  report("Undid " + name);
}

void Composer::redo() {
  if (!undo_->can_redo()) return;
  const std::string name = *undo_->redo_name();
  drag_.reset();
  drop_deform();
  undo_->redo();
  if (selected_ && !doc_->find(*selected_)) selected_.reset();
  report("Redid " + name);
}

void Composer::paint(InstanceId id, const std::string& paint_name) {
  if (!paint_name.empty() && !find_paint(paint_name)) throw CompositionError("no paint named '" + paint_name + "'");
  apply(set_texture(id, paint_name));
}

// --- dragging -----------------------------------------------------------------

void Composer::begin_drag() {
  if (!selected_) throw CompositionError("nothing is selected to drag");
  const Instance& i = doc_->instance(*selected_);
  drag_ = Drag{i.id, i.transform, i.transform, std::nullopt};
  drag_->followers = descendants_of(doc_->state(), i.id);
}

tools::Transform Composer::shown_pose(const Instance& inst) const {
  if (!drag_) return inst.transform;
  const tools::Transform& dragged = drag_->snap ? drag_->snap->snap.slave_transform : drag_->tentative;
  if (drag_->id == inst.id) return dragged;
  if (std::find(drag_->followers.begin(), drag_->followers.end(), inst.id) != drag_->followers.end())
    return carried_pose(drag_->start, dragged, inst.transform);
  return inst.transform;
}

void Composer::drag_to(const tools::Vec3& offset) {
  if (!drag_) begin_drag();
  drag_->tentative = drag_->start;
  drag_->tentative.translation += offset;
  drag_->snap.reset();
  const Instance& i = doc_->instance(drag_->id);
  if (!i.master) return;
  Geometry& master = geometry(*i.master);
  Geometry& slave = geometry(i.id);
  if (!master.error.empty() || !slave.error.empty()) return;
  master.snap.transform = doc_->instance(*i.master).transform;
  slave.snap.transform = drag_->tentative;
  drag_->snap = tools::snap_while_dragging(master.snap, slave.snap, drag_->tentative, snap_options_);

}

void Composer::end_drag() {
  if (!drag_) return;
  const Drag d = std::move(*drag_);
  drag_.reset();
  const tools::Transform final_pose = d.snap ? d.snap->snap.slave_transform : d.tentative;
  if (final_pose == d.start) return;
  Command c = move_with_slaves(d.id, final_pose);
  const Instance& i = doc_->instance(d.id);
  c.name = d.snap ? "Snap " + i.name + " onto " + doc_->instance(*i.master).name : "Move " + i.name;
  apply(c);
}

// --- deformation ----------------------------------------------------------------

void Composer::begin_deform(InstanceId id, tools::PolygonMesh::Index face) {
  Geometry& g = geometry(id);
  if (!g.error.empty()) throw CompositionError(g.error);
  if (face >= g.local->face_count())
    throw CompositionError("instance " + std::to_string(id) + " has no face " + std::to_string(face));
  Deform d;
  d.id = id;
  d.base = *g.local;
  d.deformation = tools::make_bezier_deformation(d.base, face);
  d.prepared = std::make_unique<tools::PreparedBezierDeformation>(d.base, d.deformation);
  d.normal = d.base.face_normal(face);
  d.scale = std::max(1e-6, d.base.bounding_box().diagonal() / 400.0);
  if (deform_) end_deform();
  deform_ = std::move(d);
  tool_ = ComposerTool::deform;
  mode_ = ComposerMode::normal;
  selected_ = id;
}

void Composer::deform_to(double height) {
  if (!deform_) throw CompositionError("no face is being deformed");
  deform_->height = height;
  update_deform_preview();
}

void Composer::update_deform_preview() {
  Deform& d = *deform_;
  d.deformation.offsets = {};
  for (std::size_t k = 0; k < 4; ++k)
    if (d.picked[k]) {
      const auto [i, j] = tools::kCentralControlPoints[k];
      d.deformation.offsets[i][j] = d.normal * d.height;
    }
  const tools::DeformResult r = d.prepared->apply(d.deformation.offsets);
  retire(std::move(d.preview));
  // Shown as the part is drawn: in its paint, else in its material colours.
  if (const Paint* paint = shown_paint(doc_->instance(d.id))) {
    d.preview = std::make_unique<engine::GpuMesh>(context_, to_mesh_data(painted_mesh(r.mesh, *paint)));
    d.preview_texture = &paint_texture(*paint);
  } else {
    d.preview = std::make_unique<engine::GpuMesh>(context_, to_mesh_data(r.mesh));
    d.preview_texture = nullptr;
  }
}

void Composer::commit_deform() {
  if (!deform_) return;
  Deform& d = *deform_;
  nlohmann::json list = doc_->instance(d.id).deformations;
  if (d.committed_index && *d.committed_index < list.size())
    list[*d.committed_index] = deformation_to_json(d.deformation);
  else {
    d.committed_index = list.size();
    list.push_back(deformation_to_json(d.deformation));
  }
  Command c = set_deformations(d.id, list);
  c.name = "Deform a face of " + doc_->instance(d.id).name;
  apply(c);
}

void Composer::end_deform() {
  drop_deform();
}

void Composer::set_deform_resolution(int n) {
  if (!deform_) return;
  n = std::clamp(n, 1, 64);
  deform_->deformation.resolution_u = deform_->deformation.resolution_v = n;
  deform_->prepared = std::make_unique<tools::PreparedBezierDeformation>(deform_->base, deform_->deformation);
  update_deform_preview();
}

// --- geometry cache and scene -------------------------------------------------------

const Paint* Composer::shown_paint(const Instance& inst) const {
  if (const Paint* own = find_paint(inst.texture)) return own;
  return mode_ == ComposerMode::texture ? &paints().front() : nullptr;
}

Composer::Geometry& Composer::geometry(InstanceId id) {
  const Instance& inst = doc_->instance(id);
  const Paint* shown = shown_paint(inst);
  const std::string colour_key = shown ? shown->name : std::string();

  auto& slot = geometry_[id];
  if (!slot) slot = std::make_unique<Geometry>();
  Geometry& g = *slot;
  if (!g.local || g.component != inst.component || g.deformations != inst.deformations) {
    retire(g);
    g.error.clear();
    try {
      g.local = std::make_unique<tools::PolygonMesh>(instance_local_mesh(*doc_, id));
    } catch (const std::exception& e) {
      g.error = inst.name + ": " + e.what();
      g.local = std::make_unique<tools::PolygonMesh>(doc_->mesh_of(id));
    }
    try {
      g.snap = tools::make_snap_component(*g.local, inst.transform);
    } catch (const std::exception& e) {
      g.snap = {};
      if (g.error.empty()) g.error = inst.name + ": " + e.what();
    }
    g.component = inst.component;
    g.deformations = inst.deformations;
    g.colour_key = "\x01";  // force the GPU upload
  }
  if (g.colour_key != colour_key) {
    retire(g);
    const Paint* paint = shown;
    if (g.local->face_count() > 0) {
      if (paint) {
        g.gpu.push_back(std::make_unique<engine::GpuMesh>(context_, to_mesh_data(painted_mesh(*g.local, *paint))));
        g.gpu_texture.push_back(&paint_texture(*paint));
      } else {
        // Source colours: each material as the model had it, with its texture.
        const ComponentAsset& asset = doc_->asset(inst.component);
        for (const MaterialBatch& b : to_material_batches(*g.local)) {
          g.gpu.push_back(std::make_unique<engine::GpuMesh>(context_, b.data));
          const std::string& path = g.local->materials()[b.material].texture_path;
          g.gpu_texture.push_back(g.local->has_uvs() && !path.empty() ? source_texture(asset, path) : nullptr);
        }
      }
    }
    g.colour_key = colour_key;
  }
  return g;
}

// A file, or ("*N") one of the textures the component carries (from its
// source model, kept in the library and in the composition file); the parts
// of one model share one GPU texture (texture_key).
const engine::Texture* Composer::source_texture(const ComponentAsset& asset, const std::string& path) {
  const std::string key = texture_key(path, asset.textures);
  auto it = source_textures_.find(key);
  if (it == source_textures_.end()) {
    std::unique_ptr<engine::Texture> texture;
    try {
      const engine::RgbaImage image = load_material_texture(path, asset.textures);
      texture = std::make_unique<engine::Texture>(context_, image.width, image.height, image.pixels);
    } catch (const std::exception& e) {
      report("texture not shown: " + std::string(e.what()), true);  // the part keeps its material's colour
    }
    it = source_textures_.emplace(key, std::move(texture)).first;
  }
  return it->second.get();
}

const engine::Texture& Composer::paint_texture(const Paint& paint) {
  std::unique_ptr<engine::Texture>& texture = paint_textures_[paint.name];
  if (!texture) {
    const content::PaintImage& image = paint_image(paint);
    texture = std::make_unique<engine::Texture>(context_, image.width, image.height, image.rgba,
                                                engine::TextureOptions{.mipmaps = true});
  }
  return *texture;
}

// A corner of the image at about a metre a copy, enough to tell brick from stone.
const ThumbnailCells& Composer::paint_swatch(const Paint& paint) {
  auto [it, inserted] = paint_swatches_.try_emplace(paint.name);
  if (inserted) {
    const content::PaintImage& image = paint_image(paint);
    const std::uint32_t side = std::min(image.width, image.height) / 2;
    engine::RgbaImage corner{side, side, std::vector<std::uint8_t>(std::size_t(side) * side * 4)};
    for (std::uint32_t y = 0; y < side; ++y)
      std::copy_n(&image.rgba[std::size_t(y) * image.width * 4], side * 4, &corner.pixels[std::size_t(y) * side * 4]);
    it->second = make_thumbnail_cells(corner, 20, 20, 2);
  }
  return it->second;
}

void Composer::drop_stale_geometry() {
  bool stale = false;
  for (const auto& [id, g] : geometry_)
    if (!doc_->find(id)) stale = true;
  if (!stale) return;
  for (auto& [id, g] : geometry_)
    if (!doc_->find(id)) retire(*g);
  std::erase_if(geometry_, [&](const auto& entry) { return !doc_->find(entry.first); });
}

void Composer::update_scene() {
  if (const auto failed = autosave_.tick(*doc_, undo_->revision(), path_)) report(*failed, true);
  (void)collect_collage();
  release_retired();
  drop_stale_geometry();
  scene_.items.clear();
  scene_.lines.clear();
  scene_.points.clear();
  tools::Aabb all;
  const auto& state = doc_->state();
  for (const Instance& inst : doc_->instances()) {
    Geometry& g = geometry(inst.id);
    const tools::Transform pose = shown_pose(inst);
    const glm::mat4 model(pose.matrix());
    const bool master = state.active_master == inst.id;
    const bool picked = selected_ == inst.id;
    auto draw = [&](const engine::GpuMesh* mesh, const engine::Texture* texture) {
      engine::DrawItem item;
      item.mesh = mesh;
      item.texture = texture;
      item.model = model;
      item.colour = glm::vec4(1.0f);  // no tint: it would falsify the paints of texture mode
      item.wireframe = master || picked;
      item.element = std::uint32_t(inst.id);  // one part, one element of the collage styles
      item.wireframe_colour = picked ? kSelectedWire : kMasterWire;
      scene_.items.push_back(item);
    };
    if (deform_ && deform_->id == inst.id && deform_->preview)
      draw(deform_->preview.get(), deform_->preview_texture);
    else
      for (std::size_t k = 0; k < g.gpu.size(); ++k) draw(g.gpu[k].get(), g.gpu_texture[k]);
    const tools::Aabb local = g.local->bounding_box();
    if (!local.empty())
      for (int c = 0; c < 8; ++c)
        all.extend(pose.apply_point({c & 1 ? local.max.x : local.min.x, c & 2 ? local.max.y : local.min.y,
                                     c & 4 ? local.max.z : local.min.z}));
  }
  // Centroid lines between each master and slave (paper Figure 8).
  for (const auto& [m, s] : doc_->master_slave_pairs()) {
    auto centroid = [&](InstanceId id) {
      return to_glm(shown_pose(doc_->instance(id)).apply_point(doc_->mesh_of(id).vertex_centroid()));
    };
    scene_.lines.push_back({centroid(m), kCentroidLine});
    scene_.lines.push_back({centroid(s), kCentroidLine});
  }
  // The attachable faces while a drag would snap.
  if (drag_ && drag_->snap) {
    auto outline = [&](const std::vector<std::vector<tools::Vec3>>& loops, glm::vec4 colour) {
      for (const auto& loop : loops)
        for (std::size_t k = 0; k < loop.size(); ++k) {
          scene_.lines.push_back({to_glm(loop[k]), colour});
          scene_.lines.push_back({to_glm(loop[(k + 1) % loop.size()]), colour});
        }
    };
    outline(drag_->snap->master_outline, kMasterFace);
    outline(drag_->snap->slave_outline, kSlaveFace);
  }
  // The control net of the face being deformed (paper Figure 11).
  if (deform_) {
    const tools::Transform& t = doc_->instance(deform_->id).transform;
    const tools::BezierPatch& p = deform_->prepared->initial_patch();
    auto at = [&](int i, int j) { return to_glm(t.apply_point(p.control[i][j] + deform_->deformation.offsets[i][j])); };
    const glm::vec4 net{0.2f, 0.2f, 0.2f, 1.0f};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i < 3) scene_.lines.push_back({at(i, j), net}), scene_.lines.push_back({at(i + 1, j), net});
        if (j < 3) scene_.lines.push_back({at(i, j), net}), scene_.lines.push_back({at(i, j + 1), net});
        bool central = false, picked = false;
        for (std::size_t k = 0; k < 4; ++k)
          if (tools::kCentralControlPoints[k] == tools::ControlIndex{i, j}) central = true, picked = deform_->picked[k];
        scene_.points.push_back(
            {at(i, j), central ? (picked ? glm::vec4(1, 0.1f, 0.1f, 1) : glm::vec4(1, 0.9f, 0.1f, 1)) : net});
      }
  }
  // The collage's target as a ghost: its polygons' edges (a large target, its box).
  if (const tools::PolygonMesh* ghost = collage_ ? collage_->ghost() : nullptr) {
    const glm::vec4 colour{1.0f, 0.55f, 0.1f, 1.0f};
    if (ghost->face_count() <= 5000) {
      for (tools::PolygonMesh::Index f = 0; f < ghost->face_count(); ++f) {
        const auto corners = ghost->face(f);
        for (std::size_t k = 0; k < corners.size(); ++k) {
          scene_.lines.push_back({to_glm(ghost->position(corners[k])), colour});
          scene_.lines.push_back({to_glm(ghost->position(corners[(k + 1) % corners.size()])), colour});
        }
      }
    } else {
      const tools::Aabb b = ghost->bounding_box();
      auto corner = [&](int c) {
        return to_glm(tools::Vec3{c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z});
      };
      for (int c = 0; c < 8; ++c)
        for (int bit : {1, 2, 4})
          if (!(c & bit)) scene_.lines.push_back({corner(c), colour}), scene_.lines.push_back({corner(c | bit), colour});
    }
    all.extend(ghost->bounding_box());
  }
  const double size = std::max(all.size().x, all.size().z);
  scene_.grid.spacing = size > 0 ? static_cast<float>(std::pow(10.0, std::floor(std::log10(size / 2.0)))) : 1.0f;
  if (!framed_once_ && !all.empty()) {
    frame_all();
    framed_once_ = true;
  }
}

// The panels cover the window's sides: frame into the part between them.
void Composer::frame_all() { frame(scene_.bounds()); }

void Composer::frame_instance(InstanceId id) {
  const tools::Aabb box = world_box(id);
  engine::Bounds b;
  if (!box.empty()) b.extend(to_glm(box.min)), b.extend(to_glm(box.max));
  frame(b);
}

void Composer::frame(const engine::Bounds& b) {
  const glm::vec2 size = viewport();
  if (!b.valid() || size.y < 1.0f) return;
  const float left = std::min(kPaletteWidth, size.x / 3), right = std::min(kInspectorWidth, size.x / 3);
  const float free = std::max(1.0f, size.x - left - right);
  window_.camera().frame(b, free / size.y);
  window_.camera().pan({(left - right) * 0.5f, 0.0f}, size);
}

glm::vec2 Composer::viewport() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_.glfw_window(), &w, &h);
  return {float(w), float(h)};
}

std::optional<std::pair<InstanceId, tools::RayHit>> Composer::pick(glm::vec2 cursor) {
  const engine::Ray ray = window_.camera().ray_from_pixel(cursor, viewport());
  std::optional<std::pair<InstanceId, tools::RayHit>> best;
  for (const Instance& inst : doc_->instances()) {
    Geometry& g = geometry(inst.id);
    if (g.snap.bvh.empty()) continue;
    // Cast in the component's frame; t stays comparable since the direction is not renormalised.
    const tools::Vec3 o = inst.transform.apply_inverse_point(to_tools(ray.origin));
    const tools::Vec3 d = inst.transform.apply_inverse_vector(to_tools(ray.direction));
    if (auto hit = g.snap.bvh.cast(o, d))
      if (!best || hit->t < best->second.t) best = std::make_pair(inst.id, *hit);
  }
  return best;
}

// --- mouse and keys -------------------------------------------------------------------

void Composer::mouse_button(engine::MouseButton button, bool pressed, glm::vec2 cursor, int mods) {
  cursor_ = cursor;
  if (button != engine::MouseButton::Left) return;
  if (!pressed) {
    try {
      if (drag_) end_drag();
      if (deform_ && deform_->dragging) {
        deform_->dragging = false;
        commit_deform();
      }
    } catch (const std::exception& e) {
      report(e.what(), true);
    }
    return;
  }
  if (ImGui::GetIO().WantCaptureMouse) return;
  try {
    // In deform mode a central control point near the cursor takes the click.
    if (deform_ && tool_ == ComposerTool::deform && mode_ == ComposerMode::normal) {
      const tools::Transform& t = doc_->instance(deform_->id).transform;
      const tools::BezierPatch& p = deform_->prepared->initial_patch();
      for (std::size_t k = 0; k < 4; ++k) {
        const auto [i, j] = tools::kCentralControlPoints[k];
        const glm::vec3 s =
            window_.camera().project(to_glm(t.apply_point(p.control[i][j] + deform_->deformation.offsets[i][j])),
                                     viewport());
        if (glm::length(glm::vec2(s) - cursor) < 12.0f) {
          if (mods & GLFW_MOD_CONTROL) {
            deform_->picked[k] = !deform_->picked[k];
          } else {
            if (!deform_->picked[k]) deform_->picked = {false, false, false, false};
            deform_->picked[k] = true;
            deform_->dragging = true;
            deform_->drag_start_y = cursor.y;
            deform_->drag_start_height = deform_->height;
          }
          return;
        }
      }
    }
    const auto hit = pick(cursor);
    if (mode_ == ComposerMode::texture) {
      if (hit) paint(hit->first, current_paint_);
      return;
    }
    if (tool_ == ComposerTool::deform) {
      if (hit) begin_deform(hit->first, hit->second.face);
      return;
    }
    selected_ = hit ? std::optional(hit->first) : std::nullopt;
    if (!hit) return;
    begin_drag();
    drag_->by_mouse = true;
    drag_->vertical = (mods & GLFW_MOD_SHIFT) != 0;
    const Instance& inst = doc_->instance(hit->first);
    drag_->grab_point = inst.transform.apply_point(hit->second.point);
    if (drag_->vertical) {
      // A vertical plane facing the camera: moves up and down (and sideways).
      tools::Vec3 f = to_tools(window_.camera().forward());
      f.y = 0.0;
      drag_->plane_normal = glm::length(f) > 1e-9 ? glm::normalize(f) : tools::Vec3(0, 0, 1);
    } else {
      drag_->plane_normal = {0.0, 1.0, 0.0};
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

void Composer::mouse_moved(glm::vec2 cursor) {
  if (cursor == cursor_) return;
  cursor_ = cursor;
  try {
    if (drag_ && drag_->by_mouse) {
      const engine::Ray ray = window_.camera().ray_from_pixel(cursor, viewport());
      const tools::Vec3 o = to_tools(ray.origin), d = to_tools(ray.direction);
      const double denom = glm::dot(d, drag_->plane_normal);
      if (std::abs(denom) < 1e-9) return;
      const double t = glm::dot(drag_->grab_point - o, drag_->plane_normal) / denom;
      if (t <= 0.0) return;
      tools::Vec3 offset = o + t * d - drag_->grab_point;
      if (drag_->vertical) offset = {0.0, offset.y, 0.0};
      drag_to(offset);
    } else if (deform_ && deform_->dragging) {
      deform_to(deform_->drag_start_height + double(deform_->drag_start_y - cursor.y) * deform_->scale);
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

void Composer::key(int key, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
  try {
    if (ctrl && key == GLFW_KEY_Z && shift) redo();
    else if (ctrl && key == GLFW_KEY_Z) undo();
    else if (ctrl && key == GLFW_KEY_Y) redo();
    else if (ctrl && key == GLFW_KEY_S) {
      if (path_) save(*path_);
      else ask_for_path("save");
    } else if (key == GLFW_KEY_DELETE && selected_) remove(*selected_);
    // The selected part's buttons, on keys: R turns it a quarter (Shift: the
    // other way), + and - size it, S snaps it onto its master, M makes it the master.
    else if (selected_ && !ctrl && key == GLFW_KEY_R) turn(*selected_, shift ? -90.0 : 90.0);
    else if (selected_ && !ctrl && (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD)) scale(*selected_, 1.1);
    else if (selected_ && !ctrl && (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT)) scale(*selected_, 1.0 / 1.1);
    else if (selected_ && !ctrl && key == GLFW_KEY_S) snap_to_master(*selected_);
    else if (selected_ && !ctrl && key == GLFW_KEY_M) make_master(*selected_);
    else if (key == GLFW_KEY_ESCAPE) {
      if (drag_) drag_.reset();
      else if (deform_) end_deform();
      else selected_.reset();
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

// --- the file panel -----------------------------------------------------------------------

std::filesystem::path Composer::start_folder() const {
  // Where the document is, else where a file panel was last, else here.
  return path_ ? path_->parent_path() : last_folder_.value_or(std::filesystem::current_path());
}

void Composer::ask_for_path(const std::string& purpose) {
  if (purpose != "open" && purpose != "save" && purpose != "export")
    throw std::invalid_argument("no file panel for '" + purpose + "' (open, save or export)");
  path_purpose_ = purpose;
  ask_path_ = true;
  status_error_ = false;
  const std::filesystem::path folder = start_folder();
  std::string name;
  if (purpose == "save") name = path_ ? path_->filename().string() : "untitled.archcollage";
  if (purpose == "export") name = (path_ ? path_->stem().string() : std::string("untitled")) + ".glb";
  file_browser_.show(folder, name,
                     purpose == "export" ? std::vector<std::string>{".glb", ".obj"} : std::vector<std::string>{".archcollage"});
}

void Composer::confirm_path() {
  try {
    const std::filesystem::path p = file_browser_.chosen();
    if (p.empty()) throw std::runtime_error("no file named: pick one in the list or type its name");
    if (path_purpose_ == "open") open(p);
    else if (path_purpose_ == "export") export_model(p);
    else save(p);
    close_path_popup_ = true;
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

// --- unsaved changes --------------------------------------------------------------------

void Composer::request(Pending what) {
  pending_ = what;
  if (what == Pending::none) return;
  if (undo_->modified()) ask_discard_ = true;
  else run_pending();
}

void Composer::run_pending() {
  const Pending what = pending_;
  pending_ = Pending::none;
  if (what == Pending::new_document) new_document();
  if (what == Pending::open) {
    ask_for_path("open");
  }
  if (what == Pending::close) {
    close_confirmed_ = true;
    glfwSetWindowShouldClose(window_.glfw_window(), GLFW_TRUE);
  }
}

void Composer::request_new_document() { request(Pending::new_document); }

void Composer::answer_discard(bool discard) {
  close_discard_popup_ = true;
  if (discard) run_pending();
  else pending_ = Pending::none;
}

bool Composer::confirm_close() {
  if (close_confirmed_ || !undo_->modified()) return true;
  request(Pending::close);
  return false;
}

// --- panels -------------------------------------------------------------------------------

void Composer::build_ui() {
  build_menu();
  build_palette();
  build_inspector();
  if (collage_open_ && collage_) {
    std::optional<std::size_t> part;
    if (selected_) part = collage_part_index(*selected_);
    try {
      const CollagePanel::Asked asked = collage_->build(&collage_open_, part, library_);
      if (asked.run) run_collage();
      if (asked.swap_alternative && selected_) swap_collage_part(*selected_, *asked.swap_alternative);
      if (asked.keep && selected_) keep_collage_part(*selected_);
      if ((asked.adjust || asked.disregard) && selected_) adjust_collage_region(*selected_, asked.disregard);
    } catch (const std::exception& e) {
      report(e.what(), true);
    }
  }
  if (segment_open_ && segment_) {
    if (const auto added = segment_->build(&segment_open_)) {
      library_changed(*added);
      report("the palettes now hold the new model's components");
    }
  }
  build_popups();
}

void Composer::build_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  try {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("New")) request_new_document();
      if (ImGui::MenuItem("Open...")) request(Pending::open);
      if (ImGui::MenuItem("Save", "Ctrl+S")) {
        if (path_) save(*path_);
        else ask_for_path("save");
      }
      if (ImGui::MenuItem("Save as...")) ask_for_path("save");
      if (ImGui::MenuItem("Export (.glb/.obj)...")) ask_for_path("export");
      ImGui::Separator();
      if (ImGui::MenuItem("Segment a model into the library...")) (void)segment_panel();
      if (ImGui::MenuItem("Automatic collage...")) (void)collage_panel();
      ImGui::Separator();
      if (ImGui::MenuItem("Quit")) glfwSetWindowShouldClose(window_.glfw_window(), GLFW_TRUE);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      const std::string u = "Undo " + undo_->undo_name().value_or("");
      const std::string r = "Redo " + undo_->redo_name().value_or("");
      if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, undo_->can_undo())) undo();
      if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, undo_->can_redo())) redo();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Frame all", "F")) frame_all();
      ImGui::Separator();
      // The collage styles (3D Collage, section 6): each part drawn whole,
      // farthest first; or intersections darkened as if cut out.
      for (const engine::RenderStyle style :
           {engine::RenderStyle::standard, engine::RenderStyle::back_to_front, engine::RenderStyle::depth_darkening})
        if (ImGui::MenuItem(std::string(engine::to_string(style)).c_str(), nullptr, window_.render_options.style == style))
          set_render_style(style);
      ImGui::EndMenu();
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
  const std::string title = (path_ ? path_->filename().string() : std::string("untitled")) +
                            (undo_->modified() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16.0f);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

const ThumbnailCells* Composer::thumbnail(const ComponentSummary& c) {
  auto [it, inserted] = thumbnails_.try_emplace(c.id);
  if (inserted && c.has_thumbnail) {
    try {
      it->second = make_thumbnail_cells(engine::decode_image(library_.thumbnail(c.id)), kThumbnailWidth,
                                        kThumbnailHeight);
    } catch (const std::exception& e) {
      report("thumbnail of " + c.name + ": " + e.what(), true);  // shown without one
    }
  }
  return it->second ? &*it->second : nullptr;
}

// The source model's components drawn together, each in place, this one in
// the highlight colour and the rest in a pale grey.
const Composer::SourcePreview* Composer::source_preview(std::int64_t component_id) {
  auto [it, inserted] = source_previews_.try_emplace(component_id);
  if (inserted) {
    std::optional<ComponentSummary> shown;
    try {
      shown = library_.summary(component_id);
    } catch (const std::out_of_range&) {
      return nullptr;  // not in this library
    }
    SourcePreview& preview = it->second.emplace();
    preview.model_name = shown->model_name;
    try {
      tools::PolygonMesh model;
      for (const ComponentSummary& c : library_.list()) {
        if (c.model_id != shown->model_id) continue;
        tools::PolygonMesh part = library_.mesh(c.id);
        tools::Material m;
        m.name = c.id == component_id ? "previewed" : "rest of the model";
        m.base_color = c.id == component_id ? glm::vec4(0.95f, 0.55f, 0.15f, 1.0f) : glm::vec4(0.82f, 0.82f, 0.85f, 1.0f);
        part.materials() = {m};
        for (tools::PolygonMesh::Index f = 0; f < part.face_count(); ++f) part.set_face_material(f, 0);
        model.append(part);
      }
      if (!preview_maker_)
        preview_maker_ = std::make_unique<ThumbnailMaker>(context_, kPreviewWidth, kPreviewHeight);
      preview.cells =
          make_thumbnail_cells(engine::decode_image((*preview_maker_)(model)), kPreviewWidth, kPreviewHeight);
    } catch (const std::exception& e) {
      report("source model of component " + std::to_string(component_id) + ": " + e.what(), true);
    }
  }
  return it->second ? &*it->second : nullptr;
}

void Composer::set_palette_filter(const std::string& text) {
  palette_filter_.fill('\0');
  std::copy_n(text.begin(), std::min(text.size(), palette_filter_.size() - 1), palette_filter_.begin());
}

void Composer::build_palette() {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos({0.0f, top}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({kPaletteWidth, ImGui::GetIO().DisplaySize.y - top}, ImGuiCond_Always);
  ImGui::Begin("Palette", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  try {
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputTextWithHint("##find", "find by name or model", palette_filter_.data(), palette_filter_.size());
    if (ImGui::BeginTabBar("labels")) {
      for (const std::string& label : component_labels()) {
        if (!ImGui::BeginTabItem(label.c_str())) continue;
        std::vector<const ComponentSummary*> list;
        for (const ComponentSummary& c : palette_[label])
          if (palette_matches(c, palette_filter_.data())) list.push_back(&c);
        int& page = palette_page_[label];
        // As many rows as the window holds above the pager and the source
        // preview (at least three), so a tall window shows more per page.
        const ImGuiStyle& style = ImGui::GetStyle();
        const float row = float(kThumbnailHeight) + 2.0f * style.ItemSpacing.y + 1.0f;
        const float below = ImGui::GetFrameHeightWithSpacing() + float(kPreviewHeight) + 2.0f * ImGui::GetTextLineHeightWithSpacing();
        const int per_page = std::max(3, int((ImGui::GetContentRegionAvail().y - below) / row));
        const int pages = std::max(1, int((list.size() + per_page - 1) / per_page));
        page = std::clamp(page, 0, pages - 1);
        for (int k = page * per_page; k < std::min<int>(int(list.size()), (page + 1) * per_page); ++k) {
          const ComponentSummary& c = *list[std::size_t(k)];
          ImGui::PushID(int(c.id));
          if (const ThumbnailCells* cells = thumbnail(c)) {
            draw_thumbnail(*cells);
            ImGui::SameLine();
          }
          ImGui::BeginGroup();
          ImGui::TextWrapped("%s", c.name.c_str());
          // Its size in metres is what picking a part goes by (the row has
          // room for one line); the face count is in the tooltip. A part of
          // a library from before units were kept shows its face count.
          if (c.size && c.size_in_metres)
            ImGui::TextDisabled("%s", size_text(c).c_str());
          else
            ImGui::TextDisabled("%lld faces", static_cast<long long>(c.faces));
          if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%lld faces, %s, from %s", static_cast<long long>(c.faces),
                              c.size ? size_text(c).c_str() : "size unknown", c.model_name.c_str());
          if (ImGui::Button("Add")) {
            add_component(c.id);
            preview_source(c.id);
          }
          ImGui::EndGroup();
          if (ImGui::IsItemHovered()) preview_source(c.id);
          ImGui::Separator();
          ImGui::PopID();
        }
        if (list.empty())
          ImGui::TextWrapped(palette_filter_[0] ? "No %s components match." : "No %s components in the library.",
                             label.c_str());
        if (ImGui::ArrowButton("prev", ImGuiDir_Left)) page = std::max(0, page - 1);
        ImGui::SameLine();
        ImGui::Text("page %d / %d", page + 1, pages);
        ImGui::SameLine();
        if (ImGui::ArrowButton("next", ImGuiDir_Right)) page = std::min(pages - 1, page + 1);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
    if (const SourcePreview* preview = previewed_ ? source_preview(*previewed_) : nullptr) {
      ImGui::Separator();
      ImGui::TextWrapped("In its source model, %s:", preview->model_name.c_str());
      if (preview->cells) draw_thumbnail(*preview->cells);
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
  ImGui::End();
}

void Composer::build_inspector() {
  const float top = ImGui::GetFrameHeight();
  const float width = kInspectorWidth;
  ImGui::SetNextWindowPos({ImGui::GetIO().DisplaySize.x - width, top}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({width, ImGui::GetIO().DisplaySize.y - top}, ImGuiCond_Always);
  ImGui::Begin("Composition", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  try {
    int mode = mode_ == ComposerMode::texture ? 1 : 0;
    ImGui::TextUnformatted("Mode");
    ImGui::SameLine();
    ImGui::RadioButton("normal", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("texture", &mode, 1);
    mode_ = mode ? ComposerMode::texture : ComposerMode::normal;

    if (mode_ == ComposerMode::normal) {
      int tool = tool_ == ComposerTool::deform ? 1 : 0;
      ImGui::TextUnformatted("Tool");
      ImGui::SameLine();
      ImGui::RadioButton("move", &tool, 0);
      ImGui::SameLine();
      ImGui::RadioButton("deform face", &tool, 1);
      tool_ = tool ? ComposerTool::deform : ComposerTool::move;
      if (tool_ == ComposerTool::move && deform_) end_deform();
      bool fit = snap_options_.auto_resize != tools::AutoResize::off;
      if (ImGui::Checkbox("Auto-resize when snapping", &fit))
        snap_options_.auto_resize = fit ? tools::AutoResize::fit_inside : tools::AutoResize::off;
    } else {
      ImGui::TextUnformatted("Paint (click an instance)");
      int column = 0;
      for (const Paint& p : paints()) {
        if (column++ % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + 8.0f);
        ImGui::PushID(p.name.c_str());
        draw_thumbnail(paint_swatch(p));
        ImGui::SameLine();
        if (ImGui::Selectable(p.name.c_str(), current_paint_ == p.name, 0, ImVec2(90.0f, 0.0f)))
          current_paint_ = p.name;
        ImGui::PopID();
      }
      if (ImGui::Selectable("source colours", current_paint_.empty())) current_paint_.clear();
    }
    ImGui::Separator();

    if (deform_) {
      ImGui::TextUnformatted("Deforming a face");
      ImGui::TextWrapped("Drag a red control point up/down; Ctrl+click adds/removes a point.");
      if (ImGui::Button("Group all four")) deform_->picked = {true, true, true, true};
      ImGui::SameLine();
      if (ImGui::Button("Ungroup")) deform_->picked = {true, false, false, false};
      int res = deform_->deformation.resolution_u;
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
      if (ImGui::SliderInt("resolution", &res, 1, 64)) set_deform_resolution(res);
      if (ImGui::IsItemDeactivatedAfterEdit() && deform_->committed_index) commit_deform();
      if (ImGui::Button("Done")) end_deform();
      ImGui::Separator();
    }

    ImGui::TextUnformatted("Instances (blue: master -> slave)");
    ImGui::BeginChild("instances", ImVec2(0, 200), true);
    const auto& state = doc_->state();
    for (const Instance& i : doc_->instances()) {
      std::string line = std::to_string(i.id) + "  " + i.name;
      if (i.master) line += "  <- " + std::to_string(*i.master);
      if (state.active_master == i.id) line += "  [master]";
      if (!i.texture.empty()) line += "  (" + i.texture + ")";
      if (ImGui::Selectable(line.c_str(), selected_ == i.id)) selected_ = i.id;
    }
    ImGui::EndChild();

    if (selected_ && doc_->find(*selected_)) {
      const Instance& i = doc_->instance(*selected_);
      const InstanceId id = i.id;
      const bool has_master = i.master.has_value();
      ImGui::Text("Selected: %s (%llu)", i.name.c_str(), static_cast<unsigned long long>(id));
      if (ImGui::Button("Make master")) make_master(id);
      ImGui::SameLine();
      ImGui::BeginDisabled(!has_master);
      if (ImGui::Button("Swap with master")) swap_with_master(id);
      if (ImGui::Button("Snap to master")) snap_to_master(id);
      ImGui::EndDisabled();
      ImGui::SameLine();
      if (ImGui::Button("Remove")) remove(id);
      // The paper's affine edits besides moving: turning about the vertical
      // and resizing, each one undo step that carries the part's slaves.
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted("Turn");
      for (const auto& [label, degrees] : {std::pair{"-90", -90.0}, {"-15", -15.0}, {"+15", 15.0}, {"+90", 90.0}}) {
        ImGui::SameLine();
        ImGui::PushID(label);
        if (ImGui::Button(label)) turn(id, degrees);
        ImGui::PopID();
      }
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted("Size");
      ImGui::SameLine();
      if (ImGui::Button("-10%")) scale(id, 1.0 / 1.1);
      ImGui::SameLine();
      if (ImGui::Button("+10%")) scale(id, 1.1);
      ImGui::SameLine();
      ImGui::TextUnformatted(size_text(world_box(id).size()).c_str());
      if (auto it = geometry_.find(id); it != geometry_.end() && !it->second->error.empty())
        ImGui::TextColored({1, 0.3f, 0.2f, 1}, "%s", it->second->error.c_str());
    }
    ImGui::Separator();
    ImGui::TextWrapped(
        "Left-drag moves (Shift: vertically) and snaps to the master; middle-drag orbits, right-drag pans, "
        "wheel zooms, F frames. The selected part: R turns, + and - size, S snaps, M makes master, Delete removes.");
    if (!status_.empty()) {
      ImGui::Separator();
      if (status_error_) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.3f, 0.2f, 1));
      ImGui::TextWrapped("%s", status_.c_str());
      if (status_error_) ImGui::PopStyleColor();
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
  ImGui::End();
}

void Composer::build_popups() {
  if (!recoverable_.empty() && !ImGui::IsPopupOpen("Recover unsaved work")) ImGui::OpenPopup("Recover unsaved work");
  if (ImGui::BeginPopupModal("Recover unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (recoverable_.empty()) {
      ImGui::CloseCurrentPopup();
    } else {
      const RecoverableWork& w = recoverable_.front();
      ImGui::Text("The composer did not close normally last time. Unsaved work was kept:");
      ImGui::Text("%zu parts%s%s", w.instances, w.document ? ", of " : "",
                  w.document ? w.document->filename().string().c_str() : "");
      if (ImGui::Button("Recover")) {
        try {
          recover();
        } catch (const std::exception& e) {
          report(e.what(), true);
          recoverable_.clear();
        }
      }
      ImGui::SameLine();
      if (ImGui::Button("Discard it")) decline_recovery();
    }
    ImGui::EndPopup();
  }
  if (ask_discard_) {
    ImGui::OpenPopup("Unsaved changes");
    ask_discard_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The composition has unsaved changes. Discard them?");
    if (ImGui::Button("Discard")) answer_discard(true);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) answer_discard(false);
    if (close_discard_popup_) ImGui::CloseCurrentPopup();
    close_discard_popup_ = false;
    ImGui::EndPopup();
  }
  if (ask_path_) {
    ImGui::OpenPopup("File");
    ask_path_ = false;
  }
  if (ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* what = path_purpose_ == "open"     ? "Open composition (.archcollage)"
                       : path_purpose_ == "export" ? "Export as (.glb or .obj)"
                                                   : "Save composition as (.archcollage)";
    ImGui::TextUnformatted(what);
    if (file_browser_.build(480.0f, 240.0f) | ImGui::Button("OK")) confirm_path();  // |: the button is drawn either way
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) close_path_popup_ = true;
    if (status_error_) ImGui::TextColored({1, 0.3f, 0.2f, 1}, "%s", status_.c_str());
    if (close_path_popup_) {
      ImGui::CloseCurrentPopup();
      last_folder_ = file_browser_.folder();
      path_purpose_.clear();
      close_path_popup_ = false;
    }
    ImGui::EndPopup();
  }
}

// --- the automatic collage -------------------------------------------------------

CollagePanel& Composer::collage_panel() {
  if (!collage_) collage_ = std::make_unique<CollagePanel>(library_.path());
  collage_open_ = true;
  return *collage_;
}

void Composer::run_collage() {
  CollagePanel& panel = collage_panel();
  // The composition as the target is what is on screen, less the last run's parts.
  tools::PolygonMesh mesh;
  const std::vector<InstanceId> parts = collage_parts();
  const std::set<InstanceId> previous(parts.begin(), parts.end());
  for (const Instance& i : doc_->instances())
    if (!previous.count(i.id) || collage_kept_.count(i.id)) mesh.append(instance_world_mesh(*doc_, i.id));
  panel.run(std::move(mesh), library_);
  report("Computing the collage...");
}

bool Composer::collect_collage() {
  if (!collage_) return false;
  auto finished = collage_->take_finished();
  if (!finished) return false;
  if (!finished->outcome) {
    report("Collage: " + finished->error, finished->error != "cancelled");
    return true;
  }
  try {
    apply_collage(*finished->outcome);
  } catch (const std::exception& e) {
    report(std::string("Collage: ") + e.what(), true);
  }
  return true;
}

std::vector<InstanceId> Composer::collage_parts() const {
  std::vector<InstanceId> out;
  for (const auto* list : {&collage_parts_, &collage_earlier_})
    for (InstanceId id : *list)
      if (doc_->find(id)) out.push_back(id);
  return out;
}

// Its index in the collage session's result (a part kept from an earlier run has none).
std::optional<std::size_t> Composer::collage_part_index(InstanceId id) const {
  for (std::size_t k = 0; k < collage_parts_.size(); ++k)
    if (collage_parts_[k] == id && doc_->find(id)) return k;
  return std::nullopt;
}

void Composer::keep_collage_part(InstanceId id) {
  const auto& parts = collage_parts();
  if (std::find(parts.begin(), parts.end(), id) == parts.end())
    throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the collage");
  collage_kept_.insert(id);
}

void Composer::adjust_collage_region(InstanceId id, bool disregard) {
  const auto index = collage_part_index(id);
  if (!index || !collage_) throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the last collage");
  std::vector<std::size_t> keep, dropped;
  for (InstanceId k : collage_kept_)
    if (const auto i = collage_part_index(k)) keep.push_back(*i);
  if (disregard) dropped.push_back(*index);
  const CollageOutcome outcome = collage_->adjust_region({*index}, keep, dropped, library_);
  apply_collage(outcome, true, disregard ? "Disregard collage part" : "Adjust collage region");
}

void Composer::apply_collage(const CollageOutcome& outcome, bool whole, const std::string& name) {
  // Register each component once (assets live outside the undo state).
  std::map<std::int64_t, std::pair<std::string, std::string>> asset_of;  // component -> (hash, name)
  for (const CollagePart& p : outcome.parts) {
    if (asset_of.count(p.component)) continue;
    const ComponentSummary summary = library_.summary(p.component);
    ComponentAsset asset = make_component_asset(summary.name, summary.label, p.component, library_.mesh(p.component),
                                                library_.textures(summary.model_id));
    asset_of[p.component] = {doc_->add_asset(std::move(asset)), summary.name};
  }
  // A run replaces every part not kept; a region edit the session's result,
  // which it holds whole (its kept parts included, marked).
  std::set<InstanceId> replaced;
  if (whole) {
    for (InstanceId id : collage_parts_) replaced.insert(id);
  } else {
    for (InstanceId id : collage_parts())
      if (!collage_kept_.count(id)) replaced.insert(id);
  }
  const InstanceId first = doc_->state().next_id;
  Command command;
  command.name = name.empty() ? "Automatic collage (" + std::to_string(outcome.parts.size()) + " parts)" : name;
  command.edit = [outcome, asset_of, replaced, first](CompositionState& state) {
    std::erase_if(state.instances, [&](const Instance& i) { return replaced.count(i.id) > 0; });
    for (Instance& i : state.instances)
      if (i.master && replaced.count(*i.master)) i.master.reset();
    if (state.active_master && replaced.count(*state.active_master)) state.active_master.reset();
    for (std::size_t k = 0; k < outcome.parts.size(); ++k) {
      const CollagePart& p = outcome.parts[k];
      Instance i;
      i.id = first + InstanceId(k);
      i.component = asset_of.at(p.component).first;
      i.name = asset_of.at(p.component).second;
      i.transform = p.transform;
      if (p.onto) i.master = first + InstanceId(*p.onto);
      state.instances.push_back(std::move(i));
    }
    state.next_id = first + InstanceId(outcome.parts.size());
  };
  apply(command);
  if (whole) {
    for (InstanceId id : collage_parts_) collage_kept_.erase(id);
  } else {
    // What a run kept stays where it was, outside its result.
    collage_earlier_.clear();
    for (InstanceId id : collage_kept_)
      if (doc_->find(id)) collage_earlier_.push_back(id);
  }
  collage_parts_.clear();
  for (std::size_t k = 0; k < outcome.parts.size(); ++k) {
    collage_parts_.push_back(first + InstanceId(k));
    if (outcome.parts[k].kept) collage_kept_.insert(first + InstanceId(k));
  }
  framed_once_ = false;
  report(command.name + ": " + std::to_string(int(std::round(outcome.coverage * 100))) + "% of the target covered" +
         (outcome.snapped ? ", " + std::to_string(outcome.snapped) + " snapped" : std::string()) +
         (outcome.reassembled_only ? " (re-assembled)" : ""));
}

void Composer::swap_collage_part(InstanceId id, std::size_t alternative) {
  const auto index = collage_part_index(id);
  if (!index || !collage_) throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the last collage");
  const CollageOutcome outcome = collage_->swap(*index, alternative);
  const CollagePart& p = outcome.parts.at(*index);
  const ComponentSummary summary = library_.summary(p.component);
  const std::string hash = doc_->add_asset(make_component_asset(summary.name, summary.label, p.component,
                                                                library_.mesh(p.component),
                                                                library_.textures(summary.model_id)));
  Command command;
  command.name = "Swap collage part for " + summary.name;
  command.edit = [id, hash, name = summary.name, t = p.transform](CompositionState& state) {
    for (Instance& i : state.instances)
      if (i.id == id) {
        i.component = hash;
        i.name = name;
        i.transform = t;
      }
  };
  apply(command);
}

}  // namespace app
