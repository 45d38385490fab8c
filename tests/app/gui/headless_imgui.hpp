#pragma once
// Dear ImGui without a window or GL: a context with a built font atlas and a display size, so
// that widgets lay out and windows measure their contents as in the app. Nothing is drawn;
// the tests read ImGui's own records (window content sizes, the popup stack, draw lists).
#include <imgui.h>
#include <imgui_internal.h>

#include <string>

namespace pushsim::testing {

class HeadlessImGui {
 public:
  HeadlessImGui(float width, float height) : ctx_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(width, height);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0;
    int h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;  // as the app (gui_app.cpp)
  }
  ~HeadlessImGui() { ImGui::DestroyContext(ctx_); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;

  void newFrame() { ImGui::NewFrame(); }
  void endFrame() { ImGui::Render(); }

  /// The window whose name (or "###id" part) is `name`, or nullptr.
  static ImGuiWindow* window(const std::string& name) { return ImGui::FindWindowByName(name.c_str()); }

  /// Opens the collapsing header `label` of `window` from its next frame on (as a click would).
  static void openHeader(ImGuiWindow* window, const char* label) {
    window->StateStorage.SetInt(window->GetID(label), 1);
  }

  /// How far the widest item of the window's last frame reaches past its content region [px];
  /// <= 0 when everything fits.
  static float overflow(const ImGuiWindow* window) {
    return window->ContentSize.x - window->ContentRegionRect.GetWidth();
  }

 private:
  ImGuiContext* ctx_;
};

}  // namespace pushsim::testing
