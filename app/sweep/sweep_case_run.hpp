#pragma once
// One case of a sweep, run: its scenario loaded, simulated (a run case) or searched (a
// max_impulse case), and its row of results.csv.
#include <cstddef>
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.hpp"
#include "engine/log/csv_writer.hpp"

namespace pushsim::app {

struct CaseResult {
  std::size_t id = 0;
  std::string outcome;               // run: summary.json's status; max_impulse: bracketed,
                                     // not_bracketed or fell_unpushed; "error" if it failed
  std::vector<std::string> figures;  // one per figure column, as text
  double wall_time = 0.0;            // loading and simulating the case [s]
  std::string error;                 // why, when outcome is "error"
};

/// The columns of results.csv: case, one per axis, outcome, the figures, then the timing
/// column wall_time, which alone differs between equal runs.
std::vector<std::string> resultColumns(const SweepSpec& spec);

/// Runs case `id`. A controller design that fails for the case's parameters, or an event
/// that cannot be applied, is a result of the case (outcome "error"), not a bad spec.
/// @throws engine::ScenarioError when the case's scenario does not load or its summary.json
///   has no field named in outputs (the spec is bad).
CaseResult runCase(const SweepSpec& spec, std::size_t id);

/// The case's results.csv row, without the line break; fields with a comma or a quote are
/// quoted.
std::string caseRow(const SweepSpec& spec, const CaseResult& result);

using engine::csvField;  // engine/log/csv_writer.hpp

}  // namespace pushsim::app
