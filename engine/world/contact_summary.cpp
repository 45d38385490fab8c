#include "engine/world/contact_summary.hpp"

#include <limits>

namespace pushsim::engine {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// centre of pressure of the ground points that pass `take`; weights are normal forces
template <typename Take>
double centreOfPressure(const ContactReport& report, Take take, Eigen::Vector3d& cop_W) {
  double fz = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const ContactPoint& c : report.points) {
    if (c.surface != ContactSurface::Ground || !take(c) || c.normal_force <= 0.0) continue;
    fz += c.normal_force;
    moment += c.normal_force * c.p_W;
  }
  cop_W = fz > 0.0 ? Eigen::Vector3d(moment / fz) : Eigen::Vector3d::Constant(kNaN);
  return fz;
}

void summarizeFoot(const ContactReport& report, FootContact& foot) {
  const int body = foot.body;
  foot.normal_force = centreOfPressure(
      report, [body](const ContactPoint& c) { return c.body == body; }, foot.cop_W);
  foot.in_contact = foot.normal_force > 0.0;
}

}  // namespace

void summarizeContacts(ContactReport& report, int left_foot_body, int right_foot_body) {
  report.left_foot.body = left_foot_body;
  report.right_foot.body = right_foot_body;
  summarizeFoot(report, report.left_foot);
  summarizeFoot(report, report.right_foot);
  report.ground_normal_force =
      centreOfPressure(report, [](const ContactPoint&) { return true; }, report.zmp_W);
  report.wall_normal_force = 0.0;
  report.non_foot_ground_contact = false;
  for (const ContactPoint& c : report.points) {
    if (c.surface == ContactSurface::Wall) {
      report.wall_normal_force += c.normal_force;
    } else if (c.body != left_foot_body && c.body != right_foot_body) {
      report.non_foot_ground_contact = true;
    }
  }
  report.wall_contact = report.wall_normal_force > 0.0;
}

}  // namespace pushsim::engine
