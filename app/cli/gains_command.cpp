#include "app/cli/gains_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/controller/controller_registry.hpp"
#include "control/controller/lqr_params.hpp"
#include "control/controller/one_foot_recovery.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/controller/walking_controller.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/log/output_path.hpp"
#include "engine/log/plot_png.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/robot_description.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

struct GainsArgs {
  std::string scenario;
  std::string out;
  std::string controller;
  std::string compare_pd;
};

enum Group { kLeftLeg, kRightLeg, kTorso, kArms, kBase, kGroups };
const char* kGroupNames[kGroups] = {"left leg", "right leg", "torso", "arms", "base"};

// which limb a joint drives: the legs are the joints on the path to each sole, the torso
// the robot description's joint group `torso`, everything else hangs off the torso (arms, head)
std::vector<int> jointGroups(const control::Model& model, const engine::Scenario& s) {
  std::vector<int> group(model.nj, kArms);
  const std::vector<std::string> described = engine::jointGroupOf(s.joint_groups, model);
  for (int j = 0; j < model.nj; ++j) {
    if (described[static_cast<std::size_t>(j)] == "torso") group[j] = kTorso;
  }
  const std::pair<const std::string*, int> soles[] = {{&s.world.left_sole_frame, kLeftLeg},
                                                      {&s.world.right_sole_frame, kRightLeg}};
  for (const auto& [frame, g] : soles) {
    for (const int j : model.chainJoints(model.frameIndex(*frame))) group[j] = g;
  }
  return group;
}

// the parameters of `type`: the scenario's where the keys agree, defaults elsewhere
control::ParamValues paramsFor(const engine::Scenario& s, const std::string& type) {
  const control::ControllerType* t = control::findControllerType(type);
  if (t == nullptr) throw std::invalid_argument("--controller: unknown type '" + type + "'");
  return control::carryOverParams(t->params(), s.controller.params, s.model->nj);
}

void writeHeatmap(const std::filesystem::path& path, const std::string& title,
                  const Eigen::MatrixXd& values, const std::vector<engine::HeatmapGroup>& rows,
                  const std::vector<engine::HeatmapGroup>& cols, const std::string& col_label) {
  engine::HeatmapDef def;
  def.title = title;
  def.values = values;
  def.row_groups = rows;
  def.col_groups = cols;
  def.row_axis_label = "joint torque";
  def.col_axis_label = col_label;
  def.colorbar_label = "gain";
  def.width = 1100;
  def.height = 820;
  engine::writePlotPng(path, engine::renderHeatmap(def).image);
}

// writes one gain set: STEM_position.png, STEM_velocity.png (rows and columns sorted by
// group) and STEM.csv (the model's own order)
void writeGainSet(const std::filesystem::path& out, const std::string& stem, const std::string& title,
                  const control::LqrGains& gains, const control::Model& model,
                  const engine::Scenario& s) {
  const int nv = model.nv;
  const int nj = model.nj;
  const std::vector<int> group = jointGroups(model, s);
  std::vector<int> row_order;
  std::vector<engine::HeatmapGroup> row_groups, col_groups;
  for (int g = 0; g < kBase; ++g) {
    int count = 0;
    for (int j = 0; j < nj; ++j) {
      if (group[j] == g) {
        row_order.push_back(j);
        ++count;
      }
    }
    if (count > 0) row_groups.push_back({kGroupNames[g], count});
  }
  col_groups = row_groups;
  col_groups.push_back({kGroupNames[kBase], 6});
  // K's columns: [dq_base (6), dq_joints (nj), v_base (6), v_joints (nj)]
  auto reorder = [&](int offset) {
    Eigen::MatrixXd M(nj, nj + 6);
    for (int r = 0; r < nj; ++r) {
      for (int c = 0; c < nj; ++c) M(r, c) = gains.K(row_order[r], offset + 6 + row_order[c]);
      for (int c = 0; c < 6; ++c) M(r, nj + c) = gains.K(row_order[r], offset + c);
    }
    return M;
  };
  writeHeatmap(out / (stem + "_position.png"), title + ", position part", reorder(0), row_groups,
               col_groups, "joint angle and base pose errors");
  writeHeatmap(out / (stem + "_velocity.png"), title + ", velocity part", reorder(nv), row_groups,
               col_groups, "joint and base velocity errors");

  const char* base_names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  std::string csv = "torque";
  for (const char* prefix : {"dq_", "v_"}) {
    for (const char* b : base_names) csv += std::string(",") + prefix + "base_" + b;
    for (const std::string& j : model.joint_names) csv += "," + std::string(prefix) + j;
  }
  csv += "\n";
  for (int r = 0; r < nj; ++r) {
    csv += model.joint_names[r];
    for (int c = 0; c < 2 * nv; ++c) {
      csv += ",";
      engine::appendNumber(csv, gains.K(r, c));
    }
    csv += "\n";
  }
  engine::writeFileAtomic(out / (stem + ".csv"), csv);
}

