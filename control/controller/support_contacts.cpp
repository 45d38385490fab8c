#include "control/controller/support_contacts.hpp"

namespace pushsim::control {

void supportContacts(const ControllerContext& ctx, double left_share,
                     std::vector<ContactDef>& contacts, Eigen::VectorXd& load_share) {
  contacts.clear();
  std::vector<double> shares;
  if (ctx.left_support) {
    contacts.push_back({ctx.left_sole_frame, ContactType::Flat});
    shares.push_back(ctx.right_support ? left_share : 1.0);
  }
  if (ctx.right_support) {
    contacts.push_back({ctx.right_sole_frame, ContactType::Flat});
    shares.push_back(ctx.left_support ? 1.0 - left_share : 1.0);
  }
  load_share = Eigen::Map<const Eigen::VectorXd>(shares.data(),
                                                 static_cast<Eigen::Index>(shares.size()));
}

}  // namespace pushsim::control
