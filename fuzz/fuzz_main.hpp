#pragma once
// The body of every fuzz program: one input through its loader. The loaders' documented
// bad-input errors are the expected outcome of most inputs; any other exception escapes and
// libFuzzer reports it (as an abort with the input saved), like a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "control/model/urdf_parser.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

/// `load` is the target's loader (fuzz_inputs.hpp), `Error` its documented error type: a
/// scenario's URDF errors, for one, must arrive as ScenarioError naming the scenario's key.
template <class Error>
int fuzzOneInput(void (*load)(std::string_view), const std::uint8_t* data, std::size_t size) {
  try {
    load(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace pushsim::fuzz
