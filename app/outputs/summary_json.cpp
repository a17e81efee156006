#include "app/outputs/summary_json.hpp"


#include <nlohmann/json.hpp>

#include "app/outputs/atomic_write.hpp"
#include "core/sim/energy.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

namespace {

using nlohmann::ordered_json;

ordered_json sample_json(const Sample& s) {
  return {{"t_s", s.t_s},
          {"residue", s.residue},
          {"blocked_fraction", s.blocked_fraction},
          {"rel_velocity_mps", s.rel_velocity_mps},
          {"small_bottom_fraction", s.small_bottom_fraction},
          {"particles_left", s.particles_left},
          {"blocked_apertures", s.blocked_apertures},
          {"small_reached_bottom_fraction", s.small_reached_bottom_fraction},
          {"small_touched_mesh_fraction", s.small_touched_mesh_fraction}};
}

// The mean wall time of each stage per step, in microseconds, and their sum.
ordered_json stage_times_json(const StageTimes& t) {
  const double per_step_us = t.steps > 0 ? 1e6 / static_cast<double>(t.steps) : 0;
  ordered_json stages = ordered_json::object();
  for (int k = 0; k < kStageCount; ++k) stages[stage_name(static_cast<Stage>(k))] = t.seconds[k] * per_step_us;
  return {{"steps", t.steps}, {"us_per_step", stages}, {"sum_us_per_step", t.total_s() * per_step_us}};
}

ordered_json blocking_json(const BlockingSummary& b) {
  return {{"cycles", b.cycles},
          {"cycle_mean", b.cycle_mean},
          {"persistent_mean", b.persistent_mean},
          {"last_window_s", b.window_s},
          {"cycles_last", b.cycles_last},
          {"cycle_mean_last", b.cycle_mean_last},
          {"cycle_max_last", b.cycle_max_last},
          {"persistent_last", b.persistent_last},
          {"plugs_started", b.plugs_started},
          {"plugged_fraction", b.plugged_fraction},
          {"distinct_plugs_mean", b.distinct_plugs_mean},
          {"dwell_mean_s", b.dwell_mean_s},
          {"longest_dwell_s", b.longest_dwell_s}};
}

ordered_json bed_bottom_json(const BedBottomSummary& b) {
  return {{"small_bottom_mean", b.small_bottom_mean},
          {"small_reached_bottom_mean", b.small_reached_bottom_mean},
          {"small_reached_bottom_final", b.small_reached_bottom_final},
          {"small_touched_mesh_mean", b.small_touched_mesh_mean},
          {"small_touched_mesh_final", b.small_touched_mesh_final}};
}

// "auto_pick": what time.dt_s = "auto" measured at its pick (core/contact/resolved_step.hpp);
// null for a fixed dt.
ordered_json time_step_json(const TimeStepReport& t) {
  const TimeStepReport::Auto& a = t.auto_step;
  ordered_json pick = nullptr;
  if (t.dt_auto)
    pick = {{"stability_cap_s", a.cap_s},
            {"restitution_error", a.restitution_error},
            {"duration_error", a.duration_error},
            {"tangential_error", a.tangential_error},
            {"margin_energy_error", a.margin_energy_error},
            {"worst_contact", a.worst_kind},
            {"binding", a.binding},
            {"contact_kinds", a.kinds},
            {"impact_steps", a.probe_steps}};
  return {{"rayleigh_s", t.rayleigh_s},
          {"hertz_contact_s", t.hertz_contact_s},
          {"dashpot_s", t.dashpot_s},  // inf (no damping) is written as null
          {"impact_speed_mps", t.impact_speed_mps},
          {"critical_s", t.critical_s},
          {"dt_s", t.dt_s},
          {"dt_auto", t.dt_auto},
          {"auto_pick", pick}};
}

ordered_json energy_json(const EnergyLedger& e) {
  const EnergyBalance b = energy_balance(e);  // core/sim/energy.hpp: what was put through, the threshold
  return {{"kinetic_j", e.kinetic_j},     {"potential_j", e.potential_j}, {"elastic_j", e.elastic_j},
          {"work_in_j", e.work_in_j},     {"dissipated_j", e.dissipated_j}, {"initial_j", e.initial_j},
          {"residual_j", e.residual_j()}, {"reference_j", b.reference_j},  {"residual_relative", b.relative},
          {"warning_threshold", kEnergyWarningFraction}};
}

template <class T>
ordered_json or_null(const std::optional<T>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

}  // namespace

std::string summary_json_text(const RunSummary& s) {
  ordered_json j;
  j["sievelab_version"] = SIEVELAB_VERSION;
  j["scene"] = s.scene_name;
  j["scene_file"] = s.scene_source;
  j["overrides"] = s.overrides;
  j["threads"] = s.threads;
  j["cpu_path"] = cpu_clone_in_use();  // which build of the hot loops ran (core/util/cpu_clones.hpp)
  j["duration_s"] = s.duration_s;
  j["every_s"] = s.every_s;
  j["dt_s"] = s.time_step ? ordered_json(s.time_step->dt_s) : ordered_json(nullptr);
  j["critical_time_step"] = s.time_step ? time_step_json(*s.time_step) : ordered_json(nullptr);
  j["wall_time_s"] = s.wall_time_s;
  j["settle_wall_time_s"] = s.settle_wall_time_s;
  j["bed_from_cache"] = s.bed_from_cache;
  j["step_wall_time_s"] = s.step_wall_time_s;
  j["steps"] = s.steps;
  j["steps_per_second"] = s.steps_per_second();
  j["sim_time_s"] = s.sim_time_s;
  j["real_time_factor"] = s.real_time_factor();
  j["stage_times"] = s.stage_times ? stage_times_json(*s.stage_times) : ordered_json(nullptr);
  j["samples"] = s.samples;
  j["frames_written"] = or_null(s.frames_written);
  j["vtk_dumps"] = or_null(s.vtk_dumps);
  j["state_hash"] = s.state_hash.empty() ? ordered_json(nullptr) : ordered_json(s.state_hash);
  j["total_steps"] = s.total_steps;
  j["resumed_from_t_s"] = or_null(s.resumed_from_t_s);
  j["state_file"] = s.state_saved ? ordered_json("state.bin") : ordered_json(nullptr);
  j["final_residue"] = s.final_sample ? ordered_json(s.final_sample->residue) : ordered_json(nullptr);
  j["final_sample"] = s.final_sample ? sample_json(*s.final_sample) : ordered_json(nullptr);
  j["blocking"] = s.blocking ? blocking_json(*s.blocking) : ordered_json(nullptr);
  j["bed_bottom"] = s.bed_bottom ? bed_bottom_json(*s.bed_bottom) : ordered_json(nullptr);
  j["energy"] = s.energy ? energy_json(*s.energy) : ordered_json(nullptr);
  j["energy_warning"] = s.energy ? ordered_json(energy_balance(*s.energy).warning) : ordered_json(nullptr);
  j["warnings"] = s.warnings;
  j["partial"] = s.partial;
  j["stopped"] = s.stopped.empty() ? ordered_json(nullptr) : ordered_json(s.stopped);
  j["stopped_step"] = or_null(s.stopped_step);
  j["stopped_particle"] = or_null(s.stopped_particle);
  // NaN and infinity (a blown-up ledger) are written as null: JSON has no such numbers.
  return j.dump(2) + "\n";
}

void write_summary(const std::filesystem::path& path, const RunSummary& summary) {
  write_file_atomically(path, summary_json_text(summary));
}

}  // namespace sievelab
