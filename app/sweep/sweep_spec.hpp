#pragma once
// A sweep's spec (sweeps/*.yaml, format in README.md "Sweeps"): a base scenario, the axes it
// is varied along, and what each case computes. Plain data and the function that reads it;
// expanding the axes into cases is sweep_cases.hpp.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/runner/max_push_search.hpp"
#include "app/sweep/key_path.hpp"
#include "engine/scenario/file_digests.hpp"

namespace pushsim::app {

enum class CaseKind {
  Run,         // one simulation; figures are summary.json fields
  MaxImpulse,  // the maxpush bisection of the spec's push; figures are its bracket
};

enum class AxisTarget {
  ScenarioKey,    // any scenario key path, the value written as given
  PushMagnitude,  // push.magnitude: the impulse of pushes[0] [N s], set through its force
  PushDirection,  // push.direction: an angle in the ground plane [deg] or a 3D vector
};

struct SweepAxis {
  std::string key;             // as written in the spec: "controller.R", "push.direction"
  std::string column;          // its results.csv column: `name`, else the key
  AxisTarget target = AxisTarget::ScenarioKey;
  std::vector<KeyStep> path;   // where the value goes in the scenario tree
  std::vector<YAML::Node> values;  // in sweep order; scalars for ranges and samples
  std::string where;           // "spec.yaml:12:5: axes[1]", for messages
};

/// A summary.json field a run case reports, e.g. "pushes[0].impulse_norm".
struct SummaryOutput {
  std::string field;
  std::vector<KeyStep> path;
};

struct SweepSpec {
  std::string path;              // the spec file
  std::uint64_t hash = 0;        // FNV-1a of the spec file's bytes
  std::string scenario_path;     // the base scenario, resolved against the spec's folder
  YAML::Node scenario_tree;      // its tree with `set` and, for max_impulse, the push applied
  CaseKind kind = CaseKind::Run;
  std::vector<SummaryOutput> outputs;  // run cases
  MaxPushDef search;             // max_impulse cases: the search settings (the push itself
                                 // comes from each case's pushes[0])
  std::uint64_t seed = 1;        // of the random samples
  std::vector<SweepAxis> axes;   // the first varies slowest
  std::size_t case_count = 1;    // the product of the axes' sizes
  // the files the cases read (URDF, meshes, postures), hashed once for all of them
  std::shared_ptr<engine::FileDigestCache> digests = std::make_shared<engine::FileDigestCache>();
};

/// Most cases a spec may expand to (a typo in a step should not plan a year of runs).
inline constexpr std::size_t kMaxSweepCases = 1000000;

/// Reads and checks a spec. It checks the spec's own structure; whether the axes' keys and
/// values mean something to the scenario is checked by loading cases (sweep_cases.hpp).
/// @throws engine::ScenarioError naming spec.yaml:line:col and the key.
SweepSpec loadSweepSpec(const std::string& path);

/// The case kind's name in the spec and the manifest: "run" or "max_impulse".
const char* caseKindName(CaseKind kind);

}  // namespace pushsim::app
