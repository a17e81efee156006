// Up-front refusal: a scene that a stability guard would stop early, or that would run with
// contacts the step cannot resolve, is refused before its first step, with a message that names
// the cause and a setting (or dt) that would work. Called once by the World constructor, after
// the particles are placed and the critical time step is known (core/sim/world.cpp).
//
// The stages, in the order they run:
//   0. Cannot settle: a generated bed with particles.settle whose top would not fall onto the
//      closed shutter within kSettleMaxS at the scene's gravity (none at g = 0). SceneError on
//      gravity.g_mps2, naming particles.settle = false and the gravity that would do.
//   2. (placement, below), 3. (what overlaps release), then
//   1. Too soft for its impacts: the peak Hertz overlap of an elastic impact at the scene's
//      largest expected impact speed (Johnson eq. 11.22; the speed of time_step.hpp's report,
//      plus what initial overlaps release) passes the overlap guard (Model::overlap_limit of
//      the smaller radius) for the smallest and the largest particle, particle on particle and
//      on the mesh's sharpest feature. SceneError on material.youngs_modulus_pa (or
//      wall.youngs_modulus_pa), naming the modulus and the impact speed that would do.
//   2. Placed overlapping: an explicit particle overlapping another, a wall, a plane or the mesh
//      beyond the guard, or with its centre outside the column. SceneError on
//      particle[i].position_m, naming the distance that would do.
//   3. Overlaps within the guard release their elastic energy as speed: the Hertz contact at
//      that speed must still take kStepsPerContact steps, and its dashpot be resolved. StabilityError (like a dt above the
//      critical step; a warning with allow_unstable), naming the dt that would do.
#pragma once

#include <string>

#include "core/sim/simulation.hpp"

namespace sievelab {

class World;
struct Model;
struct Particles;

// Margin of the suggestions: a suggested setting brings the peak overlap to this fraction of
// the guard (the speed estimate is a worst case, the guard a hard stop).
inline constexpr double kPreflightMargin = 0.8;

void preflight(World& w, const SimulationOptions& options);

// Simulation::state_fault: the run's guards on a state as it is; empty when it passes.
std::string state_fault(const World& w);

// The critical time step of the model's particles (the smallest one's contacts at the scene's
// largest expected impact speed: its own speed, the fall of fall_height_m and twice the mesh's
// peak speed), and the dt the run uses (time.dt_s, or the pick of core/sim/auto_step.hpp).
// The one place the critical step is computed (core/contact/time_step.hpp for the formulas).
TimeStepReport time_step_report(const Model& m, const Particles& p, double fall_height_m);

}  // namespace sievelab
