#include "app/runner/tick_log.hpp"

#include <cmath>

namespace pushsim::app {

std::vector<std::string> logColumns(const SimLoop& loop) {
  const control::Model& model = loop.model();
  std::vector<std::string> c = {"t",
                                "base_x", "base_y", "base_z",
                                "base_qx", "base_qy", "base_qz", "base_qw",
                                "com_x", "com_y", "com_z",
                                "comd_x", "comd_y", "comd_z",
                                "zmp_x", "zmp_y",
                                "cop_l_x", "cop_l_y", "fz_l",
                                "cop_r_x", "cop_r_y", "fz_r",
                                "sole_l_x", "sole_l_y", "sole_l_z", "sole_l_tilt",
                                "sole_r_x", "sole_r_y", "sole_r_z", "sole_r_tilt",
                                "wall_fn", "reachable_contacts",
                                "push_fx", "push_fy", "push_fz",
                                "push_ix", "push_iy", "push_iz"};
  for (const char* prefix : {"q_", "qd_", "tau_des_", "tau_"}) {
    for (const std::string& joint : model.joint_names) c.push_back(prefix + joint);
  }
  // 1 while the fault acts (only with a faults section: other logs keep their columns)
  if (const FaultInjector* f = loop.faults()) {
    for (const engine::FaultDef& fault : f->faults()) c.push_back("fault_" + fault.name);
  }
  for (const std::string& name : loop.controller().telemetry().names) c.push_back("ctl_" + name);
  return c;
}

void fillLogRow(const SimLoop& loop, Eigen::VectorXd& row) {
  const TickRecord& r = loop.record();
  const engine::ContactReport& c = loop.world().contacts();
  const int nj = loop.model().nj;
  Eigen::Index i = 0;
  auto put = [&](double x) { row[i++] = x; };
  put(r.t);
  for (int k = 0; k < 7; ++k) put(r.q[k]);
  for (int k = 0; k < 3; ++k) put(r.p_WCom[k]);
  for (int k = 0; k < 3; ++k) put(r.v_WCom[k]);
  put(c.zmp_W.x());
  put(c.zmp_W.y());
  put(c.left_foot.cop_W.x());
  put(c.left_foot.cop_W.y());
  put(c.left_foot.normal_force);
  put(c.right_foot.cop_W.x());
  put(c.right_foot.cop_W.y());
  put(c.right_foot.normal_force);
  for (int k = 0; k < 3; ++k) put(r.p_WLeftSole[k]);
  put(r.left_sole_tilt);
  for (int k = 0; k < 3; ++k) put(r.p_WRightSole[k]);
  put(r.right_sole_tilt);
  put(c.wall_normal_force);
  const ContactReachState* reach = loop.contactReach();
  put(reach != nullptr ? static_cast<double>(reach->reachable) : std::nan(""));
  for (int k = 0; k < 3; ++k) put(r.push_force_W[k]);
  for (int k = 0; k < 3; ++k) put(r.push_impulse_W[k]);
  row.segment(i, nj) = r.q.tail(nj);
  i += nj;
  row.segment(i, nj) = r.v.tail(nj);
  i += nj;
  row.segment(i, nj) = r.tau_desired;
  i += nj;
  row.segment(i, nj) = r.tau_applied;
  i += nj;
  if (const FaultInjector* f = loop.faults()) {
    for (const double a : f->active()) put(a);
  }
  const Eigen::VectorXd& tel = loop.controller().telemetry().values;
  row.segment(i, tel.size()) = tel;
}

}  // namespace pushsim::app
