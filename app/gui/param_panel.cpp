#include "app/gui/param_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/gui/imgui_util.hpp"
#include "app/gui/number_format.hpp"
#include "control/actuator/actuation_params.hpp"

namespace pushsim::app {
namespace {

// a drag field; a label too long to fit beside it goes on a line of its own
bool dragDouble(const std::string& label, double& v, const control::ParamSpec& spec) {
  const double before = v;
  const FittedLabel fit = fitLabel(label, ImGui::CalcItemWidth());
  ImGui::SetNextItemWidth(fit.width);
  ImGui::DragScalar(fit.id.c_str(), ImGuiDataType_Double, &v, dragSpeed(v, spec.min, spec.max), &spec.min,
                    &spec.max, "%.5g", ImGuiSliderFlags_AlwaysClamp);
  return v != before;
}

void tooltip(const control::ParamSpec& spec) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::SetTooltip("%s\n[%s]  range %.4g .. %.4g%s", spec.help.c_str(),
                    spec.unit.empty() ? "-" : spec.unit.c_str(), spec.min, spec.max,
                    spec.live ? "" : "\nfixed once the run starts");
}

}  // namespace

float dragSpeed(double value, double min, double max) {
  const double range = std::isfinite(max - min) ? max - min : 1e3;
  const double scale = std::abs(value) > 1e-9 ? std::abs(value) : std::min(1.0, range);
  return static_cast<float>(std::max(1e-6, 0.01 * scale));
}

void setParamEverywhere(const std::vector<control::ParamSpec>& specs, control::ParamValues& values,
                        const std::string& key, double value) {
  const control::ParamSpec* spec = control::findParam(specs, key);
  if (spec == nullptr) throw std::invalid_argument("no parameter '" + key + "'");
  // refused, not clamped: `param R -5` once became 1e-9 without a word, and the robot jittered
  if (!(std::isfinite(value) && value >= spec->min && value <= spec->max)) {
    throw std::invalid_argument("parameter '" + key + "' must be in [" + formatNumber(spec->min, 6) + ", " +
                                formatNumber(spec->max, 6) + "]" + (spec->unit.empty() || spec->unit == "-" ? "" : " " + spec->unit) +
                                ", got " + formatNumber(value, 6));
  }
  if (spec->integer && value != std::round(value)) {
    throw std::invalid_argument("parameter '" + key + "' takes a whole number, got " + formatNumber(value, 6));
  }
  values.at(key).setConstant(value);
}

bool paramPanel(const char* id, const std::vector<control::ParamSpec>& specs,
                control::ParamValues& values, const control::Model& model) {
  bool changed = false;
  ImGui::PushID(id);
  for (const control::ParamSpec& spec : specs) {
    auto it = values.find(spec.key);
    if (it == values.end()) continue;
    Eigen::VectorXd& v = it->second;
    ImGui::PushID(spec.key.c_str());
    if (!spec.live) ImGui::BeginDisabled();
    const std::string label = spec.unit.empty() ? spec.key : spec.key + " [" + spec.unit + "]";
    if (!spec.choices.empty() && v.size() == 1) {
      const int current = static_cast<int>(v[0]);
      const char* shown = current >= 0 && current < static_cast<int>(spec.choices.size())
                              ? spec.choices[current].c_str()
                              : "?";
      const FittedLabel fit = fitLabel(label, ImGui::CalcItemWidth());
      ImGui::SetNextItemWidth(fit.width);
      if (ImGui::BeginCombo(fit.id.c_str(), shown)) {
        for (int i = 0; i < static_cast<int>(spec.choices.size()); ++i) {
          if (ImGui::Selectable(spec.choices[i].c_str(), i == current) && i != current) {
            v[0] = i;
            changed = true;
          }
        }
        ImGui::EndCombo();
      }
      tooltip(spec);
    } else if (v.size() == 1) {
      changed |= dragDouble(label, v[0], spec);
      tooltip(spec);
    } else {
      // the first entry stands for all: editing it sets every entry
      double all = v[0];
      const bool uniform = (v.array() == v[0]).all();
      const std::string all_label = label + (uniform ? " (all)" : " (all, mixed)");
      if (dragDouble(all_label, all, spec)) {
        v.setConstant(all);
        changed = true;
      }
      tooltip(spec);
      if (ImGui::TreeNode("entries", "%s: %d entries", spec.key.c_str(), static_cast<int>(v.size()))) {
        const bool per_joint = spec.shape == control::ParamSpec::Shape::PerJoint &&
                               v.size() == model.nj;
        for (Eigen::Index i = 0; i < v.size(); ++i) {
          const std::string name = per_joint ? model.joint_names[static_cast<std::size_t>(i)]
                                             : "[" + std::to_string(i) + "]";
          changed |= dragDouble(name, v[i], spec);
        }
        ImGui::TreePop();
      }
    }
    if (!spec.live) ImGui::EndDisabled();
    ImGui::PopID();
  }
  ImGui::PopID();
  return changed;
}

}  // namespace pushsim::app
