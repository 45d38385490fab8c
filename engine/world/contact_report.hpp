#pragma once
// What the world measured at its contacts over the last period, as plain data.
#include <Eigen/Core>
#include <limits>
#include <vector>

namespace pushsim::engine {

enum class ContactSurface { Ground, Wall };

/// One contact point between a robot body and the ground or the wall, averaged over the
/// substeps of the last period.
struct ContactPoint {
  int body = 0;  // robot body index (control::Model numbering)
  ContactSurface surface = ContactSurface::Ground;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();       // contact position [m]
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ(); // unit normal, pointing into the robot
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();       // force on the robot [N]
  double normal_force = 0.0;                           // f . normal [N]
  double tangential_force = 0.0;                       // |f - normal part| [N]
};

/// Per-foot summary of the ground reaction.
struct FootContact {
  int body = -1;                               // foot body index
  double normal_force = 0.0;                   // total vertical ground force [N]
  Eigen::Vector3d cop_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
                                               // centre of pressure; NaN without contact [m]
  bool in_contact = false;
};

struct ContactReport {
  std::vector<ContactPoint> points;
  FootContact left_foot;
  FootContact right_foot;
  // ZMP of all ground reaction forces (the measured ZMP); NaN when nothing touches [m]
  Eigen::Vector3d zmp_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double ground_normal_force = 0.0;  // [N]
  double wall_normal_force = 0.0;    // [N]
  bool wall_contact = false;
  bool non_foot_ground_contact = false;  // any body other than the feet touches the ground
};

}  // namespace pushsim::engine
