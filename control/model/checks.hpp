#pragma once
// Argument checks shared by the control/model algorithms. They compare integers only, so
// they cost nothing in a tick; the message is built only when a check fails.
#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control::detail {

[[noreturn]] inline void throwSize(const char* function, const char* argument, Eigen::Index actual,
                                   Eigen::Index expected) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " +
                              std::to_string(actual) + ", expected " + std::to_string(expected));
}

inline void checkSize(const char* function, const char* argument, Eigen::Index actual,
                      Eigen::Index expected) {
  if (actual != expected) throwSize(function, argument, actual, expected);
}

inline void checkData(const char* function, const Model& model, const Data& data) {
  if (data.nv != model.nv || data.nb != static_cast<int>(model.bodies.size())) {
    throw std::invalid_argument(std::string(function) + ": Data was built for another model (nv " +
                                std::to_string(data.nv) + " vs " + std::to_string(model.nv) + ")");
  }
}

inline void checkFrame(const char* function, const Model& model, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size())) {
    throw std::out_of_range(std::string(function) + ": frame index " + std::to_string(frame) +
                            " out of range for model '" + model.name + "'");
  }
}

inline void checkBody(const char* function, const Model& model, int body) {
  if (body < 0 || body >= static_cast<int>(model.bodies.size())) {
    throw std::out_of_range(std::string(function) + ": body index " + std::to_string(body) +
                            " out of range for model '" + model.name + "'");
  }
}

}  // namespace pushsim::control::detail
