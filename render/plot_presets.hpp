// The three diagnostic plots of a screening run (DESIGN.md "Definitions"), one curve per run:
// residue R(t), blocked apertures B(t) and the relative velocity of large and small
// particles, as PlotSpecs for layout_plot / write_plot_png / the window.
#pragma once
#include <string>
#include <vector>

#include "core/sim/snapshot.hpp"
#include "render/plot_layout.hpp"

namespace sievelab {

struct RunCurve {
  std::string name;             // legend entry, e.g. "F = 28 Hz, A = 1.5 mm"
  std::vector<Sample> samples;  // in time order
  bool previous = false;        // an earlier run: grey, behind
  std::vector<CycleSample> cycles;  // completed vibration periods (blocking plot), may be empty
};

// Residue R (small particles still above the mesh / at t = 0) against time, y fixed to [0, 1].
PlotSpec residue_time_plot(const std::vector<RunCurve>& runs, const std::string& title = "Residue of small particles");
// Blocked apertures in percent of the countable ones against time (the paper's Fig. 13): for a
// run with periods, the period mean bold and the period maximum thin over the faint sampled
// B(t) (which swings within each period at Gamma > 1); without, the sampled curve alone.
PlotSpec blocking_time_plot(const std::vector<RunCurve>& runs, const std::string& title = "Mesh blocking");
// Mean vz of large minus small particles on the mesh, m/s, against time.
PlotSpec relative_velocity_plot(const std::vector<RunCurve>& runs,
                                const std::string& title = "Relative velocity, large - small");

// The time axis from 0 to the run's end (end_s > 0), not widened to a round tick: a curve that
// stops short of the right edge then means the run stopped early.
void end_time_axis_at(PlotSpec& spec, double end_s);

// Distinct colours for run k (Okabe & Ito's colour-blind-safe set, cycled).
PlotColour series_colour(int k);

}  // namespace sievelab
