#include "control/hand/hand_types.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>  // determinant

namespace pushsim::control {

namespace {

void requirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("HandDef.") + field +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

HandDef defaultHandDef() { return HandDef{}; }

void validateHandDef(const HandDef& def) {
  requirePositive(def.mass, "mass");
  requirePositive(def.gravity, "gravity");
  requirePositive(def.kappa, "kappa");
  requirePositive(def.slack_weight, "slack_weight");
  if (!std::isfinite(def.min_foot_load) || def.min_foot_load < 0.0 ||
      def.min_foot_load >= def.mass * def.gravity) {
    throw std::invalid_argument(
        "HandDef.min_foot_load must be in [0, mass * gravity) [N], got " +
        std::to_string(def.min_foot_load));
  }
}

const char* toString(HandStatus status) {
  switch (status) {
    case HandStatus::Optimal: return "optimal";
    case HandStatus::Infeasible: return "infeasible";
    case HandStatus::InvalidInput: return "invalid input";
    case HandStatus::SolverFailure: return "solver failure";
  }
  return "unknown";
}

const char* checkHandDef(const HandDef& def) {
  if (!positive(def.mass)) return "HandDef.mass";
  if (!positive(def.gravity)) return "HandDef.gravity";
  if (!positive(def.kappa)) return "HandDef.kappa";
  if (!positive(def.slack_weight)) return "HandDef.slack_weight";
  if (!std::isfinite(def.min_foot_load) || def.min_foot_load < 0.0 ||
      def.min_foot_load >= def.mass * def.gravity) {
    return "HandDef.min_foot_load";
  }
  return nullptr;
}

const char* checkComState(const ComState& com) {
  if (!com.p_WCom.allFinite() || !(com.p_WCom.z() > 0.0)) return "ComState.p_WCom";
  if (!com.a_WCom_xy.allFinite()) return "ComState.a_WCom_xy";
  return nullptr;
}

const char* checkContact(const ContactCandidate& contact) {
  if (!contact.p_WC.allFinite() || !(contact.p_WC.z() > 0.0)) return "ContactCandidate.p_WC";
  if (!contact.R_CW.allFinite()) return "ContactCandidate.R_CW";
  // a rotation: orthonormal rows and determinant +1
  const Eigen::Matrix3d RRt = contact.R_CW * contact.R_CW.transpose();
  if ((RRt - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      contact.R_CW.determinant() < 0.0) {
    return "ContactCandidate.R_CW";
  }
  if (!positive(contact.mu)) return "ContactCandidate.mu";
  if (!positive(contact.fn_max)) return "ContactCandidate.fn_max";
  return nullptr;
}

const char* checkHandInputs(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                            const ContactCandidate& contact) {
  if (const char* f = checkHandDef(def)) return f;
  if (const char* f = checkComState(com)) return f;
  if (!dZ.allFinite()) return "dZ";
  return checkContact(contact);
}

const char* checkSlackBox(const SlackBox& box) {
  if (!box.lo.allFinite() || !box.hi.allFinite() || (box.lo.array() > box.hi.array()).any()) {
    return "SlackBox";
  }
  return nullptr;
}

}  // namespace pushsim::control
