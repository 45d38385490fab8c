#include "control/model/model.hpp"

#include <stdexcept>

namespace pushsim::control {
namespace {

template <typename T, typename NameOf>
int findByName(const std::vector<T>& items, std::string_view name, NameOf name_of) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (name_of(items[i]) == name) return static_cast<int>(i);
  }
  return -1;
}

int orThrow(int index, std::string_view kind, std::string_view name, const Model& model) {
  if (index < 0) {
    throw std::out_of_range("model '" + model.name + "' (" + model.source + ") has no " +
                            std::string(kind) + " '" + std::string(name) + "'");
  }
  return index;
}

}  // namespace

int Model::findBody(std::string_view link_name) const {
  return findByName(bodies, link_name, [](const Body& b) -> const std::string& { return b.name; });
}

int Model::findFrame(std::string_view frame_name) const {
  return findByName(frames, frame_name, [](const Frame& f) -> const std::string& { return f.name; });
}

int Model::findJoint(std::string_view joint_name) const {
  return findByName(joint_names, joint_name, [](const std::string& s) -> const std::string& { return s; });
}

int Model::bodyIndex(std::string_view link_name) const {
  return orThrow(findBody(link_name), "body", link_name, *this);
}

int Model::frameIndex(std::string_view frame_name) const {
  return orThrow(findFrame(frame_name), "frame", frame_name, *this);
}

int Model::jointIndex(std::string_view joint_name) const {
  return orThrow(findJoint(joint_name), "joint", joint_name, *this);
}

std::vector<int> Model::chainJoints(int frame) const {
  std::vector<int> joints;
  for (int b = frames.at(static_cast<std::size_t>(frame)).body; b > 0;
       b = bodies[static_cast<std::size_t>(b)].parent) {
    joints.push_back(bodies[static_cast<std::size_t>(b)].idx_v - 6);
  }
  return joints;
}

Eigen::VectorXd Model::effortLimits() const {
  Eigen::VectorXd out(nj);
  for (int j = 0; j < nj; ++j) out[j] = bodies[j + 1].limits.effort;
  return out;
}

Eigen::VectorXd Model::lowerLimits() const {
  Eigen::VectorXd out(nj);
  for (int j = 0; j < nj; ++j) out[j] = bodies[j + 1].limits.lower;
  return out;
}

Eigen::VectorXd Model::upperLimits() const {
  Eigen::VectorXd out(nj);
  for (int j = 0; j < nj; ++j) out[j] = bodies[j + 1].limits.upper;
  return out;
}

}  // namespace pushsim::control
