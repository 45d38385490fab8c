#pragma once
// Small ImGui layout helpers shared by the panels, so that labels and messages fit their
// windows instead of running off the right edge.
#include <imgui.h>

#include <string>

namespace pushsim::app {

/// Call between two items: continues the line if `width` [px] more fits before the window's
/// right edge (with the item spacing), else leaves the next item to start a new line.
/// @returns whether the line continues.
bool sameLineIfFits(float width);

/// The width of a button with this label [px], as ImGui::Button sizes it.
float buttonWidth(const char* label);
/// The same for ImGui::SmallButton (no vertical padding, the same horizontal padding).
float smallButtonWidth(const char* label);

/// The width of a checkbox with this label [px]: the box, the inner spacing, the label.
float checkboxWidth(const char* label);

/// A widget whose label sits on its right: the width it gets so that the label fits beside it
/// (`preferred`, shrunk to no less than `min_width` [px]). When even that does not fit, the
/// label is drawn now as a line of its own (wrapped) and the widget takes the full width with
/// its label hidden. Use `id` as the widget's label and `width` as its item width.
struct FittedLabel {
  std::string id;
  float width = 0.0f;
};
FittedLabel fitLabel(const std::string& label, float preferred, float min_width = 80.0f);

/// Text in `color`, wrapped at the window's right edge (TextColored does not wrap).
void textWrappedColored(const ImVec4& color, const char* format, ...) IM_FMTARGS(2);

}  // namespace pushsim::app
