#include "tools/harness/run/vehicle_run_report.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

namespace ttdyn::harness {

void add_contact_diagnostics(const system::ProfileWheelsetContact& contact, RunInfo& info) {
  info.diagnostics.emplace_back("multi_patch_wheel_evaluations",
                                std::to_string(contact.multi_patch_evaluations()));
  const auto lifts = contact.wheel_lifts();
  info.diagnostics.emplace_back("lifted_wheel_evaluations",
                                std::to_string(lifts.wheel_evaluations));
  info.diagnostics.emplace_back("lifted_wheelset_evaluations",
                                std::to_string(lifts.wheelset_evaluations));
  if (lifts.wheelset_evaluations > 0)
    info.diagnostics.emplace_back("lifted_wheelset_first_time",
                                  fmt::format("{:.6e}", lifts.first_wheelset_time));
  const auto c = contact.conformal_clamps();
  info.diagnostics.emplace_back("conformal_clamp_patches", std::to_string(c.patches));
  if (c.patches == 0) return;
  info.diagnostics.emplace_back("conformal_clamp_min_curvature_ratio",
                                fmt::format("{:.6e}", c.min_curvature_ratio));
  info.diagnostics.emplace_back("conformal_clamp_worst_time", fmt::format("{:.6e}", c.worst_time));
}

void add_connection_energy_diagnostics(const system::Train& train, RunInfo& info) {
  auto add = [&info](int k, const char* key, double value) {
    info.diagnostics.emplace_back(fmt::format("connection{}_{}", k + 1, key),
                                  fmt::format("{:.6e}", value));
  };
  for (int k = 0; k < train.connections(); ++k) {
    const coupling::ConnectionEnergyLedger& e = train.connection_energy(k);
    add(k, "work_on_cars_J", e.work_on_cars());
    add(k, "work_on_frames_J", e.work_on_frame());
    add(k, "dissipated_J", e.dissipated());
    add(k, "stored_change_J", e.stored_change());
    add(k, "max_stored_J", e.max_stored_energy());
    add(k, "balance_residual_J", e.residual());
    add(k, "balance_relative_residual", e.relative_residual());
    add(k, "min_damper_dissipation_W",
        std::min(e.min_damper_dissipation(0), e.min_damper_dissipation(1)));
    add(k, "damper_L_rms_stroke_rate_m_per_s", e.rms_damper_stroke_rate(0));
    add(k, "damper_R_rms_stroke_rate_m_per_s", e.rms_damper_stroke_rate(1));
    add(k, "mean_dissipated_power_W", e.mean_dissipated_power());
    add(k, "diaphragm_mean_stored_J", e.mean_diaphragm_energy());
    add(k, "diaphragm_max_stored_J", e.max_diaphragm_energy());
  }
}

void add_static_metrics(const system::CoupledStaticResult& st, const system::CoupledStepLimit& lim,
                        const system::ProfileWheelsetContact& contact, int cars, bool moving_rails,
                        system::ChannelTable& metrics) {
  double load_sum = 0.0, weight = 0.0;
  for (const auto& car : st.cars) {
    load_sum += car.wheel_load_sum;
    weight += car.total_weight;
  }
  add_metric(metrics, "static.wheel_load_sum", "N", load_sum);
  add_metric(metrics, "static.total_weight", "N", weight);
  add_metric(metrics, "static.contact_height_offset", "m", contact.static_height_offset());
  for (int k = 0; k < cars; ++k)
    for (int w = 0; w < 4; ++w)
      for (int side = 0; side < 2; ++side)
        add_metric(metrics, fmt::format("static.car{}.ws{}.{}.P", k + 1, w + 1, side ? "R" : "L"),
                   "N", st.wheel_loads[k][w][side]);
  if (moving_rails) {
    add_metric(metrics, "static.coupled_iterations", "1", st.iterations);
    add_metric(metrics, "static.car_relative_residual", "1", st.car_relative_residual);
    add_metric(metrics, "static.track_relative_residual", "1", st.track.relative_residual);
    for (int k = 0; k < cars; ++k)
      for (int w = 0; w < 4; ++w)
        for (int side = 0; side < 2; ++side)
          add_metric(metrics,
                     fmt::format("static.car{}.ws{}.{}.rail_z", k + 1, w + 1, side ? "R" : "L"), "m",
                     st.rails[k][w][side].pose.z);
    add_metric(metrics, "dt_limit", "s", lim.dt_limit);
  }
  if (cars > 1)
    add_metric(metrics, "static.max_connection_force", "N", st.max_connection_force);
}

}  // namespace ttdyn::harness
