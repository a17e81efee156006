// The report's page: what `sievelab report` gathered (report_command.cpp) as one
// self-contained index.html (inline style, no scripts, the images embedded as data: URIs, so
// that the one file can be mailed or attached; the PNGs stay beside it too).
#pragma once
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/sweep/sweep_aggregate.hpp"

namespace sievelab {

struct ReportRun {
  std::uint64_t seed = 0;
  std::string status;  // from sweep.json ("ok", "failed (exit 3)", ...)
  bool finished = false;
  double wall_time_s = NAN, step_wall_time_s = NAN, steps_per_second = NAN, real_time_factor = NAN;
  double dt_s = NAN, critical_s = NAN;
  int threads = 0;
};

struct ReportPoint {
  std::string name, scene, description;
  std::string label;              // its own values in words (report_labels.hpp), or its name
  std::vector<std::string> sets;  // the point's overrides (and the sweep's)
  std::vector<ReportRun> runs;
  std::vector<std::pair<std::string, std::string>> parameters;  // every scene key, resolved
  std::string oblique_png, top_png;  // empty: no frames (frame_note says why)
  std::string frame_note;
};

struct ReportData {
  std::string title;
  std::string source;   // what report was given
  std::string command;  // the sweep's grid, in words
  std::string generated_utc;
  std::vector<ReportPoint> points;
  std::vector<PointCurve> curves;           // aggregate.csv, same order as points
  std::string residue_png, blocking_png;    // empty when not drawn
  std::vector<std::string> notes;           // problems met while gathering (shown at the top)
  std::map<std::string, std::string> images;  // PNG name -> its bytes, embedded as data: URIs
};

std::string report_html(const ReportData& data);

// Base64 of bytes (RFC 4648, section 4, with padding), for data: URIs.
std::string base64(const std::string& bytes);

// &, <, >, " as entities.
std::string html_escape(const std::string& text);

// "0.459 ± 0.029" (n ≥ 2), "0.459" (n = 1), "–" (n = 0)
std::string mean_std_text(const MeanStd& m, int digits = 3);

}  // namespace sievelab
