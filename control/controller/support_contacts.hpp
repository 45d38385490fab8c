#pragma once
// The feet a controller stands on, as contacts for the model: the posture's supporting soles
// (flat contacts) and how the weight is shared between them (gravity compensation, LQR).
#include <Eigen/Core>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/model/contact.hpp"

namespace pushsim::control {

/// The contacts (flat soles) and load shares of the context's supporting feet; in double
/// support `left_share` of the weight is on the left foot, on one foot all of it.
void supportContacts(const ControllerContext& ctx, double left_share,
                     std::vector<ContactDef>& contacts, Eigen::VectorXd& load_share);

}  // namespace pushsim::control
