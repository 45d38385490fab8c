#include "app/gui/gui_panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes combo boxes

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/gui/gait_edit.hpp"
#include "app/gui/imgui_util.hpp"
#include "app/gui/number_format.hpp"
#include "app/gui/param_panel.hpp"
#include "control/actuator/actuation_params.hpp"
#include "app/gui/plot_signals.hpp"
#include "app/gui/plot_widget.hpp"

namespace pushsim::app {
namespace {

constexpr float kLeftWidth = 360.0f;
constexpr float kRightWidth = 430.0f;
constexpr float kMargin = 6.0f;

// the order of plotChannelSelection(): the references come last, when there are any
enum Series { ComX, ZmpX, ComY, ZmpY, FnLeftFoot, FnRightFoot, FnLeftHand, FnRightHand, Push,
              TauDesired, TauApplied, SeriesCount,
              ComRefX = SeriesCount, ComRefY, ZmpRefX, ZmpRefY, SeriesWithReferences,
              MpcSlack = SeriesWithReferences, ControllerTime, SeriesWithMpc };

// the left column: the simulation window, the gait window of a walking controller, the
// controller window; as shares of the height (the view in the middle stays clear)
bool hasGaitWindow(const SimSnapshot& s) { return s.walk.has_value() && s.controller_type == "walking_lqr"; }
struct LeftColumn {
  float sim = 0.5f, gait = 0.0f;  // shares of the height; the controller window takes the rest
};
LeftColumn leftColumn(const SimSnapshot& s) {
  return hasGaitWindow(s) ? LeftColumn{0.40f, 0.30f} : LeftColumn{0.5f, 0.0f};
}

const char* speedLabel(double s) {
  static char buf[32];
  if (s <= 0.0) return "max";
  std::snprintf(buf, sizeof(buf), "%gx", s);
  return buf;
}

bool inputPath(const char* label, std::string& path) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%s", path.c_str());
  const bool changed = ImGui::InputText(label, buf, sizeof(buf));
  if (changed) path = buf;
  return changed;
}

void simulationWindow(GuiState& st, GuiActions& act, int height) {
  const SimSnapshot& s = *st.snapshot;
  ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, leftColumn(s).sim * height), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("pushsim")) {
    ImGui::End();
    return;
  }
  // scenario
  const std::string current = std::filesystem::path(s.scenario_path).filename().string();
  const char* preview = st.scenario_index >= 0 && st.scenario_index < static_cast<int>(st.scenario_files.size())
                            ? st.scenario_files[st.scenario_index].c_str()
                            : current.c_str();
  ImGui::SetNextItemWidth(-70.0f);
  if (ImGui::BeginCombo("##scenario", std::filesystem::path(preview).filename().c_str())) {
    for (int i = 0; i < static_cast<int>(st.scenario_files.size()); ++i) {
      const std::string name = std::filesystem::path(st.scenario_files[i]).filename().string();
      if (ImGui::Selectable(name.c_str(), i == st.scenario_index)) st.scenario_index = i;
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Open") && st.scenario_index >= 0) act.open(st.scenario_files[st.scenario_index]);
  // wrapped: a walking controller's state with the hand's ("on the right foot, hand reaching")
  // runs past the column
  ImGui::TextWrapped("%s  (%s%s%s)", s.scenario_name.c_str(), s.controller_type.c_str(),
                     s.controller_state.empty() ? "" : ": ", s.controller_state.c_str());

  // transport
  if (ImGui::Button(s.running ? "Pause" : "Play", ImVec2(60, 0))) act.setRunning(!s.running);
  ImGui::SameLine();
  if (ImGui::Button("Step")) act.step(1);
  ImGui::SameLine();
  if (ImGui::Button("Step 10 ms")) act.step(std::max(1, static_cast<int>(std::lround(0.01 / s.dt))));
  ImGui::SameLine();
  if (ImGui::Button("Reset")) act.reset();
  ImGui::SetNextItemWidth(110.0f);
  if (ImGui::BeginCombo("speed", speedLabel(st.speed))) {
    for (const double c : speedChoices()) {
      if (ImGui::Selectable(speedLabel(c), c == st.speed)) {
        st.speed = c;
        act.setSpeed(c);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::Text("RTF %.2f", s.real_time_factor);
  ImGui::Text("t = %.3f s  (scenario %.1f s)  ticks %ld", s.t, s.scenario_duration, s.ticks);
  ImGui::Text("%.0f fps, frame %.1f ms, physics load %.0f %%", st.fps, st.frame_ms,
              100.0 * s.physics_load);
  // wrapped: a fall's reason names a body and can be longer than the panel is wide
  if (s.status == RunStatus::Fell) {
    textWrappedColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "FELL: %s (Reset to start over)",
                       s.fall_reason.c_str());
  } else if (s.status == RunStatus::NumericalFailure) {
    textWrappedColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "numerical failure");
  } else if (s.status == RunStatus::EventFailed) {
    textWrappedColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "a scenario event failed (Reset to start over)");
  } else if (!s.fall_reason.empty()) {
    textWrappedColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "fell: %s", s.fall_reason.c_str());
  }

  // recording
  ImGui::Separator();
  ImGui::Text("recorded: %d pushes, %d changes", s.pushes_recorded, s.events_recorded);
  if (ImGui::Button("Save session")) act.saveSession(st.session_path);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  inputPath("##session", st.session_path);
  if (ImGui::Button("Save parameters")) act.saveParams(st.params_path);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  inputPath("##params", st.params_path);

  // pushing
  if (ImGui::CollapsingHeader("Push", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("Press on the robot and drag away to aim (Shift: aim up/down too), release "
                       "to push. W/A/S/D or arrows: front/left/back/right at %.0f N.", st.push.force);
    ImGui::Checkbox("force from drag length", &st.push.force_from_drag);
    ImGui::SetNextItemWidth(80.0f);
    ImGui::DragScalar("force [N]", ImGuiDataType_Double, &st.push.force, 1.0f, nullptr, nullptr, "%.0f");
    st.push.force = std::clamp(st.push.force, 0.0, st.push.max_force);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70.0f);
    const double dmin = 0.001;
    const double dmax = 2.0;
    ImGui::DragScalar("duration [s]", ImGuiDataType_Double, &st.push.duration, 0.002f, &dmin, &dmax, "%.3f",
                      ImGuiSliderFlags_AlwaysClamp);
    ImGui::SetNextItemWidth(160.0f);
    if (s.model && ImGui::BeginCombo("preset push link", st.push.preset_link.c_str())) {
      for (const control::Geometry& g : s.model->collisions) {
        if (ImGui::Selectable(g.link.c_str(), g.link == st.push.preset_link)) st.push.preset_link = g.link;
      }
      ImGui::EndCombo();
    }
    if (st.aim && st.aim->f_W) {
      ImGui::Text("aiming at %s: %.0f N", st.aim->link.c_str(), st.aim->f_W->norm());
    }
  }

  // view
  if (ImGui::CollapsingHeader("View")) {
    if (ImGui::Button("Side (1)")) act.cameraPreset(engine::CameraPreset::Side);
    sameLineIfFits(buttonWidth("Front (2)"));
    if (ImGui::Button("Front (2)")) act.cameraPreset(engine::CameraPreset::Front);
    sameLineIfFits(buttonWidth("Follow (3)"));
    if (ImGui::Button("Follow (3)")) act.cameraPreset(engine::CameraPreset::FollowCom);
    sameLineIfFits(buttonWidth("Free (4)"));
    if (ImGui::Button("Free (4)")) act.cameraPreset(engine::CameraPreset::Free);
    ImGui::Checkbox("follow the CoM", &st.view.follow_com);
    ImGui::SetNextItemWidth(120.0f);
    const double fmin = 10.0;
    const double fmax = 100.0;
    ImGui::DragScalar("fov [deg]", ImGuiDataType_Double, &st.view.fovy_deg, 0.2f, &fmin, &fmax, "%.0f",
                      ImGuiSliderFlags_AlwaysClamp);
    ImGui::TextWrapped("left drag: orbit, right/middle drag: pan, wheel: zoom");
    // the overlays' toggles flow in lines as the width allows
    bool changed = false;
    SceneOverlays& o = st.overlays;
    const std::pair<const char*, bool*> toggles[] = {
        {"robot", &o.robot},           {"wall", &o.wall},
        {"candidates", &o.candidates}, {"push arrows", &o.push_arrows},
        {"contact arrows", &o.contact_arrows}, {"CoM", &o.com},
        {"ZMP, CoP", &o.zmp},          {"support polygon", &o.support_polygon},
        {"plan", &o.plan},             {"text", &o.text}};
    for (std::size_t i = 0; i < std::size(toggles); ++i) {
      if (i > 0) sameLineIfFits(checkboxWidth(toggles[i].first));
      changed |= ImGui::Checkbox(toggles[i].first, toggles[i].second);
    }
    if (changed) act.viewChanged();
    ImGui::Checkbox("plots window (P)", &st.show_plots);
    sameLineIfFits(checkboxWidth("large gains window (G)"));
    ImGui::Checkbox("large gains window (G)", &st.show_gains);
  }

  // messages
  ImGui::Separator();
  for (const std::string& m : st.messages) ImGui::TextWrapped("%s", m.c_str());
  ImGui::End();
}

