#include "gui_menu.hpp"

#include <imgui.h>

#include "gui_imgui_scope.hpp"

namespace app {

namespace {

void file_menu(MenuChoice& choice) {
  using What = MenuChoice::What;
  const auto menu = gui_scope::menu("File");
  if (!menu) return;
  if (ImGui::MenuItem("New")) choice.what = What::new_document;
  if (ImGui::MenuItem("Open...")) choice.what = What::open;
  if (ImGui::MenuItem("Save", "Ctrl+S")) choice.what = What::save;
  if (ImGui::MenuItem("Save as...")) choice.what = What::save_as;
  if (ImGui::MenuItem("Export (.glb/.obj)...")) choice.what = What::export_model;
  ImGui::Separator();
  if (ImGui::MenuItem("Segment a model into the library...")) choice.what = What::segment;
  if (ImGui::MenuItem("Automatic collage...")) choice.what = What::collage;
  ImGui::Separator();
  if (ImGui::MenuItem("Quit")) choice.what = What::quit;
}

}  // namespace

MenuChoice build_main_menu(const MenuShows& shows) {
  using What = MenuChoice::What;
  MenuChoice choice;
  const auto bar = gui_scope::main_menu_bar();
  if (!bar) return choice;
  file_menu(choice);
  if (const auto menu = gui_scope::menu("Edit")) {
    const std::string u = "Undo " + shows.undo_name.value_or("");
    const std::string r = "Redo " + shows.redo_name.value_or("");
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, shows.undo_name.has_value())) choice.what = What::undo;
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, shows.redo_name.has_value())) choice.what = What::redo;
  }
  if (const auto menu = gui_scope::menu("View")) {
    if (ImGui::MenuItem("Frame all", "F")) choice.what = What::frame_all;
    ImGui::Separator();
    // The collage styles (3D Collage, section 6): each part drawn whole,
    // farthest first; or intersections darkened as if cut out.
    for (const engine::RenderStyle style :
         {engine::RenderStyle::standard, engine::RenderStyle::back_to_front, engine::RenderStyle::depth_darkening})
      if (ImGui::MenuItem(std::string(engine::to_string(style)).c_str(), nullptr, shows.style == style))
        choice = {What::style, style};
  }
  const std::string title = shows.document_name + (shows.modified ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16.0f);
  ImGui::TextUnformatted(title.c_str());
  return choice;
}

}  // namespace app
