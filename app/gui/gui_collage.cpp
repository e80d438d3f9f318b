#include "gui_collage.hpp"

#include <imgui.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "tools/model_units.hpp"

namespace app {

CollagePanel::CollagePanel(std::filesystem::path library_path)
    : library_path_(std::move(library_path)), session_(std::make_unique<CollageSession>(library_path_)) {
  set_massing("30x12x18; 6x6x30 at 24,6");
  request_.assembly.max_elements = 24;
}

CollagePanel::~CollagePanel() {
  cancel_ = true;
  join();
}

void CollagePanel::join() {
  if (worker_.joinable()) worker_.join();
}

void CollagePanel::set_massing(const std::string& text) {
  massing_ = parse_massing(text);
  std::snprintf(massing_text_.data(), massing_text_.size(), "%s", text.c_str());
}

void CollagePanel::set_label(const std::string& label, bool on) {
  check_label(label);
  labels_[label] = on;
}

void CollagePanel::set_parameter(const std::string& name, double value) {
  auto share = [&](double& field) {
    if (!(value >= 0.0 && value <= 1.0)) throw std::invalid_argument(name + " is a share between 0 and 1");
    field = value;
  };
  tools::AssemblyParams& a = request_.assembly;
  if (name == "alpha") {
    if (!(value >= 0.0) || !std::isfinite(value)) throw std::invalid_argument("alpha must be 0 or more");
    a.alpha = value;
  } else if (name == "min-size") {
    share(a.min_size);
  } else if (name == "visibility") {
    share(a.visibility);
  } else if (name == "overlap") {
    share(a.overlap);
  } else if (name == "coverage") {
    if (!(value > 0.0 && value <= 1.0)) throw std::invalid_argument("coverage is a share in (0, 1]");
    a.target_coverage = value;
  } else if (name == "max-elements") {
    if (!(value >= 1.0 && value <= 1000.0)) throw std::invalid_argument("max-elements is 1 to 1000");
    a.max_elements = std::size_t(value);
  } else if (name == "upright") {
    request_.match.mode = value != 0.0 ? tools::FrameMode::upright : tools::FrameMode::free;
  } else if (name == "finish") {
    request_.finish = value != 0.0;
  } else {
    throw std::invalid_argument("'" + name +
                                "' is not a collage parameter (alpha, min-size, visibility, overlap, coverage, "
                                "max-elements, upright, finish)");
  }
}

void CollagePanel::run(tools::PolygonMesh composition_mesh, ComponentLibrary& library) {
  if (running()) throw std::runtime_error("a collage is already being computed");
  join();
  CollageRequest request = request_;
  switch (target_kind_) {
    case CollageTargetKind::composition:
      if (composition_mesh.face_count() == 0)
        throw std::runtime_error("the composition is empty: add parts, or choose a massing or a component as the target");
      request.target = std::move(composition_mesh);
      break;
    case CollageTargetKind::component:
      request.target = library.mesh(target_component_);
      break;
    case CollageTargetKind::massing:
      request.target = massing_mesh(massing_);
      break;
  }
  ghost_ = request.target;
  request.components.clear();
  for (const ComponentSummary& c : library.list())
    if (labels_[c.label] && !(target_kind_ == CollageTargetKind::component && c.id == target_component_))
      request.components.push_back(c.id);
  if (request.components.empty()) throw std::runtime_error("no elements: tick at least one label that has components");

  cancel_ = false;
  finished_ = false;
  {
    std::lock_guard lock(mutex_);
    stage_ = "starting";
    fraction_ = 0.0;
    result_.reset();
  }
  worker_ = std::thread([this, request = std::move(request)] {
    Finished f;
    tools::CollageControl control;
    control.cancel = &cancel_;
    control.progress = [this](std::string_view stage, double fraction) {
      std::lock_guard lock(mutex_);
      stage_ = std::string(stage);
      fraction_ = fraction;
      return !cancel_.load();
    };
    try {
      f.outcome = session_->run(request, control);
    } catch (const tools::CollageCancelled&) {
      f.error = "cancelled";
    } catch (const std::exception& e) {
      f.error = e.what();
    }
    std::lock_guard lock(mutex_);
    result_ = std::move(f);
    finished_ = true;
  });
}

void CollagePanel::cancel() { cancel_ = true; }

std::pair<std::string, double> CollagePanel::progress() const {
  std::lock_guard lock(mutex_);
  return {stage_, fraction_};
}

std::optional<CollagePanel::Finished> CollagePanel::take_finished() {
  if (!finished_) return std::nullopt;
  join();
  std::lock_guard lock(mutex_);
  std::optional<Finished> f = std::move(result_);
  result_.reset();
  finished_ = false;
  if (f && f->outcome) last_ = f->outcome;
  if (f) message_ = f->outcome ? std::to_string(f->outcome->parts.size()) + " parts, " +
                                     std::to_string(int(std::round(f->outcome->coverage * 100))) + "% of the target covered"
                               : f->error;
  return f;
}

CollageOutcome CollagePanel::adjust_region(const std::vector<std::size_t>& region, const std::vector<std::size_t>& keep,
                                           const std::vector<std::size_t>& disregard, ComponentLibrary& library) {
  if (running()) throw std::logic_error("a collage is being computed");
  std::vector<std::int64_t> elements;
  for (const ComponentSummary& c : library.list())
    if (labels_[c.label]) elements.push_back(c.id);
  last_ = session_->adjust_region(region, keep, disregard, request_.assembly, elements);
  return *last_;
}

CollageOutcome CollagePanel::swap(std::size_t part, std::size_t alternative) {
  if (running()) throw std::logic_error("a collage is being computed");
  last_ = session_->swap(part, alternative);
  return *last_;
}

CollagePanel::Asked CollagePanel::build(bool* open, std::optional<std::size_t> selected_part, ComponentLibrary& library) {
  Asked asked;
  ImGui::SetNextWindowPos({290, 40}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Automatic collage", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return asked;
  }
  // End() runs however the body leaves (an exception from the library included).
  struct EndWindow {
    ~EndWindow() { ImGui::End(); }
  } end_window;

  ImGui::TextUnformatted("Target");
  int kind = int(target_kind_);
  ImGui::RadioButton("Massing", &kind, int(CollageTargetKind::massing));
  ImGui::SameLine();
  ImGui::RadioButton("Composition", &kind, int(CollageTargetKind::composition));
  ImGui::SameLine();
  ImGui::RadioButton("Component", &kind, int(CollageTargetKind::component));
  target_kind_ = CollageTargetKind(kind);
  if (target_kind_ == CollageTargetKind::massing) {
    ImGui::TextDisabled("boxes W x D x H [at X,Z], metres, ';' between");
    if (ImGui::InputText("##massing", massing_text_.data(), massing_text_.size())) {
      try {
        massing_ = parse_massing(massing_text_.data());
        message_.clear();
      } catch (const std::exception& e) {
        message_ = e.what();
      }
    }
  } else if (target_kind_ == CollageTargetKind::component) {
    int id = int(target_component_);
    if (ImGui::InputInt("component id", &id)) target_component_ = std::max(0, id);
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Elements");
  for (auto& [label, on] : labels_) {
    ImGui::Checkbox(label.c_str(), &on);
    ImGui::SameLine();
  }
  ImGui::NewLine();

  ImGui::Separator();
  tools::AssemblyParams& a = request_.assembly;
  auto slider = [](const char* name, double& v, double lo, double hi, const char* help) {
    float f = float(v);
    if (ImGui::SliderFloat(name, &f, float(lo), float(hi))) v = f;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help);
  };
  slider("fit (alpha)", a.alpha, 0.0, 200.0, "how much sticking out of the target costs");
  slider("min size", a.min_size, 0.0, 0.3, "share of the target a part must cover");
  slider("visibility", a.visibility, 0.0, 1.0, "share of a part that may lie on parts already placed");
  slider("overlap", a.overlap, 0.0, 1.0, "share of a part's volume that may be inside parts already placed");
  bool upright = request_.match.mode == tools::FrameMode::upright;
  if (ImGui::Checkbox("upright", &upright))
    request_.match.mode = upright ? tools::FrameMode::upright : tools::FrameMode::free;
  ImGui::SameLine();
  ImGui::Checkbox("architectural finish (snap)", &request_.finish);
  ImGui::Checkbox("show the target", &show_ghost_);

  ImGui::Separator();
  if (running()) {
    const auto [stage, fraction] = progress();
    ImGui::ProgressBar(float(fraction), {-1, 0}, stage.c_str());
    if (ImGui::Button("Cancel")) cancel();
  } else if (ImGui::Button("Run")) {
    asked.run = true;
  }
  if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());

