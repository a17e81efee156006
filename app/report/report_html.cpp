#include "app/report/report_html.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>


namespace sievelab {

namespace {

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em; color: #1a1a1f; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccd; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #eef0f4; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.differs td { background: #fff6d8; }
img { max-width: 100%; border: 1px solid #ddd; }
.frames { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
.frames figure { margin: 0; } figcaption { font-size: 0.85em; color: #555; }
.note { background: #fff0f0; border: 1px solid #e0b0b0; padding: 0.5em 1em; }
code { background: #f3f3f6; padding: 0 0.2em; }
)";

std::string num(double x, const char* format = "%.3g") {
  if (!std::isfinite(x)) return "–";
  char text[48];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

std::string td(const std::string& text, bool number = false) {
  return std::string(number ? "<td class=\"num\">" : "<td>") + html_escape(text) + "</td>";
}

// The aggregate row nearest t_s (the curves sample every output.every_s).
const AggregateRow* row_at(const PointCurve& c, double t_s) {
  const AggregateRow* best = nullptr;
  for (const AggregateRow& r : c.rows)
    if (!best || std::abs(r.t_s - t_s) < std::abs(best->t_s - t_s)) best = &r;
  return best;
}

std::string results_table(const ReportData& d) {
  double t_end = 0;
  for (const PointCurve& c : d.curves)
    if (!c.rows.empty()) t_end = std::max(t_end, c.rows.back().t_s);
  std::vector<double> times;
  for (double t : {0.5, 1.0})
    if (t < t_end - 1e-9) times.push_back(t);
  times.push_back(t_end);
  std::string h = "<table><tr><th>point</th><th>seeds</th>";
  for (double t : times) h += "<th>R(" + num(t) + " s)</th>";
  h += "<th>B(" + num(t_end) + " s)</th></tr>\n";
  for (const PointCurve& c : d.curves) {
    h += "<tr>" + td(c.point);
    const AggregateRow* last = c.rows.empty() ? nullptr : &c.rows.back();
    h += td(last ? std::to_string(last->residue.n) : "0", true);
    for (double t : times) {
      const AggregateRow* r = row_at(c, t);
      h += td(r ? mean_std_text(r->residue) : "–", true);
    }
    h += td(last ? mean_std_text(last->blocked_fraction) : "–", true) + "</tr>\n";
  }
  return h + "</table>\n";
}

std::string runs_table(const ReportData& d) {
  std::string h = "<table><tr><th>point</th><th>seed</th><th>status</th><th>Δt (s)</th><th>critical Δt (s)</th>"
                  "<th>wall time (s)</th><th>of it stepping (s)</th><th>steps/s</th><th>real-time factor</th>"
                  "<th>threads</th></tr>\n";
  for (const ReportPoint& p : d.points)
    for (const ReportRun& r : p.runs)
      h += "<tr>" + td(p.name) + td(std::to_string(r.seed), true) + td(r.status) + td(num(r.dt_s), true) +
           td(num(r.critical_s), true) + td(num(r.wall_time_s, "%.1f"), true) +
           td(num(r.step_wall_time_s, "%.1f"), true) + td(num(r.steps_per_second, "%.0f"), true) +
           td(num(r.real_time_factor, "%.3f"), true) + td(std::to_string(r.threads), true) + "</tr>\n";
  return h + "</table>\n";
}

// Rows: every key; columns: the points. A row whose value differs between points is marked.
std::string parameters_table(const ReportData& d) {
  std::string h = "<table><tr><th>key</th>";
  for (const ReportPoint& p : d.points) h += "<th>" + html_escape(p.name) + "</th>";
  h += "</tr>\n";
  if (d.points.empty()) return h + "</table>\n";
  for (std::size_t k = 0; k < d.points[0].parameters.size(); ++k) {
    bool differs = false;
    for (const ReportPoint& p : d.points)
      differs |= k >= p.parameters.size() || p.parameters[k].second != d.points[0].parameters[k].second;
    h += std::string(differs ? "<tr class=\"differs\">" : "<tr>") + "<td><code>" +
         html_escape(d.points[0].parameters[k].first) + "</code></td>";
    for (const ReportPoint& p : d.points) h += td(k < p.parameters.size() ? p.parameters[k].second : "", true);
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string figure(const ReportData& d, const std::string& png, const std::string& caption) {
  const auto embedded = d.images.find(png);
  const std::string src = embedded == d.images.end() ? html_escape(png) : "data:image/png;base64," + base64(embedded->second);
  return "<figure><img src=\"" + src + "\" alt=\"" + html_escape(caption) + "\"><figcaption>" +
         html_escape(caption) + "</figcaption></figure>\n";
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k)
      group = group << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(group >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string mean_std_text(const MeanStd& m, int digits) {
  if (m.n == 0 || !std::isfinite(m.mean)) return "–";
  char text[64];
  if (m.n < 2 || !std::isfinite(m.std)) std::snprintf(text, sizeof text, "%.*f", digits, m.mean);
  else std::snprintf(text, sizeof text, "%.*f ± %.*f", digits, m.mean, digits, m.std);
  return text;
}

std::string report_html(const ReportData& d) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(d.title) +
                  "</title><style>" + kStyle + "</style></head><body>\n";
  h += "<h1>" + html_escape(d.title) + "</h1>\n";
  h += "<p>Source: <code>" + html_escape(d.source) + "</code>. " + html_escape(d.command) + "</p>\n";
  h += "<p>sievelab " SIEVELAB_VERSION ", generated " + html_escape(d.generated_utc) +
       ". Residue R: small particles still above the mesh over those at t = 0; B: blocked over countable "
       "apertures, sampled instantaneously (DESIGN.md). Means and sample standard deviations are over seeds.</p>\n";
  for (const std::string& n : d.notes) h += "<p class=\"note\">" + html_escape(n) + "</p>\n";

  h += "<h2>Points</h2>\n<table><tr><th>point</th><th>values</th><th>scene</th><th>overrides</th><th>description</th>"
       "</tr>\n";
  for (const ReportPoint& p : d.points) {
    std::string sets;
    for (const std::string& s : p.sets) sets += (sets.empty() ? "" : " ") + s;
    h += "<tr>" + td(p.name) + td(p.label) + td(p.scene) + td(sets) + td(p.description) + "</tr>\n";
  }
  h += "</table>\n";

  h += "<h2>Residue against time</h2>\n";
  if (!d.residue_png.empty()) h += figure(d, d.residue_png, "Residue R(t): seed mean (line) and ± 1 s.d. (band)");
  h += "<h2>Blocked apertures against time</h2>\n";
  if (!d.blocking_png.empty())
    h += figure(d, d.blocking_png, "Blocked apertures B(t) in % of the countable ones: seed mean and ± 1 s.d. B is "
                                "sampled instantaneously every output.every_s, whatever the phase of the vibration; "
                                "where the bed lifts off each cycle it swings from sample to sample, so compare its "
                                "envelope or a cycle mean with the paper's Fig. 13.");
  h += "<h2>Residue per point</h2>\n" + results_table(d);

  h += "<h2>Bed and blocking map at the end</h2>\n";
  for (const ReportPoint& p : d.points) {
    h += "<h3>" + html_escape(p.name) + "</h3>\n";
    if (p.oblique_png.empty()) {
      h += "<p>No frames: " + html_escape(p.frame_note) + "</p>\n";
      continue;
    }
    h += "<div class=\"frames\">" + figure(d, p.oblique_png, p.frame_note + ", oblique view (small spheres orange, large "
                                                                          "blue)") +
         figure(d, p.top_png, p.frame_note + ", top view: the blocking map (its key gives the colours)") + "</div>\n";
  }
  h += "<h2>Runs: time step and cost</h2>\n" + runs_table(d);
  h += "<h2>Every parameter of the scene</h2>\n<p>Rows that differ between points are shaded.</p>\n" +
       parameters_table(d);
  h += "<p>Curves as CSV: <a href=\"aggregate.csv\">aggregate.csv</a>; the grid: <a href=\"sweep.json\">sweep.json</a>."
       "</p>\n</body></html>\n";
  return h;
}

}  // namespace sievelab
