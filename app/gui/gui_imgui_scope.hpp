// Dear ImGui's paired calls (Begin/End, Push/Pop) as scope guards: the
// closing call runs when the scope is left, also when an action inside it
// throws, so an error leaves ImGui's stacks as balanced as a normal frame.
//
// Some openers need their closer only when they return true (BeginMenu,
// BeginTabBar, BeginPopupModal, ...), others always (Begin, BeginChild,
// BeginGroup, PushID, ...); each guard below knows which.
#pragma once

#include <imgui.h>

namespace app::gui_scope {

/// Runs `close` on leaving the scope when `needs_close`; true when the opener said "shown".
class [[nodiscard]] Scope {
 public:
  Scope(bool shown, bool needs_close, void (*close)()) : shown_(shown), needs_close_(needs_close), close_(close) {}
  ~Scope() {
    if (needs_close_) close_();
  }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;
  explicit operator bool() const { return shown_; }

 private:
  bool shown_;
  bool needs_close_;
  void (*close_)();
};

inline Scope window(const char* name, bool* open = nullptr, ImGuiWindowFlags flags = 0) {
  return {ImGui::Begin(name, open, flags), true, [] { ImGui::End(); }};
}
inline Scope child(const char* id, ImVec2 size = {0, 0}, bool border = false, ImGuiWindowFlags flags = 0) {
  return {ImGui::BeginChild(id, size, border, flags), true, [] { ImGui::EndChild(); }};
}
inline Scope group() {
  ImGui::BeginGroup();
  return {true, true, [] { ImGui::EndGroup(); }};
}
inline Scope disabled(bool disabled = true) {
  ImGui::BeginDisabled(disabled);
  return {true, true, [] { ImGui::EndDisabled(); }};
}
inline Scope id(int id) {
  ImGui::PushID(id);
  return {true, true, [] { ImGui::PopID(); }};
}
inline Scope id(const char* id) {
  ImGui::PushID(id);
  return {true, true, [] { ImGui::PopID(); }};
}
/// A text colour for the scope (none pushed when `active` is false).
inline Scope text_colour(const ImVec4& colour, bool active = true) {
  if (active) ImGui::PushStyleColor(ImGuiCol_Text, colour);
  return {true, active, [] { ImGui::PopStyleColor(); }};
}
inline Scope main_menu_bar() {
  const bool shown = ImGui::BeginMainMenuBar();
  return {shown, shown, [] { ImGui::EndMainMenuBar(); }};
}
inline Scope menu(const char* label) {
  const bool shown = ImGui::BeginMenu(label);
  return {shown, shown, [] { ImGui::EndMenu(); }};
}
inline Scope combo(const char* label, const char* preview) {
  const bool shown = ImGui::BeginCombo(label, preview);
  return {shown, shown, [] { ImGui::EndCombo(); }};
}
inline Scope tab_bar(const char* id) {
  const bool shown = ImGui::BeginTabBar(id);
  return {shown, shown, [] { ImGui::EndTabBar(); }};
}
inline Scope tab_item(const char* label) {
  const bool shown = ImGui::BeginTabItem(label);
  return {shown, shown, [] { ImGui::EndTabItem(); }};
}
inline Scope popup_modal(const char* name, ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize) {
  const bool shown = ImGui::BeginPopupModal(name, nullptr, flags);
  return {shown, shown, [] { ImGui::EndPopup(); }};
}

}  // namespace app::gui_scope
