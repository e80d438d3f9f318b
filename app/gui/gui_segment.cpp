#include "gui_segment.hpp"

#include <imgui.h>

#include "gui_imgui_scope.hpp"

#include <algorithm>
#include <cstring>
#include <map>

#include <glm/geometric.hpp>

#include "cli_args.hpp"
#include "engine/png.hpp"
#include "tools/box_cut.hpp"
#include "tools/plane_outline.hpp"
#include "tools/transform.hpp"

namespace app {

namespace {

constexpr int kPreviewWidth = 360, kPreviewHeight = 260;

// What each label's pieces are drawn in, and the planes.
glm::vec4 label_colour(const std::string& label) {
  if (label == "top") return {0.95f, 0.55f, 0.15f, 1.0f};
  if (label == "bottom") return {0.35f, 0.70f, 0.35f, 1.0f};
  if (label == "side") return {0.65f, 0.40f, 0.80f, 1.0f};
  return {0.30f, 0.55f, 0.90f, 1.0f};
}
constexpr glm::vec4 kPlaneColour{1.0f, 0.9f, 0.1f, 1.0f};

}  // namespace

SegmentPanel::SegmentPanel(engine::Context& context, ComponentLibrary& library, const std::filesystem::path& folder)
    : context_(context), library_(library) {
  browser_.show(folder, "", tools::import_extensions());
}

void SegmentPanel::open_chosen() {
  try {
    const std::filesystem::path p = browser_.chosen();
    if (p.empty()) throw std::runtime_error("no model file named: pick one in the list or type its path");
    open(p);
  } catch (const std::exception& e) {
    message_ = e.what();
    message_error_ = true;
  }
}

void SegmentPanel::open(const std::filesystem::path& path) {
  ModelFileForLibrary model = read_model_file_for_library(path);
  const tools::ImportReport& report = model.imported.report;
  units_ = tools::choose_model_units(model.imported.mesh.bounding_box(), report.stated_metres_per_unit);
  model_ = std::move(model);
  path_ = path;
  cuts_.clear();
  const std::string stem = path.stem().string();
  name_buffer_.fill('\0');
  std::copy_n(stem.begin(), std::min(stem.size(), name_buffer_.size() - 1), name_buffer_.begin());
  choosing_ = false;
  browser_.show(path.parent_path(), path.filename().string(), tools::import_extensions());
  preview_dirty_ = true;
  message_ = "read " + path.filename().string() + ", " + std::to_string(model_->imported.mesh.face_count()) +
             " faces; its unit taken as " + unit_phrase(units_.metres_per_unit);
  for (const std::string& note : model_->notes) message_ += "\n" + note;
  message_error_ = false;
}

void SegmentPanel::add_cut(const SegmentCut& cut) {
  cuts_.push_back(cut);
  preview_dirty_ = true;
}

std::vector<tools::CutPlane> SegmentPanel::planes() const {
  std::vector<tools::CutPlane> out;
  if (!model_) return out;
  const tools::Aabb box = model_->imported.mesh.bounding_box();
  for (const SegmentCut& c : cuts_)
    out.push_back(tools::box_cut_plane(box, {c.axis, c.position, c.bounded, {c.centre[0], c.centre[1]},
                                             {c.half_extent[0], c.half_extent[1]}, c.tilt}));
  return out;
}

std::int64_t SegmentPanel::add_to_library(const std::string& name) {
  if (!model_) throw std::runtime_error("open a model to segment first");
  if (name.empty()) throw std::runtime_error("give the model a name");
  IngestInput input{name, std::filesystem::absolute(path_).string(), "", model_->imported.mesh, planes(), units_};
  ThumbnailMaker thumbnails(context_);
  thumbnails.set_embedded_textures(model_->imported.textures);
  NewSourceModel model = ingest(input, std::ref(thumbnails));
  model.textures = library_textures(model_->imported);
  const std::int64_t id = library_.add(model);
  message_ = "added model " + std::to_string(id) + " '" + name + "' with " + std::to_string(model.components.size()) +
             (model.components.size() == 1 ? " component" : " components") + " to the library";
  message_error_ = false;
  return id;
}

// The pieces the cuts make, each in its label's colour, with the planes.
void SegmentPanel::update_preview() {
  preview_dirty_ = false;
  preview_.reset();
  preview_summary_.clear();
  if (!model_) return;
  try {
    const std::string name(name_buffer_.data());
    IngestInput input{name, "", "", model_->imported.mesh, planes(), units_};
    input.with_metadata = false;
    const NewSourceModel pieces = ingest(input, {});
    tools::PolygonMesh shown;
    std::map<std::string, int> count;
    for (const NewComponent& c : pieces.components) {
      tools::PolygonMesh part = c.mesh;
      tools::Material m;
      m.name = c.label;
      m.base_color = label_colour(c.label);
      part.materials() = {m};
      for (tools::PolygonMesh::Index f = 0; f < part.face_count(); ++f) part.set_face_material(f, 0);
      shown.append(part);
      ++count[c.label];
    }
    tools::PolygonMesh outlines;
    tools::Material plane_material;
    plane_material.name = "cut plane";
    plane_material.base_color = kPlaneColour;
    outlines.materials() = {plane_material};
    const tools::Aabb box = pieces.mesh.bounding_box();
    for (const tools::CutPlane& p : input.cuts) {
      // In the library's metres, as the pieces are.
      tools::CutPlane scaled = p;
      scaled.point *= units_.metres_per_unit;
      if (scaled.rectangle) {
        scaled.rectangle->half_width *= units_.metres_per_unit;
        scaled.rectangle->half_height *= units_.metres_per_unit;
      }
      outlines.append(tools::plane_outline_mesh(scaled, box, 0.006 * box.diagonal(), plane_material));
    }
    shown.append(outlines);
    if (!preview_maker_) preview_maker_ = std::make_unique<ThumbnailMaker>(context_, kPreviewWidth, kPreviewHeight);
    preview_ = make_thumbnail_cells(engine::decode_image((*preview_maker_)(shown)), kPreviewWidth, kPreviewHeight);
    preview_summary_ = std::to_string(pieces.components.size());
    preview_summary_.append(pieces.components.size() == 1 ? " piece:" : " pieces:");
    for (const auto& [label, n] : count) preview_summary_.append(" ").append(std::to_string(n)).append(" ").append(label);
  } catch (const std::exception& e) {
    preview_summary_ = e.what();
  }
}

std::optional<std::int64_t> SegmentPanel::build(bool* open) {
  std::optional<std::int64_t> added;
  // Over the view, beside the palette; as tall as what it holds.
  ImGui::SetNextWindowPos({280.0f, 40.0f}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(1.0f);
  const auto window = gui_scope::window("Segment a model", open, ImGuiWindowFlags_AlwaysAutoResize);
  if (!window) return added;
  try {
    ImGui::TextWrapped("Cut a model file into components for the palettes.");
    if (choosing_) {
      if (browser_.build(460.0f, 200.0f) | ImGui::Button("Open")) open_chosen();  // |: the button is drawn either way
      if (model_) {
        ImGui::SameLine();
        if (ImGui::Button("Keep the open model")) choosing_ = false;
      }
    } else {
      ImGui::Text("Model: %s", path_.string().c_str());
      if (ImGui::Button("Choose another model")) choosing_ = true;
    }
    if (model_) {
      ImGui::Separator();
      int remove = -1;
      for (std::size_t k = 0; k < cuts_.size(); ++k) {
        SegmentCut& c = cuts_[k];
        const auto id = gui_scope::id(int(k));
        ImGui::Text("Cut %zu", k + 1);
        ImGui::SameLine();
        bool changed = ImGui::RadioButton("horizontal", &c.axis, 1);
        ImGui::SameLine();
        changed |= ImGui::RadioButton("across x", &c.axis, 0);
        ImGui::SameLine();
        changed |= ImGui::RadioButton("across z", &c.axis, 2);
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) remove = int(k);
        changed |= ImGui::SliderFloat("position", &c.position, 0.0f, 1.0f, "%.3f");
        changed |= ImGui::SliderFloat(c.axis == 1 ? "tilt about x" : "tilt about y", &c.tilt, -75.0f, 75.0f,
                                      "%.0f degrees");
        changed |= ImGui::Checkbox("bounded (a rectangle)", &c.bounded);
        if (c.bounded) {
          changed |= ImGui::SliderFloat2("centre", c.centre.data(), 0.0f, 1.0f, "%.3f");
          changed |= ImGui::SliderFloat2("half size", c.half_extent.data(), 0.01f, 1.0f, "%.3f");
        }
        preview_dirty_ |= changed;
      }
      if (remove >= 0) {
        cuts_.erase(cuts_.begin() + remove);
        preview_dirty_ = true;
      }
      if (ImGui::Button("+ cut")) add_cut(SegmentCut{});
      // Made when the mouse is up: dragging a slider would cut every frame.
      if (preview_dirty_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) update_preview();
      if (preview_) draw_thumbnail(*preview_);
      ImGui::TextWrapped("%s", preview_summary_.c_str());
      ImGui::TextDisabled("top orange, central blue, bottom green, side purple; planes yellow");
      ImGui::SetNextItemWidth(-150.0f);
      ImGui::InputText("##name", name_buffer_.data(), name_buffer_.size());
      ImGui::SameLine();
      if (ImGui::Button("Add to library")) {
        try {
          added = add_to_library(name_buffer_.data());
        } catch (const std::exception& e) {
          message_ = e.what();
          message_error_ = true;
        }
      }
    }
    if (!message_.empty()) {
      const auto colour = gui_scope::text_colour(ImVec4(1, 0.3f, 0.2f, 1), message_error_);
      ImGui::TextWrapped("%s", message_.c_str());
    }
  } catch (const std::exception& e) {
    message_ = e.what();
    message_error_ = true;
  }
  return added;
}

}  // namespace app
