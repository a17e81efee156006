// `sievelab report SOURCE --out DIR [--seeds N] [-j N] [--set k=v] [--no-stamp] [--no-key]`: an
// HTML report, DIR/index.html, one self-contained file with its pictures embedded (the PNGs
// residue.png, blocking.png, <point>_oblique.png, <point>_top.png also beside it), and copies of
// the sweep's aggregate.csv and sweep.json. The frames are drawn from each point's first
// finished run's state.bin (else its particles.csv), with a stamp and a key.
// SOURCE is a sweep folder (it has sweep.json), a figure name (fig6: every preset fig6_*), or a
// preset or scene file. A figure or preset is first run as a sweep over its presets x --seeds
// into DIR/runs; a second report into the same DIR runs only what is missing.
// The report needs the off-screen renderer: a build without it refuses with exit 2 before
// running anything (a report without its figures is not worth attaching).
#pragma once
#include <string>
#include <vector>

#include "app/sweep/sweep_grid.hpp"

namespace sievelab {

struct ReportOptions {
  std::string source;
  std::string out_dir;
  int seeds = kDefaultSeeds;
  int parallel = 1;
  std::vector<std::string> sets;
  bool force = false;
  bool quiet = false;
  bool stamp = true, key = true;  // over the frames (render/frame_annotation.hpp)
};

// The presets a figure name stands for: "fig6" -> fig6_woven_20hz, ...; a preset's own name
// or an existing scene file -> itself; else empty.
std::vector<std::string> report_scenes(const std::string& source);

int report_command(const ReportOptions& options);

}  // namespace sievelab