void controllerWindow(GuiState& st, GuiActions& act, int height) {
  const SimSnapshot& s = *st.snapshot;
  const LeftColumn column = leftColumn(s);
  const float top = (column.sim + column.gait) * height + 2.0f * kMargin;
  ImGui::SetNextWindowPos(ImVec2(kMargin, top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, height - top - kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  const std::string title = "Controller: " + s.controller_type + "###controller";
  if (!ImGui::Begin(title.c_str())) {
    ImGui::End();
    return;
  }
  ImGui::PushItemWidth(150.0f);
  const TunerStatus tuner = act.tuner();
  if (tuner.busy) {
    textWrappedColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "preparing the change in the background...");
  } else if (!tuner.error.empty()) {
    textWrappedColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "rejected: %s", tuner.error.c_str());
  } else if (tuner.last_done > 0) {
    ImGui::TextWrapped("last change prepared in %s, applied live",
                       formatQuantity(1e3 * tuner.last_seconds, "ms").c_str());
  } else {
    ImGui::TextWrapped("changes apply live and are recorded in the session");
  }
  if (s.model && paramPanel("controller", s.controller_specs, st.edit_params, *s.model)) {
    act.paramsEdited();
  }
  if (s.gains && ImGui::CollapsingHeader("Gain matrix K", ImGuiTreeNodeFlags_DefaultOpen)) {
    const GainMatrix& g = *s.gains;
    // the title names the gain set and can fill the line: the controls follow where they fit
    ImGui::TextWrapped("%s: %d x %d", g.title.c_str(), static_cast<int>(g.K.rows()),
                       static_cast<int>(g.K.cols()));
    sameLineIfFits(checkboxWidth("log"));
    ImGui::Checkbox("log", &st.heatmap.log_scale);
    sameLineIfFits(smallButtonWidth("larger (G)"));
    if (ImGui::SmallButton("larger (G)")) st.show_gains = !st.show_gains;
    heatmap("K_small", g.K, g.rows, g.cols, g.row_breaks, g.col_breaks, st.heatmap);
  }
  if (s.model && !s.actuation_specs.empty() &&
      ImGui::CollapsingHeader("Torque loop and sensing (thesis ch. 2)")) {
    const control::ParamValues before = st.edit_actuation;
    if (paramPanel("actuation", s.actuation_specs, st.edit_actuation, *s.model)) {
      if (st.edit_actuation.at("loop") != before.at("loop") ||
          st.edit_actuation.at("sensing") != before.at("sensing")) {
        control::adoptChoiceDefaults(before, st.edit_actuation, s.model->nj);
      }
      act.actuationEdited();
    }
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void plotsWindow(GuiState& st, GuiActions& act, int width, int height) {
  if (!st.show_plots) return;
  const SimSnapshot& s = *st.snapshot;
  ImGui::SetNextWindowPos(ImVec2(width - kRightWidth - kMargin, kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, height - 2.0f * kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("Plots", &st.show_plots)) {
    ImGui::End();
    return;
  }
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::SliderFloat("window [s]", &st.plot_window, 1.0f, 10.0f, "%.0f")) act.viewChanged();
  const PlotSeries& p = s.plots;
  if (p.values.size() != SeriesCount && p.values.size() != SeriesWithReferences &&
      p.values.size() != SeriesWithMpc) {
    ImGui::TextUnformatted("waiting for data...");
    ImGui::End();
    return;
  }
  // a controller with CoM and ZMP references (walking) has them drawn beside the measured
  const bool refs = p.values.size() >= SeriesWithReferences;
  // the footstep MPC's ZMP slack (eq. 5.10), when the controller plans with it
  const bool mpc = p.values.size() == SeriesWithMpc;
  // five plots (seven with the MPC) share the height left, each under a title line and its
  // legend (two rows at most in this width)
  const int plots = mpc ? 7 : 5;
  const float per_plot = 3.0f * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
  const float h = std::max(60.0f, (ImGui::GetContentRegionAvail().y - plots * per_plot - 30.0f) / plots);
  PlotStyle style;
  style.height = h;
  style.window = st.plot_window;
  const ImU32 yellow = IM_COL32(255, 210, 40, 255);
  const ImU32 red = IM_COL32(240, 70, 60, 255);
  const ImU32 blue = IM_COL32(70, 150, 255, 255);
  const ImU32 cyan = IM_COL32(60, 220, 220, 255);
  const ImU32 green = IM_COL32(90, 220, 90, 255);
  const ImU32 magenta = IM_COL32(240, 90, 200, 255);
  style.unit = "m";
  // without ground contact (after a fall, in flight) there is no ZMP: the legend says so
  const ImU32 pale_yellow = IM_COL32(255, 240, 170, 200);
  const ImU32 orange = IM_COL32(255, 150, 60, 230);
  auto comZmp = [&](Series com, Series zmp, Series com_ref, Series zmp_ref) {
    std::vector<PlotLine> lines = {{"CoM", &p.values[com], yellow}, {"ZMP", &p.values[zmp], red, "no contact"}};
    if (refs) {
      lines.push_back({"CoM ref", &p.values[com_ref], pale_yellow});
      lines.push_back({"ZMP ref", &p.values[zmp_ref], orange});
    }
    return lines;
  };
  ImGui::TextUnformatted(refs ? "CoM and ZMP vs their references, x (forward)" : "CoM vs ZMP, x (forward)");
  plotLines("x", p.t, comZmp(ComX, ZmpX, ComRefX, ZmpRefX), style);
  ImGui::TextUnformatted(refs ? "CoM and ZMP vs their references, y (left)" : "CoM vs ZMP, y (left)");
  plotLines("y", p.t, comZmp(ComY, ZmpY, ComRefY, ZmpRefY), style);
  style.unit = "N";
  style.include_zero = true;
  ImGui::TextUnformatted("normal contact forces");
  plotLines("fn", p.t,
            {{"l foot", &p.values[FnLeftFoot], blue}, {"r foot", &p.values[FnRightFoot], cyan},
             {"l hand", &p.values[FnLeftHand], green}, {"r hand", &p.values[FnRightHand], magenta}},
            style);
  ImGui::TextUnformatted("push force");
  plotLines("push", p.t, {{"|f|", &p.values[Push], red}}, style);
  if (mpc) {
    style.unit = "m";
    ImGui::TextUnformatted("MPC: ZMP slack, what the steps cannot do (eq. 5.10)");
    plotLines("slack", p.t, {{"max |S|", &p.values[MpcSlack], magenta}}, style);
    style.unit = "ms";
    ImGui::TextUnformatted("controller time per tick (the peaks: the MPC's solves)");
    plotLines("solve", p.t, {{"step", &p.values[ControllerTime], cyan}}, style);
  }
  style.unit = "N m";
  style.include_zero = false;
  if (s.model) {
    const int nj = s.model->nj;
    st.torque_joint = std::clamp(st.torque_joint, 0, nj - 1);
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::BeginCombo("joint torque", s.model->joint_names[st.torque_joint].c_str())) {
      for (int j = 0; j < nj; ++j) {
        if (ImGui::Selectable(s.model->joint_names[j].c_str(), j == st.torque_joint)) {
          st.torque_joint = j;
          act.viewChanged();
        }
      }
      ImGui::EndCombo();
    }
  }
  plotLines("tau", p.t, {{"desired", &p.values[TauDesired], yellow}, {"applied", &p.values[TauApplied], green}},
            style);
  ImGui::End();
}

// "left_single_support" -> "left single support"
std::string spaced(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

bool dragSeconds(const char* label, double& v, double min, double max) {
  const double before = v;
  ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.005f, &min, &max, "%.3g", ImGuiSliderFlags_AlwaysClamp);
  return v != before;
}

bool dragMetres(const char* label, double& v, double min, double max) {
  const double before = v;
  ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.002f, &min, &max, "%.3g", ImGuiSliderFlags_AlwaysClamp);
  return v != before;
}

