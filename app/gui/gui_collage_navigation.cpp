#include "gui_collage_navigation.hpp"

#include <imgui.h>

#include <stdexcept>

#include "engine/png.hpp"
#include "gui_imgui_scope.hpp"

namespace app {

namespace {

constexpr int kViewWidth = 120, kViewHeight = 90;

}  // namespace

const std::vector<std::string>& navigable_parameters() {
  static const std::vector<std::string> names = {"alpha", "min-size", "visibility", "overlap", "coverage", "max-elements"};
  return names;
}

std::string navigable_names() {
  std::string out;
  for (const std::string& n : navigable_parameters()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

double parameter_step(const std::string& name) {
  if (name == "alpha") return 10.0;
  if (name == "min-size") return 0.01;
  if (name == "visibility" || name == "overlap" || name == "coverage") return 0.05;
  if (name == "max-elements") return 1.0;
  throw std::invalid_argument("'" + name + "' is not a collage parameter one can step (" + navigable_names() + ")");
}

ThumbnailCells CollageNavigator::render(const CollageOutcome& outcome, ComponentLibrary& library, engine::Context& gpu) {
  tools::PolygonMesh all;
  for (const CollagePart& part : outcome.parts) {
    auto it = meshes_.find(part.component);
    if (it == meshes_.end()) it = meshes_.emplace(part.component, library.mesh(part.component)).first;
    tools::PolygonMesh placed = it->second;
    for (tools::Vec3& p : placed.positions()) p = part.transform.apply_point(p);
    all.append(placed);
  }
  if (!maker_) maker_ = std::make_unique<ThumbnailMaker>(gpu, kViewWidth, kViewHeight);
  if (all.face_count() == 0) return {};
  return make_thumbnail_cells(engine::decode_image((*maker_)(all)), kViewWidth, kViewHeight);
}

void CollageNavigator::lay_out() {
  std::vector<View> views{{"", 0, std::nullopt}};
  for (int slot : chosen_)
    for (int direction : {-1, 1}) views.push_back({navigable_parameters()[std::size_t(slot)], direction, std::nullopt});
  for (std::size_t k = 0; k < views.size() && k < views_.size(); ++k)
    if (views_[k].parameter == views[k].parameter) views[k].cells = std::move(views_[k].cells);
  views_ = std::move(views);
  next_redraw_ = 0;
}

void CollageNavigator::redraw_next(const NavigatedCollage& collage, ComponentLibrary& library, engine::Context& gpu) {
  if (next_redraw_ >= views_.size()) return;
  View& view = views_[next_redraw_++];
  if (view.direction == 0) {
    view.cells = render(*collage.current, library, gpu);
  } else if (const auto outcome = collage.neighbour(view.parameter, view.direction)) {
    view.cells = render(*outcome, library, gpu);
  } else {
    view.cells.reset();
  }
}

std::optional<std::pair<std::string, int>> CollageNavigator::build(const NavigatedCollage& collage,
                                                                   ComponentLibrary& library, engine::Context& gpu) {
  if (!collage.current) return std::nullopt;
  ImGui::Separator();
  ImGui::TextUnformatted("Neighbours (click one to adopt its parameters)");
  const auto& names = navigable_parameters();
  for (int k = 0; k < 2; ++k) {
    const std::string id = "##navigate" + std::to_string(k);
    ImGui::SetNextItemWidth(130);
    if (const auto combo = gui_scope::combo(id.c_str(), names[std::size_t(chosen_[k])].c_str()))
      for (int n = 0; n < int(names.size()); ++n)
        if (ImGui::Selectable(names[std::size_t(n)].c_str(), n == chosen_[k])) chosen_[k] = n;
    if (k == 0) ImGui::SameLine();
  }
  // Redrawn when the collage or a parameter changed, not while a slider is held.
  std::vector<double> values;
  for (const std::string& n : names) values.push_back(collage.parameter(n));
  const auto key = std::make_pair(collage.revision, values);
  if ((!shown_ || *shown_ != key || shown_choice_ != chosen_) && !ImGui::IsAnyItemActive()) {
    lay_out();
    shown_ = key;
    shown_choice_ = chosen_;
  }
  redraw_next(collage, library, gpu);
  std::optional<std::pair<std::string, int>> clicked;
  for (std::size_t k = 0; k < views_.size(); ++k) {
    const View& view = views_[k];
    if (k % 2 == 0 && k > 0) ImGui::SameLine();
    const auto group = gui_scope::group();
    const std::string caption = view.direction == 0 ? "current"
                                                     : view.parameter + (view.direction > 0 ? " +" : " -");
    ImGui::TextUnformatted(caption.c_str());
    if (!view.cells) {
      ImGui::Dummy({kViewWidth, kViewHeight});
      continue;
    }
    const ImVec2 at = ImGui::GetCursorScreenPos();
    draw_thumbnail(*view.cells);
    if (view.direction == 0) continue;
    ImGui::SetCursorScreenPos(at);
    if (ImGui::InvisibleButton(("##neighbour" + std::to_string(k)).c_str(), {kViewWidth, kViewHeight}))
      clicked = {view.parameter, view.direction};
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s %s to %g", view.parameter.c_str(), view.direction > 0 ? "up" : "down",
                        collage.parameter(view.parameter) + view.direction * parameter_step(view.parameter));
  }
  return clicked;
}

}  // namespace app
