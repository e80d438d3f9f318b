// Dear ImGui's paired calls as scope guards (app/gui/gui_imgui_scope.hpp):
// an exception thrown between an opener and its closer leaves ImGui's stacks
// as they were before the opener, so the frame ends and the next one starts
// as usual. The stacks are read from ImGui's own state (imgui_internal.h).
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <stdexcept>

#include "gui_imgui_scope.hpp"

namespace {

// A bare ImGui context (no window, no GPU): enough to open and close scopes.
class ImGuiFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {800.0f, 600.0f};
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(); }

  struct Stacks {
    int windows, colours, groups, popups, disabled, ids;
    bool operator==(const Stacks&) const = default;
  };
  static Stacks stacks() {
    const ImGuiContext& g = *GImGui;
    return {g.CurrentWindowStack.Size, g.ColorStack.Size, g.GroupStack.Size, g.BeginPopupStack.Size,
            g.DisabledStackSize, g.CurrentWindow ? g.CurrentWindow->IDStack.Size : 0};
  }
};

TEST_F(ImGuiFrames, AThrowInsideNestedScopesLeavesTheStacksAsBefore) {
  for (int frame = 0; frame < 3; ++frame) {
    ImGui::NewFrame();
    const Stacks before = stacks();
    try {
      const auto window = app::gui_scope::window("panel");
      const auto child = app::gui_scope::child("list", {100, 100}, true);
      const auto group = app::gui_scope::group();
      const auto id = app::gui_scope::id(7);
      const auto colour = app::gui_scope::text_colour({1, 0, 0, 1});
      const auto disabled = app::gui_scope::disabled(true);
      if (const auto tabs = app::gui_scope::tab_bar("tabs"))
        if (const auto tab = app::gui_scope::tab_item("first")) {
          EXPECT_GT(stacks().windows, before.windows);
          throw std::runtime_error("an action failed");
        }
      ADD_FAILURE() << "the tab bar was not shown";
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(stacks(), before) << "frame " << frame;
    ImGui::Render();  // ends the frame: it would assert on a missing End()
  }
}

TEST_F(ImGuiFrames, ScopesThatNeedNoCloserWhenNotShownCloseNothing) {
  ImGui::NewFrame();
  const Stacks before = stacks();
  {
    // Not open: BeginPopupModal returns false and must not be ended.
    const auto popup = app::gui_scope::popup_modal("never opened");
    EXPECT_FALSE(popup);
    const auto colour = app::gui_scope::text_colour({1, 0, 0, 1}, false);
    EXPECT_EQ(stacks(), before);
  }
  EXPECT_EQ(stacks(), before);
  ImGui::Render();
}

// The check above can fail: without a guard, the same throw leaves the window open.
TEST_F(ImGuiFrames, WithoutAGuardAThrowLeavesTheWindowOpen) {
  ImGui::NewFrame();
  const Stacks before = stacks();
  try {
    ImGui::Begin("panel");
    throw std::runtime_error("an action failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(stacks().windows, before.windows + 1);
  ImGui::End();  // what the guard does, so the frame can end
  EXPECT_EQ(stacks(), before);
  ImGui::Render();
}

}  // namespace
