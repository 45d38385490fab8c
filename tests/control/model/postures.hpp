#pragma once
// Named postures of the humanoid (assets/humanoid/postures.yaml, generated with the URDF):
// a configuration q in pushsim's layout plus the feet that support it.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/model/model.hpp"

namespace pushsim::control::testing {

struct Posture {
  Eigen::VectorXd q;
  std::vector<std::string> support;  // "left", "right"
};

inline std::string humanoidPosturesPath() {
  return PUSHSIM_SOURCE_DIR "/assets/humanoid/postures.yaml";
}

/// @throws std::runtime_error if the file or a joint of the model is missing.
inline std::map<std::string, Posture> loadHumanoidPostures(const Model& model) {
  const YAML::Node root = YAML::LoadFile(humanoidPosturesPath());
  std::map<std::string, Posture> out;
  for (const auto& entry : root["postures"]) {
    const std::string name = entry.first.as<std::string>();
    const YAML::Node node = entry.second;
    Posture posture;
    posture.q = Eigen::VectorXd::Zero(model.nq);
    const auto p = node["base_position"].as<std::vector<double>>();
    const auto wxyz = node["base_orientation"].as<std::vector<double>>();
    posture.q.head<3>() << p.at(0), p.at(1), p.at(2);
    posture.q.segment<4>(3) << wxyz.at(1), wxyz.at(2), wxyz.at(3), wxyz.at(0);
    for (int j = 0; j < model.nj; ++j) {
      const YAML::Node angle = node["joints"][model.joint_names[j]];
      if (!angle) throw std::runtime_error(name + ": no angle for joint " + model.joint_names[j]);
      posture.q[7 + j] = angle.as<double>();
    }
    posture.support = node["support"].as<std::vector<std::string>>();
    out[name] = posture;
  }
  return out;
}

}  // namespace pushsim::control::testing
