#include "app/gui/gain_matrix.hpp"


namespace pushsim::app {
namespace {

// the limb of a joint from its name: left leg/arm, right leg/arm, torso or other
std::string limbOf(const std::string& joint) {
  const bool left = joint.rfind("l_", 0) == 0;
  const bool right = joint.rfind("r_", 0) == 0;
  const bool arm = joint.find("shoulder") != std::string::npos ||
                   joint.find("elbow") != std::string::npos ||
                   joint.find("wrist") != std::string::npos;
  if (left || right) return std::string(left ? "l" : "r") + (arm ? "_arm" : "_leg");
  return joint.substr(0, joint.find('_'));
}

}  // namespace

void labelGains(const control::Model& model, GainMatrix& g) {
  g.rows = model.joint_names;
  g.cols.clear();
  g.col_breaks.clear();
  g.row_breaks.clear();
  static const char* base[6] = {"base_x", "base_y", "base_z", "base_rx", "base_ry", "base_rz"};
  for (const char* prefix : {"", "d_"}) {
    g.col_breaks.push_back(static_cast<int>(g.cols.size()));
    for (const char* b : base) g.cols.push_back(std::string(prefix) + b);
    for (int j = 0; j < model.nj; ++j) {
      if (j == 0 || limbOf(model.joint_names[j]) != limbOf(model.joint_names[j - 1])) {
        g.col_breaks.push_back(static_cast<int>(g.cols.size()));
        if (*prefix == '\0') g.row_breaks.push_back(j);
      }
      g.cols.push_back(std::string(prefix) + model.joint_names[j]);
    }
  }
}

std::shared_ptr<const GainMatrix> controllerGains(const control::Controller& controller,
                                                  const control::Model& model) {
  const control::GainsInUse in_use = controller.gainsInUse();
  if (in_use.K == nullptr || in_use.K->rows() != model.nj || in_use.K->cols() != 2 * model.nv) {
    return nullptr;
  }
  auto g = std::make_shared<GainMatrix>();
  g->title = "K of " + std::string(controller.type());
  if (!in_use.label.empty()) g->title += ": " + std::string(in_use.label);
  g->K = *in_use.K;
  labelGains(model, *g);
  return g;
}

const void* gainsIdentity(const control::Controller& controller) { return controller.gainsInUse().K; }

}  // namespace pushsim::app
