#include "app/gui/plot_signals.hpp"

namespace pushsim::app {
namespace {

constexpr int kFixedChannels = 9;

}  // namespace

std::vector<std::string> plotChannels(const control::Model& model) {
  std::vector<std::string> c = {"com_x",     "com_y",     "zmp_x",     "zmp_y", "fn_l_foot",
                                "fn_r_foot", "fn_l_hand", "fn_r_hand", "push"};
  for (const std::string& j : model.joint_names) c.push_back("tau_des_" + j);
  for (const std::string& j : model.joint_names) c.push_back("tau_" + j);
  return c;
}

int desiredTorqueChannel(int j) { return kFixedChannels + j; }

int appliedTorqueChannel(const control::Model& model, int j) {
  return kFixedChannels + model.nj + j;
}

PlotSampler::PlotSampler(const control::Model& model, const std::string& left_hand,
                         const std::string& right_hand)
    : row_(plotChannels(model).size(), 0.0f) {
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
  history.append(rec.t, v);
}

}  // namespace pushsim::app
