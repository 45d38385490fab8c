#include "app/gui/plot_signals.hpp"

namespace pushsim::app {
namespace {

constexpr int kFixedChannels = 9;

int telemetryIndex(const control::Telemetry& telemetry, const std::string& name) {
  for (std::size_t i = 0; i < telemetry.names.size(); ++i) {
    if (telemetry.names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const std::vector<std::string>& referenceSignals() {
  static const std::vector<std::string> names = {"com_ref_x", "com_ref_y", "zmp_ref_x", "zmp_ref_y"};
  return names;
}

const std::string& mpcSlackSignal() {
  static const std::string name = "mpc_slack";
  return name;
}

const std::string& controllerTimeChannel() {
  static const std::string name = "controller_ms";
  return name;
}

std::vector<std::string> plotChannels(const control::Model& model, const control::Telemetry& telemetry) {
  std::vector<std::string> c = {"com_x",     "com_y",     "zmp_x",     "zmp_y", "fn_l_foot",
                                "fn_r_foot", "fn_l_hand", "fn_r_hand", "push"};
  for (const std::string& j : model.joint_names) c.push_back("tau_des_" + j);
  for (const std::string& j : model.joint_names) c.push_back("tau_" + j);
  for (const std::string& name : referenceSignals()) {
    if (telemetryIndex(telemetry, name) >= 0) c.push_back(name);
  }
  if (telemetryIndex(telemetry, mpcSlackSignal()) >= 0) {
    c.push_back(mpcSlackSignal());
    c.push_back(controllerTimeChannel());
  }
  return c;
}

int desiredTorqueChannel(int j) { return kFixedChannels + j; }

int appliedTorqueChannel(const control::Model& model, int j) {
  return kFixedChannels + model.nj + j;
}

PlotSampler::PlotSampler(const control::Model& model, const control::Telemetry& telemetry,
                         const std::string& left_hand, const std::string& right_hand)
    : row_(plotChannels(model, telemetry).size(), 0.0f) {
  // the telemetry channels in plotChannels()' order: the references it has, then the slack
  for (const std::string& name : referenceSignals()) {
    const int i = telemetryIndex(telemetry, name);
    if (i >= 0) telemetry_.push_back(i);
  }
  const int slack = telemetryIndex(telemetry, mpcSlackSignal());
  if (slack >= 0) telemetry_.push_back(slack);
  timed_ = slack >= 0;
  const int l = model.findFrame(left_hand);
  const int r = model.findFrame(right_hand);
  if (l >= 0) left_hand_body_ = model.frames[l].body;
  if (r >= 0) right_hand_body_ = model.frames[r].body;
}

void PlotSampler::sample(const SimLoop& loop, PlotHistory& history) {
  const TickRecord& rec = loop.record();
  const engine::ContactReport& c = loop.world().contacts();
  float lh = 0.0f;
  float rh = 0.0f;
  // a hand presses on the wall (or the ground): sum the normal forces on its body
  for (const engine::ContactPoint& p : c.points) {
    if (p.body == left_hand_body_) lh += static_cast<float>(p.normal_force);
    if (p.body == right_hand_body_) rh += static_cast<float>(p.normal_force);
  }
  float* v = row_.data();
  v[0] = static_cast<float>(rec.p_WCom.x());
  v[1] = static_cast<float>(rec.p_WCom.y());
  v[2] = static_cast<float>(c.zmp_W.x());
  v[3] = static_cast<float>(c.zmp_W.y());
  v[4] = static_cast<float>(c.left_foot.normal_force);
  v[5] = static_cast<float>(c.right_foot.normal_force);
  v[6] = lh;
  v[7] = rh;
  v[8] = static_cast<float>(rec.push_force_W.norm());
  const int nj = loop.model().nj;
  for (int j = 0; j < nj; ++j) {
    v[kFixedChannels + j] = static_cast<float>(rec.tau_desired[j]);
    v[kFixedChannels + nj + j] = static_cast<float>(rec.tau_applied[j]);
  }
  const Eigen::VectorXd& tm = loop.controller().telemetry().values;
  for (std::size_t i = 0; i < telemetry_.size(); ++i) {
    v[kFixedChannels + 2 * nj + static_cast<int>(i)] = static_cast<float>(tm[telemetry_[i]]);
  }
  if (timed_) v[row_.size() - 1] = static_cast<float>(1e3 * rec.controller_seconds);
  history.append(rec.t, v);
}

}  // namespace pushsim::app