// with one-foot recovery on: the one-foot gain sets, and how far the gains move with the
// contact state and with the pose (thesis sec. 4.3)
void writeOneFootGains(const std::filesystem::path& out, const std::string& type,
                       const control::ControllerContext& ctx, control::LqrCost cost,
                       const control::ParamValues& params, const control::LqrGains& gains,
                       const control::Model& model, const engine::Scenario& s) {
  const std::shared_ptr<const control::OneFootRecovery> rec =
      control::makeOneFootRecovery(ctx, cost, params);
  if (!rec) return;
  for (const control::Stance stance : {control::Stance::Left, control::Stance::Right}) {
    const control::OneFootLaw& law = rec->laws[static_cast<int>(stance)];
    const std::string side = stance == control::Stance::Left ? "left" : "right";
    writeGainSet(out, "K_" + side + "_stance", type + " one-foot gains (" + side + " support)",
                 *law.gains, model, s);
    // the double-support design at the one-foot posture with the far sole down: same contacts,
    // the pose shifted as far as the one-foot phase shifts it
    control::ControllerContext shifted = ctx;
    shifted.q_ref = law.q_down;
    shifted.motions.clear();
    const std::shared_ptr<const control::LqrGains> pose = control::computeLqrGains(shifted, cost, params);
    if (pose->status != control::LqrStatus::Ok) {
      throw std::invalid_argument(s.path + ": controller: the double-support design at the " + side +
                                  " one-foot posture failed (" + control::toString(pose->status) +
                                  "): " + pose->message);
    }
    std::printf("%s stance (one-foot recovery): ||K|| = %.0f; Frobenius distance to the "
                "double-support K: %.0f; double-support K at the same posture shifted %.3f m "
                "sideways: %.0f\n",
                side.c_str(), law.gains->K.norm(), (law.gains->K - gains.K).norm(),
                std::abs(rec->switching.lean[static_cast<int>(stance)]), (pose->K - gains.K).norm());
  }
  std::printf("thesis sec. 4.3: the gains change little with the pose (Frobenius distance 28, 56 "
              "for sideways shifts) and a lot with the contact state (546, 548)\n");
  std::printf("wrote %s/K_left_stance.csv, K_right_stance.csv and their heatmaps\n", out.string().c_str());
}

// walking_lqr: every set of the gain library, and the Frobenius distances between them
// (thesis Fig. 4.3 layout) as gain_distances.csv and gain_distances.png
void writeWalkingGainLibrary(const engine::Scenario& s, const std::filesystem::path& out) {
  const control::Model& model = *s.model;
  const control::ControllerContext ctx = engine::controllerContext(s);
  const std::shared_ptr<const control::WalkingDesign> design =
      control::makeWalkingDesign(ctx, paramsFor(s, "walking_lqr"));
  const std::vector<control::GainSet>& sets = design->library->sets;
  const int n = static_cast<int>(sets.size());
  std::filesystem::create_directories(out);
  Eigen::MatrixXd D(n, n);
  std::string csv = "set,label,support";
  for (int j = 0; j < n; ++j) csv += ",d" + std::to_string(j);
  csv += "\n";
  std::printf("walking_lqr gain library of %s: %d sets (poses_per_contact %d)\n", s.name.c_str(), n,
              design->def.poses_per_contact);
  for (int i = 0; i < n; ++i) {
    const control::GainSet& a = sets[static_cast<size_t>(i)];
    writeGainSet(out, "K_set" + std::to_string(i), "walking_lqr set " + std::to_string(i) + ": " + a.label, *a.gains,
                 model, s);
    csv += std::to_string(i) + ",\"" + a.label + "\"," + control::toString(a.support);
    for (int j = 0; j < n; ++j) {
      D(i, j) = control::gainDistance(a, sets[static_cast<size_t>(j)]);
      csv += ",";
      engine::appendNumber(csv, D(i, j));
    }
    csv += "\n";
    std::printf("  set %2d %-34s ||K|| = %5.0f  CARE residual %.1e\n", i, a.label.c_str(), a.gains->K.norm(),
                a.gains->care.residual);
  }
  std::printf("Frobenius distances ||K_i - K_j|| (rows i, columns j):\n      ");
  for (int j = 0; j < n; ++j) std::printf("%6d", j);
  std::printf("\n");
  for (int i = 0; i < n; ++i) {
    std::printf("  %3d ", i);
    for (int j = 0; j < n; ++j) std::printf("%6.0f", D(i, j));
    std::printf("\n");
  }
  std::printf("thesis Fig. 4.3: small between poses of one contact state, large between contact states\n");
  engine::writeFileAtomic(out / "gain_distances.csv", csv);
  engine::HeatmapDef h;
  h.title = "Frobenius distance between the gain sets (thesis Fig. 4.3 layout)";
  h.values = D;
  // group the sets by contact state, in library order
  for (int i = 0; i < n;) {
    int k = i;
    while (k < n && sets[static_cast<size_t>(k)].support == sets[static_cast<size_t>(i)].support) ++k;
    const std::string label = control::toString(sets[static_cast<size_t>(i)].support);
    h.row_groups.push_back({label, k - i});
    h.col_groups.push_back({label, k - i});
    i = k;
  }
  h.row_axis_label = "gain set";
  h.col_axis_label = "gain set";
  h.colorbar_label = "||K_i - K_j||";
  h.color_map = engine::ColorMap::Sequential;
  h.width = 900;
  h.height = 760;
  engine::writePlotPng(out / "gain_distances.png", engine::renderHeatmap(h).image);
  std::printf("wrote %s/K_set*.csv and heatmaps, gain_distances.csv, gain_distances.png\n", out.string().c_str());
}