// the gait fields of the panel; @returns whether one changed
bool gaitFields(control::GaitDef& g) {
  using control::GaitPattern;
  bool changed = false;
  // the generated walks; an explicit list comes only from a scenario file
  static const GaitPattern patterns[] = {GaitPattern::InPlace,       GaitPattern::Forward,
                                         GaitPattern::Backward,      GaitPattern::SidewaysLeft,
                                         GaitPattern::SidewaysRight, GaitPattern::TurnLeft,
                                         GaitPattern::TurnRight};
  if (ImGui::BeginCombo("pattern", control::toString(g.pattern))) {
    for (const GaitPattern p : patterns) {
      if (ImGui::Selectable(control::toString(p), p == g.pattern) && p != g.pattern) {
        setGaitPattern(g, p);
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  const bool list = g.pattern == GaitPattern::List;
  const bool takes_length = g.pattern == GaitPattern::Forward || g.pattern == GaitPattern::Backward ||
                            g.pattern == GaitPattern::SidewaysLeft || g.pattern == GaitPattern::SidewaysRight;
  const bool turning = g.pattern == GaitPattern::TurnLeft || g.pattern == GaitPattern::TurnRight;
  if (list) {
    ImGui::TextWrapped("the scenario's list of %d steps (pick a pattern to walk another way)",
                       static_cast<int>(g.list.size()));
  } else {
    int steps = control::gaitStepCount(g);
    if (ImGui::DragInt("steps", &steps, 0.1f, 1, 1000, "%d", ImGuiSliderFlags_AlwaysClamp)) {
      g.steps = steps;
      g.distance.reset();  // a count replaces a distance
      changed = true;
    }
    if (g.distance && ImGui::IsItemHovered()) {
      ImGui::SetTooltip("from the distance %s; editing the count replaces it",
                        formatQuantity(*g.distance, "m").c_str());
    }
  }
  changed |= dragSeconds("single_support [s]", g.single_support, 0.05, 10.0);
  changed |= dragSeconds("double_support [s]", g.double_support, 0.0, 10.0);
  if (takes_length) changed |= dragMetres("step_length [m]", g.step_length, 0.005, 1.0);
  if (turning) changed |= dragMetres("turn [rad]", g.turn, 0.01, 3.0);
  if (!list && g.pattern != GaitPattern::InPlace) {
    // step_width is optional: by default the width the feet stand at
    bool automatic = !g.step_width.has_value();
    if (ImGui::Checkbox("width of the stance", &automatic)) {
      if (automatic) g.step_width.reset();
      else g.step_width = 0.2;
      changed = true;
    }
    if (!automatic) changed |= dragMetres("step_width [m]", *g.step_width, 0.05, 1.0);
  }
  return changed;
}

// only for a walking controller: where the walk is, and its gait, edited live
void gaitWindow(GuiState& st, GuiActions& act, int height) {
  const SimSnapshot& s = *st.snapshot;
  if (!hasGaitWindow(s)) return;
  const SimSnapshot::WalkStatus& w = *s.walk;
  // in the left column, between the simulation and the controller windows
  const LeftColumn column = leftColumn(s);
  ImGui::SetNextWindowPos(ImVec2(kMargin, column.sim * height + kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, column.gait * height), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("Gait")) {
    ImGui::End();
    return;
  }
  // the walk now: its phase, the step of the plan, and how late the plan's clock runs
  std::string where = spaced(w.phase);
  if (w.steps_planned > 0) {
    const int step = std::clamp(w.current_step, 0, w.steps_planned - 1);
    where += ", step " + std::to_string(step + 1) + " of " + std::to_string(w.steps_planned);
  }
  ImGui::TextWrapped("%s%s", where.c_str(), w.walking ? "" : " (standing)");
  std::string counts = std::to_string(w.steps_landed) + " landed";
  if (w.plan_delay > 1e-3) counts += ", the plan " + formatQuantity(w.plan_delay, "s") + " late";
  if (w.replans > 0) counts += ", replanned " + std::to_string(w.replans) + "x";
  ImGui::TextWrapped("%s", counts.c_str());
  // what the MPC and the hand decide, live (thesis Alg. 1): push the robot towards the wall
  if (s.decisions) {
    const DecisionStatus& d = *s.decisions;
    ImGui::TextWrapped("%s", mpcDecisionText(d).c_str());
    if (const std::string t = timingDecisionText(d); !t.empty()) ImGui::TextWrapped("%s", t.c_str());
    if (const std::string h = handDecisionText(d); !h.empty()) {
      const bool busy = d.hand_phase != "idle";
      if (busy) {
        textWrappedColored(ImVec4(0.4f, 1.0f, 0.5f, 1.0f), "%s", h.c_str());
      } else {
        ImGui::TextWrapped("%s", h.c_str());
      }
    }
  }

  // the gait: edited here; Start walks it from standing, Apply hands it to the walk
  ImGui::Separator();
  ImGui::PushItemWidth(110.0f);
  if (gaitFields(st.edit_gait)) st.gait_edited = true;
  ImGui::PopItemWidth();
  // only a valid gait is sent: its problems are listed instead
  const std::vector<control::DefProblem> problems = control::gaitDefProblems(st.edit_gait);
  for (const control::DefProblem& p : problems) {
    textWrappedColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s: %s", p.field.c_str(), p.message.c_str());
  }
  const bool can_start = !w.walking && problems.empty();
  const bool can_apply = w.walking && st.gait_edited && problems.empty();
  if (!can_start) ImGui::BeginDisabled();
  if (ImGui::Button("Start walking")) act.setGait(st.edit_gait);
  if (!can_start) ImGui::EndDisabled();
  sameLineIfFits(buttonWidth("Stop walking"));
  if (!w.walking) ImGui::BeginDisabled();
  if (ImGui::Button("Stop walking")) act.stopWalking();
  if (!w.walking) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("the steps inside the ZMP preview's horizon stay, then the other foot closes the stance");
  }
  sameLineIfFits(buttonWidth("Apply"));
  if (!can_apply) ImGui::BeginDisabled();
  if (ImGui::Button("Apply")) act.setGait(st.edit_gait);
  if (!can_apply) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("the steps inside the ZMP preview's horizon stay; the walk goes on with this gait after them");
  }
  sameLineIfFits(buttonWidth("Revert"));
  if (!st.gait_edited) ImGui::BeginDisabled();
  if (ImGui::Button("Revert")) {
    st.edit_gait = s.gait.value_or(control::defaultGaitDef());
    st.gait_edited = false;
  }
  if (!st.gait_edited) ImGui::EndDisabled();
  ImGui::End();
}

void gainsWindow(GuiState& st, int width, int height) {
  if (!st.show_gains) return;
  const SimSnapshot& s = *st.snapshot;
  const float w = std::max(300.0f, width - kLeftWidth - kRightWidth - 4.0f * kMargin);
  ImGui::SetNextWindowPos(ImVec2(kLeftWidth + 2.0f * kMargin, height - 300.0f - kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(w, 300.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("Gains", &st.show_gains)) {
    ImGui::End();
    return;
  }
  if (!s.gains) {
    ImGui::TextWrapped("The controller %s has no state-feedback gain matrix.", s.controller_type.c_str());
    ImGui::End();
    return;
  }
  const GainMatrix& g = *s.gains;
  ImGui::TextWrapped("%s: %d joints x %d states", g.title.c_str(), static_cast<int>(g.K.rows()),
                     static_cast<int>(g.K.cols()));
  sameLineIfFits(checkboxWidth("log scale"));
  ImGui::Checkbox("log scale", &st.heatmap.log_scale);
  HeatmapStyle big = st.heatmap;
  big.cell = 12.0f;
  heatmap("K", g.K, g.rows, g.cols, g.row_breaks, g.col_breaks, big);
  ImGui::End();
}

}  // namespace

EscapeAction onEscape(GuiState& st, bool keyboard_captured) {
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    ImGui::ClosePopupToLevel(0, true);
    return EscapeAction::ClosedPopups;
  }
  // a text field being edited takes Esc itself (it reverts the edit)
  if (keyboard_captured) return EscapeAction::None;
  if (st.aim) {
    st.aim.reset();
    return EscapeAction::CancelledAim;
  }
  return EscapeAction::None;
}

const std::vector<double>& speedChoices() {
  static const std::vector<double> choices = {0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 0.0};
  return choices;
}

std::vector<int> plotChannelSelection(const std::vector<std::string>& channels,
                                      const control::Model& model, int torque_joint) {
  const int j = std::clamp(torque_joint, 0, std::max(0, model.nj - 1));
  // the order of enum Series
  std::vector<int> out = {0, 2, 1, 3, 4, 5, 6, 7, 8, desiredTorqueChannel(j), appliedTorqueChannel(model, j)};
  std::vector<int> refs;
  for (const std::string& name : referenceSignals()) {
    const auto it = std::find(channels.begin(), channels.end(), name);
    if (it != channels.end()) refs.push_back(static_cast<int>(it - channels.begin()));
  }
  // all four or none: the plots show a reference beside each measured signal
  if (refs.size() == referenceSignals().size()) {
    out.insert(out.end(), refs.begin(), refs.end());
    // then the MPC's slack and the controller's time, if the controller plans with the MPC
    const auto it = std::find(channels.begin(), channels.end(), mpcSlackSignal());
    const auto ms = std::find(channels.begin(), channels.end(), controllerTimeChannel());
    if (it != channels.end() && ms != channels.end()) {
      out.push_back(static_cast<int>(it - channels.begin()));
      out.push_back(static_cast<int>(ms - channels.begin()));
    }
  }
  return out;
}

void drawPanels(GuiState& st, GuiActions& act, int width, int height) {
  if (!st.snapshot) return;
  simulationWindow(st, act, height);
  controllerWindow(st, act, height);
  plotsWindow(st, act, width, height);
  gainsWindow(st, width, height);
  gaitWindow(st, act, height);
}

}  // namespace pushsim::app
