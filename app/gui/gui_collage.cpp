#include "gui_collage.hpp"

#include <imgui.h>

#include "gui_imgui_scope.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "component_source.hpp"
#include "composition_geometry.hpp"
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

void CollagePanel::set_parameter(const std::string& name, double value) { set_collage_parameter(request_, name, value); }

double CollagePanel::parameter(const std::string& name) const {
  const tools::AssemblyParams& a = request_.assembly;
  if (name == "alpha") return a.alpha;
  if (name == "min-size") return a.min_size;
  if (name == "visibility") return a.visibility;
  if (name == "overlap") return a.overlap;
  if (name == "coverage") return a.target_coverage;
  if (name == "max-elements") return double(a.max_elements);
  throw std::invalid_argument("'" + name + "' is not a collage parameter one can step (" + navigable_names() + ")");
}

std::optional<tools::AssemblyParams> CollagePanel::stepped(const std::string& name, int direction) const {
  CollageRequest r = request_;
  try {
    set_collage_parameter(r, name, parameter(name) + direction * parameter_step(name));
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // past the parameter's range
  }
  return r.assembly;
}

CollageOutcome CollagePanel::navigate(const std::string& name, int direction) {
  if (running()) throw std::logic_error("a collage is being computed");
  if (!last_) throw std::logic_error("run the collage once before stepping its parameters");
  const double from = parameter(name), to = from + direction * parameter_step(name);
  try {
    set_parameter(name, to);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + " cannot go " + (direction > 0 ? "up" : "down") + " from " +
                                std::to_string(from) + ": " + e.what());
  }
  last_ = session_->reassemble(request_.assembly, true);
  ++outcome_revision_;
  return *last_;
}

CollageOutcome CollagePanel::neighbour(const tools::AssemblyParams& params) {
  if (running()) throw std::logic_error("a collage is being computed");
  return session_->reassemble(params, false);
}

