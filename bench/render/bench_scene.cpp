#include "bench/render/bench_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/model/kinematics.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/render/model_visuals.hpp"

namespace pushsim::bench {
namespace {

const std::string kHumanoidDir = std::string(PUSHSIM_SOURCE_DIR) + "/assets/humanoid/";

Eigen::VectorXd standPosture(const control::Model& model) {
  const std::string path = kHumanoidDir + "postures.yaml";
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read postures '" + path + "': " + e.what());
  }
  const YAML::Node stand = root["postures"]["stand"];
  if (!stand) throw std::runtime_error("'" + path + "' has no postures.stand");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  for (int k = 0; k < 3; ++k) q[k] = stand["base_position"][k].as<double>();
  // the file lists [w, x, y, z]; q stores x, y, z, w
  const YAML::Node quat = stand["base_orientation"];
  q[3] = quat[1].as<double>();
  q[4] = quat[2].as<double>();
  q[5] = quat[3].as<double>();
  q[6] = quat[0].as<double>();
  for (const auto& entry : stand["joints"]) {
    q[7 + model.jointIndex(entry.first.as<std::string>())] = entry.second.as<double>();
  }
  return q;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

}  // namespace

HumanoidScene::HumanoidScene()
    : model_(control::parseUrdfFile(kHumanoidDir + "humanoid.urdf")),
      data_(model_),
      q_stand_(standPosture(model_)) {}

engine::Scene HumanoidScene::at(double t) {
  // the left arm (on the wall side) lifts towards the wall; the body leans a little
  Eigen::VectorXd q = q_stand_;
  const double reach = 0.5 - 0.5 * std::cos(t);
  q[7 + model_.jointIndex("l_shoulder_aa")] += 0.9 * reach;
  q[7 + model_.jointIndex("l_shoulder_fe")] -= 0.6 * reach;
  q[7 + model_.jointIndex("l_elbow")] += 0.4 * reach;
  q[7 + model_.jointIndex("torso_aa")] += 0.06 * std::sin(2.0 * t);
  control::forwardKinematics(model_, data_, q);

  engine::Scene scene;
  scene.camera = engine::presetCamera(engine::defaultCameraPresetDef(), Eigen::Vector3d(0, 0, 0.78));
  engine::appendModelVisuals(model_, data_.X_WB, scene.bodies);

  // the wall at the robot's left, parallel to x, its face at y = 0.6 (thesis Fig. 5.1)
  engine::SceneGeometry wall = engine::makeBox(Eigen::Vector3d(3.0, 0.1, 2.0), pose(Eigen::Vector3d(0.3, 0.65, 1.0)),
                                               engine::Rgba{0.72f, 0.66f, 0.58f, 1.0f});
  wall.grid_cell = 0.25;
  scene.walls.push_back(wall);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 5; ++col) {
      engine::SceneCandidate c;
      c.p_W = Eigen::Vector3d(-0.3 + 0.25 * col, 0.6, 0.8 + 0.2 * row);
      c.n_W = -Eigen::Vector3d::UnitY();
      const int k = row * 5 + col;
      c.state = k == 12 ? engine::CandidateState::InContact
                : (k == 7 || k == 13) ? engine::CandidateState::Chosen
                : (col >= 1 && col <= 3 && row <= 2) ? engine::CandidateState::Reachable
                                                     : engine::CandidateState::Available;
      scene.candidates.push_back(c);
    }
  }

  // a push at the torso towards the wall; contact forces at the soles and the palm
  const Eigen::Vector3d p_WChest = data_.X_WB[static_cast<std::size_t>(model_.bodyIndex("chest"))].translation();
  const double push = 150.0 * std::max(0.15, std::sin(0.5 * t + 1.0));
  engine::SceneArrow arrow;
  arrow.p_W = p_WChest + Eigen::Vector3d(0.0, -0.14, 0.1);
  arrow.f_W = Eigen::Vector3d(0.0, push, 0.0);
  arrow.label = engine::formatForce(push);
  scene.push_arrows.push_back(arrow);
  const double lean = 0.03 * std::sin(2.0 * t);
  for (double side : {1.0, -1.0}) {
    engine::SceneArrow foot;
    foot.p_W = Eigen::Vector3d(0.0, 0.1 * side, 0.0);
    foot.f_W = Eigen::Vector3d(0.0, 10.0 * side, 306.0 - 2000.0 * lean * side);
    scene.contact_arrows.push_back(foot);
  }
  engine::SceneArrow hand;
  hand.p_W = Eigen::Vector3d(0.2, 0.6, 1.1);
  hand.f_W = Eigen::Vector3d(0.0, -60.0 * reach, 10.0 * reach);
  hand.label = engine::formatForce(60.0 * reach);
  scene.contact_arrows.push_back(hand);

  scene.p_WCom = Eigen::Vector3d(0.0, lean, 0.78);
  scene.p_WZmp = Eigen::Vector3d(0.02, 1.5 * lean, 0.0);
  scene.p_WCop = {Eigen::Vector3d(0.02, 0.1, 0.0), Eigen::Vector3d(0.02, -0.1, 0.0)};
  scene.support_polygon_W = {{-0.07, 0.15, 0}, {0.15, 0.15, 0}, {0.15, -0.15, 0}, {-0.07, -0.15, 0}};
  for (int i = 0; i < 2; ++i) {
    engine::SceneFootstep step;
    step.is_left = i == 0;
    step.X_WF = pose(Eigen::Vector3d(0.3 + 0.25 * i, i == 0 ? 0.12 : -0.1, 0.0));
    scene.footsteps.push_back(step);
  }
  for (int i = 0; i < 20; ++i) {
    const double s = i / 19.0;
    scene.com_preview_W.emplace_back(0.5 * s, lean + 0.05 * std::sin(3.0 * s), 0.78);
    scene.zmp_preview_W.emplace_back(0.02 + 0.5 * s, 0.1 * std::sin(6.0 * s), 0.0);
  }
  char line[96];
  std::snprintf(line, sizeof line, "t = %.3f s", t);
  scene.overlay_lines.push_back(line);
  std::snprintf(line, sizeof line, "push %.0f N towards the wall", push);
  scene.overlay_lines.push_back(line);
  scene.overlay_lines.push_back("controller: LQR balance + hand contact");
  return scene;
}

}  // namespace pushsim::bench