  if (last_ && selected_part && *selected_part < last_->parts.size()) {
    ImGui::Separator();
    const CollagePart& part = last_->parts[*selected_part];
    ImGui::Text("Selected part:");
    ImGui::SameLine();
    if (ImGui::SmallButton("Keep")) asked.keep = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("kept as it is by the next run and region edits");
    ImGui::SameLine();
    if (ImGui::SmallButton("Disregard")) asked.disregard = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("removed, and not placed again there");
    ImGui::SameLine();
    if (ImGui::SmallButton("Adjust here")) asked.adjust = true;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("assemble the part of the target it covers again, with the parameters and labels above");
    ImGui::Text("Other candidates at its spot:");
    for (std::size_t k = 0; k < part.alternatives.size(); ++k) {
      const CollageAlternative& alt = part.alternatives[k];
      std::string name = "component " + std::to_string(alt.component);
      try {
        name = library.summary(alt.component).name;
      } catch (const std::exception&) {
      }
      const bool current = alt.component == part.component && alt.transform == part.transform;
      const std::string row = (current ? "* " : "  ") + name + "  (score " + std::to_string(alt.score).substr(0, 5) + ")##" +
                              std::to_string(k);
      if (ImGui::Selectable(row.c_str(), current) && !current) asked.swap_alternative = k;
    }
  }
  return asked;
}

}  // namespace app