void set_collage_parameter(CollageRequest& request, const std::string& name, double value) {
  auto share = [&](double& field) {
    if (!(value >= 0.0 && value <= 1.0)) throw std::invalid_argument(name + " is a share between 0 and 1");
    field = value;
  };
  tools::AssemblyParams& a = request.assembly;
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
    request.match.mode = value != 0.0 ? tools::FrameMode::upright : tools::FrameMode::free;
  } else if (name == "finish") {
    request.finish = value != 0.0;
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
    case CollageTargetKind::model_file:
      if (target_file_.empty()) throw std::runtime_error("no model file chosen as the target");
      break;  // read on the worker thread: a large file takes seconds
  }
  if (target_kind_ == CollageTargetKind::model_file) ghost_.reset();
  else ghost_ = request.target;
  request.components.clear();
  for (const ComponentSummary& c : library.list())
    if (labels_[c.label] && !(target_kind_ == CollageTargetKind::component && c.id == target_component_))
      request.components.push_back(c.id);
  if (request.components.empty()) throw std::runtime_error("no elements: tick at least one label that has components");
  // Matching scores on every core by default; one is left to the UI thread,
  // whose frames (lavapipe draws on the CPU) otherwise wait behind it.
  const unsigned cores = std::thread::hardware_concurrency();
  request.match.threads = cores > 1 ? cores - 1 : 1;

  cancel_ = false;
  finished_ = false;
  {
    std::lock_guard lock(mutex_);
    stage_ = "starting";
    fraction_ = 0.0;
    result_.reset();
  }
  std::filesystem::path model_file;
  if (target_kind_ == CollageTargetKind::model_file) model_file = target_file_;
  worker_ = std::thread([this, request = std::move(request), model_file]() mutable {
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
      if (!model_file.empty()) {
        control.progress("reading " + model_file.filename().string(), 0.0);
        request.target = load_component(model_file.string(), std::nullopt, FileUnits::metres).mesh;
        f.target = request.target;
      }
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
  if (f && f->target) ghost_ = std::move(f->target);
  if (f && f->outcome) last_ = f->outcome, ++outcome_revision_;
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
  ++outcome_revision_;
  return *last_;
}

CollageOutcome CollagePanel::swap(std::size_t part, std::size_t alternative) {
  if (running()) throw std::logic_error("a collage is being computed");
  last_ = session_->swap(part, alternative);
  ++outcome_revision_;
  return *last_;
}

CollagePanel::Asked CollagePanel::build(bool* open, std::optional<std::size_t> selected_part, ComponentLibrary& library,
                                        engine::Context& gpu) {
  Asked asked;
  ImGui::SetNextWindowPos({290, 40}, ImGuiCond_FirstUseEver);
  // End() runs however the body leaves (an exception from the library included).
  const auto window = gui_scope::window("Automatic collage", open, ImGuiWindowFlags_AlwaysAutoResize);
  if (!window) return asked;

  ImGui::TextUnformatted("Target");
  int kind = int(target_kind_);
  ImGui::RadioButton("Massing", &kind, int(CollageTargetKind::massing));
  ImGui::SameLine();
  ImGui::RadioButton("Composition", &kind, int(CollageTargetKind::composition));
  ImGui::SameLine();
  ImGui::RadioButton("Component", &kind, int(CollageTargetKind::component));
  ImGui::SameLine();
  ImGui::RadioButton("Model file", &kind, int(CollageTargetKind::model_file));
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
  } else if (target_kind_ == CollageTargetKind::model_file) {
    if (ImGui::Button("Choose...")) asked.choose_model_file = true;
    ImGui::SameLine();
    ImGui::TextUnformatted(target_file_.empty() ? "(no file)" : target_file_.filename().string().c_str());
    if (!target_file_.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", target_file_.string().c_str());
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
  if (!running()) {
    NavigatedCollage navigated{last_ ? &*last_ : nullptr, outcome_revision_,
                               [this](const std::string& name) { return parameter(name); },
                               [this](const std::string& name, int direction) -> std::optional<CollageOutcome> {
                                 const auto params = stepped(name, direction);
                                 if (!params) return std::nullopt;
                                 try {
                                   return neighbour(*params);
                                 } catch (const std::logic_error&) {
                                   return std::nullopt;  // a cancelled run left no matches to re-assemble
                                 }
                               }};
    asked.navigate = navigator_.build(navigated, library, gpu);
  }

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

// --- the collage in the composer -----------------------------------------------

CollagePanel& CollageTool::panel() {
  if (!panel_) panel_ = std::make_unique<CollagePanel>(tools_.library.path());
  open_ = true;
  return *panel_;
}

void CollageTool::run() {
  CollagePanel& p = panel();
  tools::PolygonMesh mesh;
  const std::vector<InstanceId> previous_parts = parts();
  const std::set<InstanceId> previous(previous_parts.begin(), previous_parts.end());
  for (const Instance& i : tools_.doc.instances())
    if (!previous.count(i.id) || kept_.count(i.id)) mesh.append(instance_world_mesh(tools_.doc, i.id));
  p.run(std::move(mesh), tools_.library);
  tools_.report("Computing the collage...", false);
}

bool CollageTool::collect() {
  if (!panel_) return false;
  auto finished = panel_->take_finished();
  if (!finished) return false;
  if (!finished->outcome) {
    tools_.report("Collage: " + finished->error, finished->error != "cancelled");
    return true;
  }
  try {
    apply(*finished->outcome);
  } catch (const std::exception& e) {
    tools_.report(std::string("Collage: ") + e.what(), true);
  }
  return true;
}

std::vector<InstanceId> CollageTool::parts() const {
  std::vector<InstanceId> out;
  for (const auto* list : {&parts_, &earlier_})
    for (InstanceId id : *list)
      if (tools_.doc.find(id)) out.push_back(id);
  return out;
}

// Its index in the collage session's result (a part kept from an earlier run has none).
std::optional<std::size_t> CollageTool::part_index(InstanceId id) const {
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (parts_[k] == id && tools_.doc.find(id)) return k;
  return std::nullopt;
}

void CollageTool::keep(InstanceId id) {
  const auto& all = parts();
  if (std::find(all.begin(), all.end(), id) == all.end())
    throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the collage");
  kept_.insert(id);
}

void CollageTool::adjust_region(InstanceId id, bool disregard) {
  const auto index = part_index(id);
  if (!index || !panel_) throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the last collage");
  std::vector<std::size_t> keep, dropped;
  for (InstanceId k : kept_)
    if (const auto i = part_index(k)) keep.push_back(*i);
  if (disregard) dropped.push_back(*index);
  const CollageOutcome outcome = panel_->adjust_region({*index}, keep, dropped, tools_.library);
  apply(outcome, true, disregard ? "Disregard collage part" : "Adjust collage region");
}

void CollageTool::apply(const CollageOutcome& outcome, bool whole, const std::string& name) {
  // Register each component once (assets live outside the undo state).
  std::map<std::int64_t, std::pair<std::string, std::string>> asset_of;  // component -> (hash, name)
  for (const CollagePart& p : outcome.parts) {
    if (asset_of.count(p.component)) continue;
    const ComponentSummary summary = tools_.library.summary(p.component);
    ComponentAsset asset = make_component_asset(summary.name, summary.label, p.component,
                                                tools_.library.mesh(p.component),
                                                tools_.library.textures(summary.model_id));
    asset_of[p.component] = {tools_.doc.add_asset(std::move(asset)), summary.name};
  }
  // A run replaces every part not kept; a region edit the session's result,
  // which it holds whole (its kept parts included, marked).
  std::set<InstanceId> replaced;
  if (whole) {
    for (InstanceId id : parts_) replaced.insert(id);
  } else {
    for (InstanceId id : parts())
      if (!kept_.count(id)) replaced.insert(id);
  }
  const InstanceId first = tools_.doc.state().next_id;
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
  tools_.apply(command);
  if (whole) {
    for (InstanceId id : parts_) kept_.erase(id);
  } else {
    // What a run kept stays where it was, outside its result.
    earlier_.clear();
    for (InstanceId id : kept_)
      if (tools_.doc.find(id)) earlier_.push_back(id);
  }
  parts_.clear();
  for (std::size_t k = 0; k < outcome.parts.size(); ++k) {
    parts_.push_back(first + InstanceId(k));
    if (outcome.parts[k].kept) kept_.insert(first + InstanceId(k));
  }
  tools_.reframe();
  tools_.report(command.name + ": " + std::to_string(int(std::round(outcome.coverage * 100))) +
                    "% of the target covered" +
                    (outcome.snapped ? ", " + std::to_string(outcome.snapped) + " snapped" : std::string()) +
                    (outcome.reassembled_only ? " (re-assembled)" : ""),
                false);
}

void CollageTool::navigate(const std::string& name, int direction) {
  if (!panel_) throw std::runtime_error("run the collage once before stepping its parameters");
  const CollageOutcome outcome = panel_->navigate(name, direction);
  apply(outcome, false, "Collage " + name + (direction > 0 ? " up" : " down") + " (" +
                            std::to_string(outcome.parts.size()) + " parts)");
}

void CollageTool::swap(InstanceId id, std::size_t alternative) {
  const auto index = part_index(id);
  if (!index || !panel_) throw std::runtime_error("instance " + std::to_string(id) + " is not a part of the last collage");
  const CollageOutcome outcome = panel_->swap(*index, alternative);
  const CollagePart& p = outcome.parts.at(*index);
  const ComponentSummary summary = tools_.library.summary(p.component);
  const std::string hash = tools_.doc.add_asset(make_component_asset(summary.name, summary.label, p.component,
                                                                     tools_.library.mesh(p.component),
                                                                     tools_.library.textures(summary.model_id)));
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
  tools_.apply(command);
}

bool CollageTool::build(std::optional<InstanceId> selected) {
  if (!open_ || !panel_) return false;
  std::optional<std::size_t> part;
  if (selected) part = part_index(*selected);
  const CollagePanel::Asked asked = panel_->build(&open_, part, tools_.library, tools_.gpu);
  if (asked.run) run();
  if (asked.navigate) navigate(asked.navigate->first, asked.navigate->second);
  if (selected) {
    if (asked.swap_alternative) swap(*selected, *asked.swap_alternative);
    if (asked.keep) keep(*selected);
    if (asked.adjust || asked.disregard) adjust_region(*selected, asked.disregard);
  }
  return asked.choose_model_file;
}

void CollageTool::add_ghost(engine::Scene& scene, tools::Aabb& all) const {
  const tools::PolygonMesh* ghost = panel_ ? panel_->ghost() : nullptr;
  if (!ghost) return;
  const glm::vec4 colour{1.0f, 0.55f, 0.1f, 1.0f};
  if (ghost->face_count() <= 5000) {
    for (tools::PolygonMesh::Index f = 0; f < ghost->face_count(); ++f) {
      const auto corners = ghost->face(f);
      for (std::size_t k = 0; k < corners.size(); ++k) {
        scene.lines.push_back({glm::vec3(ghost->position(corners[k])), colour});
        scene.lines.push_back({glm::vec3(ghost->position(corners[(k + 1) % corners.size()])), colour});
      }
    }
  } else {
    const tools::Aabb b = ghost->bounding_box();
    auto corner = [&](int c) {
      return glm::vec3(tools::Vec3{c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z});
    };
    for (int c = 0; c < 8; ++c)
      for (int bit : {1, 2, 4})
        if (!(c & bit)) scene.lines.push_back({corner(c), colour}), scene.lines.push_back({corner(c | bit), colour});
  }
  all.extend(ghost->bounding_box());
}

}  // namespace app
