#include "app/runner/run_summary.hpp"

#include <cmath>
#include <cstdio>

#include "engine/log/json_writer.hpp"
#include "engine/world/push.hpp"

namespace pushsim::app {

std::string summaryJson(const SimLoop& loop, const RunResult& result) {
  const engine::Scenario& s = loop.scenario();
  char hash[32];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(s.hash));
  engine::JsonWriter j;
  j.beginObject();
  j.key("pushsim_version").value(PUSHSIM_VERSION);
  j.key("scenario").value(s.path);
  j.key("scenario_name").value(s.name);
  j.key("scenario_hash").value(hash);
  j.key("seed").value(static_cast<double>(s.seed));
  j.key("controller").value(s.controller.type);
  j.key("status").value(toString(result.status));
  if (!loop.numericalFailure().empty()) j.key("error").value(loop.numericalFailure());
  if (!loop.eventFailure().empty()) j.key("error").value(loop.eventFailure());
  j.key("fell").value(result.fell);
  j.key("fall_time");
  result.fell ? j.value(result.fall_time) : j.null();
  j.key("fall_reason").value(loop.fall().reason);
  j.key("sim_time").value(result.sim_time);
  j.key("ticks").value(static_cast<double>(loop.ticks()));
  j.key("pushes").beginArray();
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const engine::PushDef& p = s.pushes[i];
    j.beginObject();
    j.key("name").value(p.name);
    j.key("link").value(p.link);
    j.key("start").value(p.start);
    j.key("end").value(engine::pushEnd(p));
    j.key("peak_force").value(engine::peakForce(p));
    j.key("impulse").value(loop.pushImpulses()[i]);
    j.key("impulse_norm").value(loop.pushImpulses()[i].norm());
    j.key("planned_impulse_norm").value(engine::totalImpulse(p).norm());
    j.endObject();
  }
  j.endArray();
  if (const FaultInjector* faults = loop.faults()) {
    // what each fault was and when it acted (first and last tick; null if the run ended first)
    j.key("faults").beginArray();
    for (std::size_t i = 0; i < faults->faults().size(); ++i) {
      const engine::FaultDef& f = faults->faults()[i];
      j.beginObject();
      j.key("name").value(f.name);
      j.key("type").value(engine::toString(f.type));
      j.key("target").value(engine::faultTarget(f));
      j.key("start").value(f.start);
      j.key("end");
      std::isfinite(engine::faultEnd(f)) ? j.value(engine::faultEnd(f)) : j.null();
      j.key("first_active");
      std::isnan(faults->firstActive()[i]) ? j.null() : j.value(faults->firstActive()[i]);
      j.key("last_active");
      std::isnan(faults->lastActive()[i]) ? j.null() : j.value(faults->lastActive()[i]);
      j.endObject();
    }
    j.endArray();
  }
  j.key("max_com_deviation").value(result.max_com_deviation);
  j.key("final_com_deviation").value(result.final_com_deviation);
  j.key("max_sole_slide").beginObject();
  j.key("left").value(loop.maxSoleSlide()[0]);
  j.key("right").value(loop.maxSoleSlide()[1]);
  j.endObject();
  j.key("wall_contact").value(loop.firstWallContact() >= 0.0);
  j.key("first_wall_contact_time");
  loop.firstWallContact() >= 0.0 ? j.value(loop.firstWallContact()) : j.null();
  j.key("max_wall_force").value(loop.maxWallForce());
  if (const std::optional<WalkingFigures> w = loop.walkingFigures()) {
    j.key("walking").beginObject();
    j.key("steps_planned").value(static_cast<double>(w->steps_planned));
    j.key("steps_landed").value(static_cast<double>(w->steps_landed));
    j.key("max_landing_error").value(w->max_landing_error);
    j.key("early_touchdowns").value(static_cast<double>(w->early_touchdowns));
    j.key("late_touchdowns").value(static_cast<double>(w->late_touchdowns));
    j.key("missing_touchdowns").value(static_cast<double>(w->missing_touchdowns));
    j.key("unexpected_liftoffs").value(static_cast<double>(w->unexpected_liftoffs));
    j.key("max_plan_delay").value(w->max_plan_delay);
    j.key("zmp_rmse").value(w->zmp_rmse_norm);
    j.key("zmp_rmse_x").value(w->zmp_rmse.x());
    j.key("zmp_rmse_y").value(w->zmp_rmse.y());
    j.key("com_rmse_x").value(w->com_rmse.x());
    j.key("com_rmse_y").value(w->com_rmse.y());
    j.key("max_ik_residual").value(w->max_ik_residual);
    j.key("feedforward_fallbacks").value(static_cast<double>(w->feedforward_fallbacks));
    j.key("contact_changes").value(static_cast<double>(w->contact_changes));
    j.key("max_torque_jump_at_switch").value(w->max_torque_jump_at_switch);
    j.key("max_torque_jump_elsewhere").value(w->max_torque_jump_elsewhere);
    if (w->mpc) {
      j.key("mpc").beginObject();
      j.key("max_slack").value(w->max_mpc_slack);
      j.key("failed_solves").value(static_cast<double>(w->mpc_failures));
      j.key("recovery_walks").value(static_cast<double>(w->recovery_walks));
      j.key("retimed_steps").value(static_cast<double>(w->retimed_steps));
      j.endObject();
    }
    if (w->id_qp) {
      j.key("id_qp").beginObject();
      j.key("fallbacks").value(static_cast<double>(w->idqp_fallbacks));
      j.endObject();
    }
    if (w->hand) {
      j.key("hand").beginObject();
      j.key("reaches").value(static_cast<double>(w->hand_reaches));
      j.key("contacts_made").value(static_cast<double>(w->hand_contacts_made));
      j.key("contacts").beginArray();
      for (const WalkingFigures::HandContact& c : w->hand_contacts) {
        j.beginObject();
        j.key("point").value(static_cast<double>(c.point));
        j.key("start").value(c.start);
        j.key("end");
        if (c.end >= 0.0) {
          j.value(c.end);
        } else {
          j.null();
        }
        j.key("peak_force").value(c.peak_force);
        j.key("peak_force_ref").value(c.peak_force_ref);
        if (c.ended_by[0] != '\0') j.key("ended_by").value(c.ended_by);
        j.endObject();
      }
      j.endArray();
      j.endObject();
    }
    j.endObject();
  }
  j.key("wall_time").value(result.wall_time);
  j.key("real_time_factor").value(result.real_time_factor);
  j.endObject();
  return j.str();
}

}  // namespace pushsim::app
