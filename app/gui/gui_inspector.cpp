#include "gui_inspector.hpp"

#include <imgui.h>

#include <utility>

#include "gui_geometry.hpp"
#include "gui_imgui_scope.hpp"

namespace app {

std::optional<Inspector::Edit> Inspector::build(ComposerTool& tool, std::optional<InstanceId>& selected,
                                                const std::string& status, bool status_error) {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos({ImGui::GetIO().DisplaySize.x - kWidth, top}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({kWidth, ImGui::GetIO().DisplaySize.y - top}, ImGuiCond_Always);
  const auto window = gui_scope::window("Composition", nullptr,
                                        ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  build_mode_and_tool(tool);
  ImGui::Separator();
  if (deform_.active()) deform_.build_controls();
  build_instances(selected);
  std::optional<Edit> edit;
  if (selected && tools_.doc.find(*selected)) edit = build_selected(*selected);
  ImGui::Separator();
  ImGui::TextWrapped(
      "Left-drag moves (Shift: vertically) and snaps to the master; middle-drag orbits, right-drag pans, "
      "wheel zooms, F frames. The selected part: R turns, + and - size, S snaps, M makes master, Delete removes.");
  if (!status.empty()) {
    ImGui::Separator();
    const auto colour = gui_scope::text_colour(ImVec4(1, 0.3f, 0.2f, 1), status_error);
    ImGui::TextWrapped("%s", status.c_str());
  }
  return edit;
}

void Inspector::build_mode_and_tool(ComposerTool& tool) {
  int mode = paint_.texture_mode() ? 1 : 0;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine();
  ImGui::RadioButton("normal", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("texture", &mode, 1);
  paint_.set_texture_mode(mode != 0);
  if (paint_.texture_mode()) {
    paint_.build_choices();
    return;
  }
  int choice = tool == ComposerTool::deform ? 1 : 0;
  ImGui::TextUnformatted("Tool");
  ImGui::SameLine();
  ImGui::RadioButton("move", &choice, 0);
  ImGui::SameLine();
  ImGui::RadioButton("deform face", &choice, 1);
  tool = choice ? ComposerTool::deform : ComposerTool::move;
  if (tool == ComposerTool::move && deform_.active()) deform_.end();
  drag_.build_options();
}

void Inspector::build_instances(std::optional<InstanceId>& selected) {
  ImGui::TextUnformatted("Instances (blue: master -> slave)");
  const auto list = gui_scope::child("instances", ImVec2(0, 200), true);
  const auto& state = tools_.doc.state();
  for (const Instance& i : tools_.doc.instances()) {
    std::string line = std::to_string(i.id) + "  " + i.name;
    if (i.master) line += "  <- " + std::to_string(*i.master);
    if (state.active_master == i.id) line += "  [master]";
    if (!i.texture.empty()) line += "  (" + i.texture + ")";
    if (ImGui::Selectable(line.c_str(), selected == i.id)) selected = i.id;
  }
}

std::optional<Inspector::Edit> Inspector::build_selected(InstanceId id) {
  using What = Edit::What;
  std::optional<Edit> edit;
  const Instance& i = tools_.doc.instance(id);
  const bool has_master = i.master.has_value();
  ImGui::Text("Selected: %s (%llu)", i.name.c_str(), static_cast<unsigned long long>(id));
  if (ImGui::Button("Make master")) edit = Edit{What::make_master, id};
  ImGui::SameLine();
  {
    const auto disabled = gui_scope::disabled(!has_master);
    if (ImGui::Button("Swap with master")) edit = Edit{What::swap_with_master, id};
    if (ImGui::Button("Snap to master")) edit = Edit{What::snap_to_master, id};
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove")) edit = Edit{What::remove, id};
  // The paper's affine edits besides moving: turning about the vertical
  // and resizing, each one undo step that carries the part's slaves.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Turn");
  for (const auto& [label, degrees] : {std::pair{"-90", -90.0}, {"-15", -15.0}, {"+15", 15.0}, {"+90", 90.0}}) {
    ImGui::SameLine();
    const auto button_id = gui_scope::id(label);
    if (ImGui::Button(label)) edit = Edit{What::turn, id, degrees};
  }
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Size");
  ImGui::SameLine();
  if (ImGui::Button("-10%")) edit = Edit{What::scale, id, 1.0 / 1.1};
  ImGui::SameLine();
  if (ImGui::Button("+10%")) edit = Edit{What::scale, id, 1.1};
  ImGui::SameLine();
  ImGui::TextUnformatted(size_text(tools_.geometry.world_box(id, tools_.shown_paint(i)).size()).c_str());
  if (const InstanceGeometry::Meshes* g = tools_.geometry.built(id); g && !g->error.empty())
    ImGui::TextColored({1, 0.3f, 0.2f, 1}, "%s", g->error.c_str());
  return edit;
}

}  // namespace app
