#include "control/controller/param_spec.hpp"

#include <cmath>
#include <stdexcept>

namespace pushsim::control {

ParamValues defaultParams(const std::vector<ParamSpec>& specs, int nj) {
  ParamValues values;
  for (const ParamSpec& spec : specs) {
    values[spec.key] = Eigen::VectorXd::Constant(paramSize(spec, nj), spec.default_value);
  }
  return values;
}

void validateParams(const std::vector<ParamSpec>& specs, const ParamValues& values, int nj) {
  for (const auto& [key, value] : values) {
    const ParamSpec* spec = findParam(specs, key);
    if (spec == nullptr) throw std::invalid_argument("unknown parameter '" + key + "'");
    if (value.size() != paramSize(*spec, nj)) {
      throw std::invalid_argument("parameter '" + key + "' needs " +
                                  std::to_string(paramSize(*spec, nj)) + " values, got " +
                                  std::to_string(value.size()));
    }
    for (Eigen::Index i = 0; i < value.size(); ++i) {
      if (spec->integer && value[i] != std::round(value[i])) {
        throw std::invalid_argument("parameter '" + key + "' = " + std::to_string(value[i]) +
                                    " must be a whole number");
      }
      if (!std::isfinite(value[i]) || value[i] < spec->min || value[i] > spec->max) {
        throw std::invalid_argument("parameter '" + key + "'" +
                                    (value.size() > 1 ? "[" + std::to_string(i) + "]" : "") +
                                    " = " + std::to_string(value[i]) + " is outside [" +
                                    std::to_string(spec->min) + ", " +
                                    std::to_string(spec->max) + "] " + spec->unit);
      }
    }
  }
  for (const ParamSpec& spec : specs) {
    if (values.find(spec.key) == values.end()) {
      throw std::invalid_argument("parameter '" + spec.key + "' is missing");
    }
  }
}

const ParamSpec* findParam(const std::vector<ParamSpec>& specs, const std::string& key) {
  for (const ParamSpec& spec : specs) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

ParamValues carryOverParams(const std::vector<ParamSpec>& specs, const ParamValues& from, int nj) {
  ParamValues params = defaultParams(specs, nj);
  for (auto& [key, value] : params) {
    const auto old = from.find(key);
    if (old != from.end() && old->second.size() == value.size()) value = old->second;
  }
  validateParams(specs, params, nj);
  return params;
}

}  // namespace pushsim::control
