#pragma once
// Which feet carry the robot: the contact state that selects a gain set (thesis sec. 4.3) and
// that every walking layer agrees on. Hands join it when they touch the wall.
#include "control/walking/sole_pose.hpp"

namespace pushsim::control {

enum class SupportState { Double = 0, Left = 1, Right = 2 };  // Left: on the left foot alone

inline const char* toString(SupportState s) {
  switch (s) {
    case SupportState::Double: return "double";
    case SupportState::Left: return "left";
    case SupportState::Right: return "right";
  }
  return "?";
}

/// Whether the foot carries the robot in this state.
inline bool supports(SupportState s, Side side) {
  return s == SupportState::Double || static_cast<int>(s) == index(side) + 1;
}

/// The one-foot state standing on `side`.
inline SupportState standingOn(Side side) {
  return side == Side::Left ? SupportState::Left : SupportState::Right;
}

/// The swinging foot of a one-foot state. @pre s != Double.
inline Side swingFoot(SupportState s) { return s == SupportState::Left ? Side::Right : Side::Left; }

}  // namespace pushsim::control
