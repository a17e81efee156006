// The report's pictures, drawn by the off-screen renderer (render/): the seed-mean curves of
// a sweep with a band of +-1 standard deviation (residue like the paper's Figs. 6-8 and 10,
// blocked apertures like Fig. 13), and frames of a run's final bed (oblique) and of its
// blocking map (top view). Without the renderer in the build each returns false and says so.
#pragma once
#include <string>
#include <vector>

#include "app/sweep/sweep_aggregate.hpp"

namespace sievelab {

struct Snapshot;

// True when this build can draw (SIEVELAB_HAVE_RENDER).
bool report_can_render();

enum class BandQuantity { residue, blocked_percent };
// One colour per point: its mean as a line, mean +- std as a light band of vertical strokes.
bool write_band_plot(const std::vector<PointCurve>& curves, BandQuantity quantity, const std::string& title,
                     const std::string& path, std::string* error);

// What the frames' stamp says and whether the stamp and key are drawn
// (render/frame_annotation.hpp).
struct BedFrameNotes {
  bool stamp = true, key = true;
  double frequency_hz = 0, amplitude_m = 0;
  std::string mesh;
};

// Two PNGs of one snapshot: oblique (the bed) and top (the blocking map: blocked apertures red,
// or coloured by plug dwell when the snapshot has dwell times).
bool write_bed_frames(const Snapshot& snapshot, const BedFrameNotes& notes, const std::string& oblique_path,
                      const std::string& top_path, std::string* error);

}  // namespace sievelab
