#pragma once
// A walk of the footstep MPC on its own model, for the MPC's tests: every period it fills the
// input from the gait (single support 1.0 s, double support 0.1 s, the thesis' timing), solves,
// and moves the cart-table by the first period's jerk. A previewed step is frozen at its last
// planned position once it touches down (or `freeze_before` seconds earlier), and the weight
// passes to it at the end of the double support, where it becomes a standing sole.
// Nothing in tick() allocates.
#include <array>
#include <cmath>

#include "control/walking/footstep_mpc.hpp"

namespace pushsim::control::testing {

struct MpcWalker {
  const FootstepMpc* mpc = nullptr;
  FootstepMpcInput in;
  FootstepMpcWorkspace ws;
  FootstepMpcResult res;
  double single_support = 1.0;  // [s]
  double double_support = 0.1;  // [s]
  double freeze_before = 0.0;   // freeze step 0 this long before its touchdown [s]
  double heading = 0.0;         // the yaw of every step [rad]
  double splay = 0.0;           // left feet turned by +splay, right feet by -splay [rad]
  double t = 0.0;               // [s]
  double t_transfer = 0.0;      // the next weight transfer, absolute [s]
  Side stance = Side::Right;    // the foot carrying the weight now
  int next_id = 0;              // the id of the next step to land
  bool frozen = false;
  Eigen::Vector2d frozen_p_W = Eigen::Vector2d::Zero();
  int failures = 0;             // solves that did not end Optimal
  int touchdowns = 0;

  MpcWalker(const FootstepMpc& m, const SolePose2& left, const SolePose2& right,
            const Eigen::Vector2d& p_WCom, double first_transfer)
      : mpc(&m),
        in(makeFootstepMpcInput(m)),
        ws(makeFootstepMpcWorkspace(m)),
        res(makeFootstepMpcResult(m)),
        t_transfer(first_transfer) {
    in.sole[index(Side::Left)] = left;
    in.sole[index(Side::Right)] = right;
    in.x0_W.row(0) = p_WCom.transpose();
  }

  double cycle() const { return single_support + double_support; }
  double yawOf(Side side) const { return heading + (side == Side::Left ? splay : -splay); }

  // fills the input for time t (the caller may change it before solve())
  void prepare() {
    const double eps = 1e-9;
    in.t = t;
    std::array<double, 4> tt{};
    for (std::size_t j = 0; j < tt.size(); ++j) tt[j] = t_transfer - t + cycle() * j;
    setWalkingSchedule(*mpc, stance, tt, in);
    for (int j = 0; j < in.num_steps; ++j) {
      FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
      st.yaw = yawOf(st.side);
      in.steps[static_cast<std::size_t>(j)].id = next_id + j;
    }
    // the landing foot is on the ground from t_transfer - double_support on
    const double t_touchdown = t_transfer - double_support;
    if (!frozen && in.num_steps > 0 && t >= t_touchdown - freeze_before - eps && t > eps) {
      frozen = true;
      frozen_p_W = res.p_WStep.col(0);
    }
    if (frozen) {
      in.frozen_first_step_p_W = frozen_p_W;
    } else {
      in.frozen_first_step_p_W.reset();
    }
  }

  void solve() {
    solveFootstepMpc(*mpc, in, ws, res);
    if (res.status != FootstepMpcStatus::Optimal) ++failures;
  }

  // the model moves by one period of the first jerk; a due transfer switches the stance
  void advance() {
    for (int a = 0; a < 2; ++a) {
      in.x0_W.col(a) = stepCartTable(mpc->model, in.x0_W.col(a), res.jerk_W(a, 0));
    }
    t += mpc->def.period;
    if (t >= t_transfer - 1e-9) {
      const Side landed = otherSide(stance);
      in.sole[index(landed)] = SolePose2{res.p_WStep.col(0), yawOf(landed)};
      stance = landed;
      t_transfer += cycle();
      ++next_id;
      ++touchdowns;
      frozen = false;
    }
  }

  void tick() {
    prepare();
    solve();
    advance();
  }
};

}  // namespace pushsim::control::testing
