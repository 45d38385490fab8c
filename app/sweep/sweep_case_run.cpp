#include "app/sweep/sweep_case_run.hpp"

#include <chrono>
#include <stdexcept>

#include "app/runner/headless_run.hpp"
#include "app/runner/max_push_search.hpp"
#include "app/sweep/sweep_cases.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace pushsim::app {
namespace {

// push_start: the push's start as a time [s], also when the spec gives a gait phase
const std::vector<std::string> kSearchFigures = {"impulse_recovered", "impulse_failed", "trials",
                                                 "capture_point_bound", "push_start"};

std::string number(double x) {
  std::string out;
  engine::appendNumber(out, x);
  return out;
}

void runSimulation(const SweepSpec& spec, const engine::Scenario& scenario, CaseResult& out) {
  SimLoop loop(scenario);
  const RunResult r = runHeadless(loop, RunOptions{});
  out.outcome = toString(r.status);
  // summary.json is JSON, which YAML reads
  const YAML::Node summary = YAML::Load(r.summary_json);
  for (const SummaryOutput& o : spec.outputs) {
    const std::optional<YAML::Node> v = findKeyPath(summary, o.path);
    if (!v) throw engine::ScenarioError(spec.path + ": outputs: summary.json of case " + std::to_string(out.id) +
                                        " has no field '" + o.field + "'");
    if (v->IsNull()) {
      out.figures.emplace_back();  // e.g. fall_time without a fall
    } else if (v->IsScalar()) {
      out.figures.push_back(v->Scalar());
    } else {
      throw engine::ScenarioError(spec.path + ": outputs: '" + o.field + "' is a list or map in summary.json; "
                                  "name one of its numbers (e.g. pushes[0].impulse_norm)");
    }
  }
}

void runSearch(const SweepSpec& spec, const engine::Scenario& scenario, CaseResult& out) {
  // the case's push, as the loader resolved it (a gait-phase start is a time now)
  const engine::PushDef& push = scenario.pushes.at(0);
  MaxPushDef def = spec.search;
  def.link = push.link;
  def.point_L = push.p_L;
  def.direction_W = push.direction_W;
  def.start = push.start;
  def.duration = push.duration;
  const MaxPushResult r = findMaxPush(scenario, def);
  out.outcome = r.bracketed && r.failed == 0.0 ? "fell_unpushed" : r.bracketed ? "bracketed" : "not_bracketed";
  out.figures = {number(r.recovered), number(r.failed), number(static_cast<double>(r.trials.size())),
                 number(r.capture_point_bound), number(push.start)};
}

}  // namespace

std::vector<std::string> resultColumns(const SweepSpec& spec) {
  std::vector<std::string> out = {"case"};
  for (const SweepAxis& a : spec.axes) out.push_back(a.column);
  out.push_back("outcome");
  if (spec.kind == CaseKind::Run) {
    for (const SummaryOutput& o : spec.outputs) out.push_back(o.field);
  } else {
    out.insert(out.end(), kSearchFigures.begin(), kSearchFigures.end());
  }
  out.push_back("wall_time");
  return out;
}

CaseResult runCase(const SweepSpec& spec, std::size_t id) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult out;
  out.id = id;
  const engine::Scenario scenario = loadCaseScenario(spec, id);
  try {
    if (spec.kind == CaseKind::Run) {
      runSimulation(spec, scenario, out);
    } else {
      runSearch(spec, scenario, out);
    }
  } catch (const engine::ScenarioError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    // a design that fails for these parameters is what the case found
    out.outcome = "error";
    out.error = e.what();
    const std::size_t n = spec.kind == CaseKind::Run ? spec.outputs.size() : kSearchFigures.size();
    out.figures.assign(n, "");
  }
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string caseRow(const SweepSpec& spec, const CaseResult& result) {
  const std::vector<std::size_t> idx = caseValueIndices(spec, result.id);
  std::string row = std::to_string(result.id);
  for (std::size_t a = 0; a < spec.axes.size(); ++a) row += "," + csvField(axisValueText(spec.axes[a].values[idx[a]]));
  row += "," + result.outcome;
  for (const std::string& f : result.figures) row += "," + csvField(f);
  row += "," + number(result.wall_time);
  return row;
}

}  // namespace pushsim::app