void runGainsCommand(const GainsArgs& args) {
  const engine::Scenario s = engine::loadScenario(args.scenario);
  // before the designs, which take seconds (the walking library: minutes)
  engine::prepareOutputFolder(args.out, "--out");
  const control::Model& model = *s.model;
  std::string type = args.controller;
  if (type.empty()) {
    type = s.controller.type == "lqr"           ? "lqr"
           : s.controller.type == "pd_diag"     ? "pd_diag"
           : s.controller.type == "walking_lqr" ? "walking_lqr"
                                                : "lqr_momentum";
  }
  if (type == "walking_lqr") {
    writeWalkingGainLibrary(s, args.out);
    return;
  }
  if (type != "lqr" && type != "lqr_momentum" && type != "pd_diag") {
    throw std::invalid_argument("--controller: expected lqr, lqr_momentum, pd_diag or walking_lqr, got '" + type + "'");
  }
  const control::LqrCost cost = type == "lqr" ? control::LqrCost::Plain : control::LqrCost::Momentum;
  const control::ControllerContext ctx = engine::controllerContext(s);
  const control::ParamValues params = paramsFor(s, type);
  const std::shared_ptr<const control::LqrGains> gains = control::computeLqrGains(ctx, cost, params);
  // as in run and maxpush, a design the scenario's parameters cannot give is bad input
  if (gains->status != control::LqrStatus::Ok) {
    throw std::invalid_argument(s.path + ": controller: at posture '" + s.posture_name + "': the " + type + " LQR design failed (" +
                                control::toString(gains->status) + "): " + gains->message);
  }
  const std::filesystem::path out(args.out);
  const int nv = model.nv;
  const std::string support = s.left_support && s.right_support ? "double support"
                              : s.left_support                  ? "left support"
                                                                : "right support";
  writeGainSet(out, "K", type + " gains (" + support + ")", *gains, model, s);

  // norms: K, its position part, and the PD of its diagonal
  const control::PdDiagGains pd = control::pdDiagGains(model, *gains);
  const double pd_norm = std::sqrt(pd.kp.squaredNorm() + pd.kd.squaredNorm());
  std::printf("%s gains of %s (%s): %d states, reduced %d, CARE residual %.2e, slowest "
              "closed-loop mode %.3g rad/s, fastest %.3g rad/s, sampled spectral radius %.6f\n",
              type.c_str(), s.name.c_str(), support.c_str(), 2 * nv,
              static_cast<int>(gains->linearization.A_m.rows()), gains->care.residual,
              -gains->care.max_real_eigenvalue, gains->fastest_mode, gains->sampled_spectral_radius);
  std::printf("Frobenius norms: ||K|| = %.0f (position part %.0f, velocity part %.0f), "
              "PD-diag ||[kp kd]|| = %.0f\n",
              gains->K.norm(), gains->K.leftCols(nv).norm(), gains->K.rightCols(nv).norm(), pd_norm);
  if (!args.compare_pd.empty()) {
    const engine::Scenario p = engine::loadScenario(args.compare_pd);
    if (p.controller.type != "pd_posture") {
      throw std::invalid_argument("--compare-pd: '" + args.compare_pd + "' does not use pd_posture");
    }
    const double norm = std::sqrt(p.controller.params.at("kp").squaredNorm() +
                                  p.controller.params.at("kd").squaredNorm());
    std::printf("independent-joint PD of %s: ||[kp kd]|| = %.0f\n", p.name.c_str(), norm);
  }
  std::printf("thesis sec. 4.2: LQR ~650, independent-joint PD ~1500 (lower-body robot)\n");
  std::printf("wrote %s/K.csv, K_position.png, K_velocity.png\n", args.out.c_str());
  if (type != "pd_diag") writeOneFootGains(out, type, ctx, cost, params, *gains, model, s);
}

}  // namespace

void registerGainsCommand(CLI::App& app) {
  auto args = std::make_shared<GainsArgs>();
  CLI::App* cmd = app.add_subcommand("gains", "Write the LQR gain matrix as CSV and Fig. 4.2-style heatmaps");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "output folder")->required();
  cmd->add_option("--controller", args->controller,
                  "lqr, lqr_momentum, pd_diag or walking_lqr (default: the scenario's if it is one, else lqr_momentum)");
  cmd->add_option("--compare-pd", args->compare_pd,
                  "a pd_posture scenario whose joint PD norm to print alongside")->check(CLI::ExistingFile);
  cmd->callback([args] { runGainsCommand(*args); });
}

}  // namespace pushsim::app
