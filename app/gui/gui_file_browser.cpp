#include "gui_file_browser.hpp"

#include <imgui.h>

#include "gui_imgui_scope.hpp"
#include "tools/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace app {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

void set_field(std::array<char, 1024>& field, const std::string& text) {
  field.fill('\0');
  std::copy_n(text.begin(), std::min(text.size(), field.size() - 1), field.begin());
}

}  // namespace

std::vector<FolderEntry> list_folder(const std::filesystem::path& folder, std::span<const std::string> extensions) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw std::runtime_error(folder.string() + ": cannot list the folder (" + ec.message() + ")");
  std::vector<FolderEntry> out;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) throw std::runtime_error(folder.string() + ": cannot list the folder (" + ec.message() + ")");
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    // Follows links: a link to a folder is entered like one.
    const bool is_folder = it->is_directory(type_ec);
    if (type_ec) continue;  // a dangling link, or one we may not examine
    if (!is_folder) {
      if (!it->is_regular_file(type_ec) || type_ec) continue;
      if (!extensions.empty() &&
          std::find(extensions.begin(), extensions.end(), lower(it->path().extension().string())) == extensions.end())
        continue;
    }
    out.push_back({name, is_folder});
  }
  std::sort(out.begin(), out.end(), [](const FolderEntry& a, const FolderEntry& b) {
    if (a.is_folder != b.is_folder) return a.is_folder;
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  });
  return out;
}

void FileBrowser::show(const std::filesystem::path& folder, const std::string& name,
                       std::vector<std::string> extensions) {
  extensions_ = std::move(extensions);
  set_field(field_, name);
  enter(folder);
}

void FileBrowser::enter(const std::filesystem::path& folder) {
  marked_folder_.clear();
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(folder.empty() ? "." : folder, ec);
  folder_ = (ec ? folder : absolute).lexically_normal();
  // "/a/b/" and "/a/b" are one folder; without the slash, parent_path() goes up.
  if (folder_.has_relative_path() && !folder_.has_filename()) folder_ = folder_.parent_path();
  try {
    entries_ = list_folder(folder_, extensions_);
    error_.clear();
  } catch (const std::exception& e) {
    entries_.clear();
    error_ = e.what();
  }
}

void FileBrowser::pick(const std::string& name) {
  if (name == "..") {
    enter(folder_.parent_path());
    return;
  }
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const FolderEntry& e) { return e.name == name; });
  if (it == entries_.end()) throw std::runtime_error("no '" + name + "' in " + folder_.string());
  if (it->is_folder) enter(folder_ / name);
  else set_field(field_, name);
}

std::filesystem::path FileBrowser::chosen() const {
  const std::filesystem::path typed(field_.data());
  if (typed.empty()) return {};
  return typed.is_absolute() ? typed : folder_ / typed;
}

bool FileBrowser::build(float width, float listing_height) {
  bool chose = false;
  if (ImGui::Button("Up")) pick("..");
  ImGui::SameLine();
  ImGui::TextUnformatted(folder_.string().c_str());
  if (const auto listing = gui_scope::child("##listing", {width, listing_height}, true)) {
    if (!error_.empty()) ImGui::TextColored({1, 0.3f, 0.2f, 1}, "%s", error_.c_str());
    else if (entries_.empty()) ImGui::TextDisabled("(no matching files here)");
    // As in any file dialog: a click marks an entry (a file's name goes into
    // the field), a double click opens it (a folder is entered, a file is the
    // choice). Entering changes entries_, so it waits for the loop's end.
    const FolderEntry* clicked = nullptr;
    bool double_clicked = false;
    const std::string in_field = field_.data();
    for (const FolderEntry& e : entries_) {
      const std::string shown = e.is_folder ? e.name + "/" : e.name;
      const bool marked = e.is_folder ? e.name == marked_folder_ : e.name == in_field;
      if (ImGui::Selectable(shown.c_str(), marked, ImGuiSelectableFlags_AllowDoubleClick)) {
        clicked = &e;
        double_clicked = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      }
    }
    if (clicked && clicked->is_folder) {
      if (double_clicked) pick(clicked->name);
      else marked_folder_ = clicked->name;
    } else if (clicked) {
      pick(clicked->name);
      chose = double_clicked;
    }
  }
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputText("##path", field_.data(), field_.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
    // A folder typed in is entered; anything else is the choice.
    std::error_code ec;
    const std::filesystem::path p = chosen();
    if (!p.empty() && std::filesystem::is_directory(p, ec)) {
      set_field(field_, "");
      enter(p);
    } else {
      chose = !p.empty();
    }
  }
  return chose;
}

