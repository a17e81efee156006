// time.dt_s = "auto" for a model: the scene's kinds of contact, and the pick of
// core/contact/resolved_step.hpp for them.
#pragma once

#include <vector>

#include "core/contact/resolved_step.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

struct Model;
struct Particles;

// Every kind of contact the scene has, at impact_speed_mps along the normal and as much across
// it: each pair of the smallest and largest particle sizes (particle law), and each size on the
// mesh's feature with its own Hertz radius (a wire: Johnson's equivalent radius, woven_mesh.hpp;
// a bead; the plate's or the floor's face) and on a flat wall (column, shutter, planes: R* = r)
// with the wall law.
std::vector<SceneImpact> scene_impacts(const Model& m, const Particles& p, double impact_speed_mps);

// The pick for the model at the report's impact speed (plus extra_speed_mps), into
// report.dt_s and report.auto_step. A scene whose impacts no candidate resolves is refused:
// SceneError naming the restitution key of the contact that fails (time.dt_s for an
// undamped one).
void pick_auto_time_step(const Model& m, const Particles& p, TimeStepReport& report, double extra_speed_mps = 0);

}  // namespace sievelab
