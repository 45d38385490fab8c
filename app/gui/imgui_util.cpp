#include "app/gui/imgui_util.hpp"

#include <cstdarg>

namespace pushsim::app {

bool sameLineIfFits(float width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  // the right end of the last item, in window coordinates, and the content region's right edge
  const float last_right = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
  const float right = ImGui::GetWindowContentRegionMax().x;
  if (last_right + style.ItemSpacing.x + width <= right) {
    ImGui::SameLine();
    return true;
  }
  return false;
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

float smallButtonWidth(const char* label) { return buttonWidth(label); }

float checkboxWidth(const char* label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

void textWrappedColored(const ImVec4& color, const char* format, ...) {
  va_list args;
  va_start(args, format);
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextV(format, args);
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  va_end(args);
}

}  // namespace pushsim::app