// --- the file panel ------------------------------------------------------------

void FilePanel::show(const std::string& purpose, const std::filesystem::path& folder,
                     const std::optional<std::filesystem::path>& document) {
  if (purpose != "open" && purpose != "save" && purpose != "export" && purpose != "collage-target")
    throw std::invalid_argument("no file panel for '" + purpose + "' (open, save, export or collage-target)");
  purpose_ = purpose;
  open_popup_ = true;
  std::string name;
  if (purpose == "save") name = document ? document->filename().string() : "untitled.archcollage";
  if (purpose == "export") name = (document ? document->stem().string() : std::string("untitled")) + ".glb";
  browser_.show(folder, name,
                purpose == "export"           ? std::vector<std::string>{".glb", ".obj"}
                : purpose == "collage-target" ? tools::import_extensions()
                                              : std::vector<std::string>{".archcollage"});
}

void FilePanel::confirm(const CarryOut& carry_out, const Report& report) {
  try {
    const std::filesystem::path p = browser_.chosen();
    if (p.empty()) throw std::runtime_error("no file named: pick one in the list or type its name");
    carry_out(purpose_, p);
    close_popup_ = true;
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

FilePanel::Pending FilePanel::answer_discard(bool discard) {
  close_discard_popup_ = true;
  const Pending what = take_pending();
  return discard ? what : Pending::none;
}

namespace {

std::optional<bool> build_recovery_question(const RecoverableWork* offered) {
  std::optional<bool> recover;
  if (offered && !ImGui::IsPopupOpen("Recover unsaved work")) ImGui::OpenPopup("Recover unsaved work");
  const auto popup = gui_scope::popup_modal("Recover unsaved work");
  if (!popup) return recover;
  if (!offered) {
    ImGui::CloseCurrentPopup();
    return recover;
  }
  ImGui::Text("The composer did not close normally last time. Unsaved work was kept:");
  ImGui::Text("%zu parts%s%s", offered->instances, offered->document ? ", of " : "",
              offered->document ? offered->document->filename().string().c_str() : "");
  if (ImGui::Button("Recover")) recover = true;
  ImGui::SameLine();
  if (ImGui::Button("Discard it")) recover = false;
  return recover;
}

}  // namespace

FilePanel::Asked FilePanel::build(const std::string& status, bool status_error, const RecoverableWork* offered) {
  Asked asked;
  asked.recover = build_recovery_question(offered);
  if (ask_discard_) {
    ImGui::OpenPopup("Unsaved changes");
    ask_discard_ = false;
  }
  if (const auto popup = gui_scope::popup_modal("Unsaved changes")) {
    ImGui::TextUnformatted("The composition has unsaved changes. Discard them?");
    if (ImGui::Button("Discard")) asked.discard = true;
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) asked.discard = false;
    if (close_discard_popup_) ImGui::CloseCurrentPopup();
    close_discard_popup_ = false;
  }
  if (open_popup_) {
    ImGui::OpenPopup("File");
    open_popup_ = false;
  }
  if (const auto popup = gui_scope::popup_modal("File")) {
    const char* what = purpose_ == "open"     ? "Open composition (.archcollage)"
                       : purpose_ == "export" ? "Export as (.glb or .obj)"
                       : purpose_ == "collage-target" ? "Model file as the collage's target"
                                              : "Save composition as (.archcollage)";
    ImGui::TextUnformatted(what);
    if (browser_.build(480.0f, 240.0f) | ImGui::Button("OK")) asked.confirm = true;  // |: the button is drawn either way
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) close_popup_ = true;
    if (status_error) ImGui::TextColored({1, 0.3f, 0.2f, 1}, "%s", status.c_str());
    if (close_popup_) {
      ImGui::CloseCurrentPopup();
      last_folder_ = browser_.folder();
      purpose_.clear();
      close_popup_ = false;
    }
  }
  return asked;
}

}  // namespace app
