#include "app/gui/imgui_util.hpp"

#include <algorithm>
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

FittedLabel fitLabel(const std::string& label, float preferred, float min_width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  // the visible part of the label ("name##id" shows "name")
  const float label_w = ImGui::CalcTextSize(label.c_str(), nullptr, true).x;
  const float avail = ImGui::GetContentRegionAvail().x;
  const float beside = avail - style.ItemInnerSpacing.x - label_w;
  if (beside >= std::min(preferred, min_width)) return {label, std::min(preferred, beside)};
  const std::size_t hash = label.find("##");
  ImGui::TextWrapped("%s", label.substr(0, hash).c_str());
  return {"##" + label, avail};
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
