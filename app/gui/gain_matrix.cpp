#include "app/gui/gain_matrix.hpp"

#include "engine/scenario/robot_description.hpp"


namespace pushsim::app {
namespace {

// the joints on the paths from the base to the frames that exist of `frames`
std::vector<bool> onChains(const control::Model& model, const std::string* const frames[2]) {
  std::vector<bool> on(static_cast<std::size_t>(model.nj), false);
  for (int i = 0; i < 2; ++i) {
    const int f = model.findFrame(*frames[i]);
    if (f < 0) continue;
    for (const int j : model.chainJoints(f)) on[static_cast<std::size_t>(j)] = true;
  }
  return on;
}

}  // namespace

std::vector<std::string> jointLimbs(const engine::Scenario& s) {
  const control::Model& model = *s.model;
  std::vector<std::string> limb = engine::jointGroupOf(s.joint_groups, model);
  // the side: on the left sole's or hand's chain and not on the right one's, or the other
  // way round; the joints both chains share (a waist) have none
  const std::string* left[2] = {&s.world.left_sole_frame, &s.world.left_hand_frame};
  const std::string* right[2] = {&s.world.right_sole_frame, &s.world.right_hand_frame};
  const std::vector<bool> l = onChains(model, left);
  const std::vector<bool> r = onChains(model, right);
  for (std::size_t j = 0; j < limb.size(); ++j) {
    if (l[j] != r[j]) limb[j] = (l[j] ? "left " : "right ") + limb[j];
  }
  return limb;
}

void labelGains(const control::Model& model, const std::vector<std::string>& limbs, GainMatrix& g) {
  const auto limbOf = [&limbs](int j) -> const std::string& { return limbs[static_cast<std::size_t>(j)]; };
  g.rows = model.joint_names;
  g.cols.clear();
  g.col_breaks.clear();
  g.row_breaks.clear();
  static const char* base[6] = {"base_x", "base_y", "base_z", "base_rx", "base_ry", "base_rz"};
  for (const char* prefix : {"", "d_"}) {
    g.col_breaks.push_back(static_cast<int>(g.cols.size()));
    for (const char* b : base) g.cols.push_back(std::string(prefix) + b);
    for (int j = 0; j < model.nj; ++j) {
      if (j == 0 || limbOf(j) != limbOf(j - 1)) {
        g.col_breaks.push_back(static_cast<int>(g.cols.size()));
        if (*prefix == '\0') g.row_breaks.push_back(j);
      }
      g.cols.push_back(std::string(prefix) + model.joint_names[j]);
    }
  }
}

std::shared_ptr<const GainMatrix> controllerGains(const control::Controller& controller,
                                                  const control::Model& model,
                                                  const std::vector<std::string>& limbs) {
  const control::GainsInUse in_use = controller.gainsInUse();
  if (in_use.K == nullptr || in_use.K->rows() != model.nj || in_use.K->cols() != 2 * model.nv) {
    return nullptr;
  }
  auto g = std::make_shared<GainMatrix>();
  g->title = "K of " + std::string(controller.type());
  if (!in_use.label.empty()) g->title += ": " + std::string(in_use.label);
  g->K = *in_use.K;
  if (limbs.size() != static_cast<std::size_t>(model.nj)) return nullptr;
  labelGains(model, limbs, *g);
  return g;
}

const void* gainsIdentity(const control::Controller& controller) { return controller.gainsInUse().K; }

}  // namespace pushsim::app
