#include "app/reproduce/findings_eval.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/outputs/number_format.hpp"
#include "app/report/report_html.hpp"

namespace sievelab {

namespace {

// Per run of `preset`, the sum of the claim's terms on that preset (terms on one preset are
// one run's numbers, so they are combined before the seed statistics).
MeanStd preset_part(const ClaimSpec& c, const std::string& preset, const std::vector<RunData>& runs) {
  std::vector<double> values;
  for (const RunData& run : runs) {
    double v = 0;
    for (const Term& t : c.terms)
      if (t.preset == preset) v += t.coefficient * evaluate(t.measure, run);
    if (std::isfinite(v)) values.push_back(v);
  }
  return mean_std(values);
}

ClaimResult judge_claim(const ClaimSpec& c, const RunsByPreset& runs) {
  static const std::vector<RunData> none;
  ClaimResult out;
  out.spec = &c;
  std::vector<WeightedMean> parts;
  std::set<std::string> seen;
  for (const Term& t : c.terms) {
    const auto it = runs.find(t.preset);
    const std::vector<RunData>& mine = it == runs.end() ? none : it->second;
    std::vector<double> values;
    for (const RunData& run : mine)
      if (const double v = evaluate(t.measure, run); std::isfinite(v)) values.push_back(v);
    out.values.push_back({t.preset + ": " + t.measure.describe(), mean_std(values)});
    if (seen.insert(t.preset).second) parts.push_back({1.0, preset_part(c, t.preset, mine)});
  }
  out.estimate = estimate(c.constant, parts);
  out.verdict = judge(out.estimate, c.claim);
  return out;
}

std::string number(double x, int digits = 3) {
  if (!std::isfinite(x)) return "–";
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

std::string estimate_text(const ClaimResult& r) {
  const std::string unit = r.spec->unit.empty() ? "" : " " + r.spec->unit;
  if (!std::isfinite(r.estimate.value)) return "no finished runs";
  return number(r.estimate.value) + " ± " + number(r.estimate.se, 2) + unit + " (SE; " +
         std::to_string(r.estimate.n_min) + (r.estimate.n_min == 1 ? " seed)" : " seeds)");
}

std::string rule_text(const ClaimSpec& c) {
  const std::string unit = c.unit.empty() ? "" : " " + c.unit;
  if (c.claim.kind == ClaimKind::positive) return "L > 0 (margin " + number(c.claim.margin) + unit + ")";
  return "|L| ≤ " + number(c.claim.margin) + unit;
}

std::string values_text(const ClaimResult& r, const char* separator) {
  std::string out;
  for (const auto& [name, m] : r.values) out += (out.empty() ? "" : separator) + name + " = " + mean_std_text(m);
  return out;
}

std::string md_cell(std::string text) {
  for (std::size_t k = 0; (k = text.find('|', k)) != std::string::npos; k += 2) text.replace(k, 1, "\\|");
  return text;
}

const char* kRuleText =
    "Each claim is a statistic L, a linear combination of seed means (one per preset, over its finished seeds), "
    "with SE = sqrt(sum c² s²/n). A claimed difference (L > 0) is *reproduced* when L − 2 SE > 0, *not "
    "reproduced* when L + 2 SE is below the margin (the least difference the paper's curves would show, or the "
    "other sign), otherwise *inconclusive*. A claimed likeness (|L| ≤ margin) is reproduced when |L| + 2 SE ≤ "
    "margin, not reproduced when |L| − 2 SE > margin. Fewer than two seeds: inconclusive. A finding is "
    "reproduced when all its claims are, not reproduced when any is not.";

}  // namespace

FindingResult judge_finding(const Finding& finding, const RunsByPreset& runs) {
  FindingResult out;
  out.finding = &finding;
  std::vector<Verdict> verdicts;
  for (const ClaimSpec& c : finding.claims) {
    out.claims.push_back(judge_claim(c, runs));
    verdicts.push_back(out.claims.back().verdict);
  }
  out.verdict = combine(verdicts);
  return out;
}

std::string findings_markdown(const FindingsReport& report) {
  std::ostringstream md;
  md << "# The paper's findings, reproduced\n\n";
  md << "Made by `" << report.command << "` on " << report.generated_utc << ".\n";
  md << "Overrides of every run: " << (report.sets.empty() ? "none (the presets as they are)" : "`" + [&] {
    std::string s;
    for (const std::string& k : report.sets) s += (s.empty() ? "" : " ") + k;
    return s;
  }() + "`") << ". Seeds asked for: " << report.seeds << "; finished per preset:";
  for (const auto& [preset, n] : report.finished) md << " " << preset << " " << n << ";";
  md << "\n\n" << kRuleText << "\n\n";
  md << "| finding | the paper says | verdict |\n|---|---|---|\n";
  for (const FindingResult& f : report.results)
    md << "| " << f.finding->figure << " (`" << f.finding->id << "`) | " << md_cell(f.finding->paper) << " | **"
       << to_string(f.verdict) << "** |\n";
  md << "\n| finding | claim | statistic L | rule | L (ours) | values (seed mean ± std) | verdict |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const FindingResult& f : report.results)
    for (const ClaimResult& c : f.claims)
      md << "| " << f.finding->id << " | " << md_cell(c.spec->statement) << " | " << md_cell(c.spec->statistic) << " | "
         << md_cell(rule_text(*c.spec)) << " | " << estimate_text(c) << " | " << md_cell(values_text(c, "; ")) << " | "
         << to_string(c.verdict) << " |\n";
  return md.str();
}

std::string findings_html(const FindingsReport& report) {
  std::ostringstream h;
  const auto cls = [](Verdict v) {
    return v == Verdict::reproduced ? "yes" : v == Verdict::not_reproduced ? "no" : "maybe";
  };
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sievelab: the paper's findings"
       "</title>\n<style>body{font-family:sans-serif;max-width:80em;margin:2em auto;padding:0 1em;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .5em;vertical-align:top;"
       "font-size:.9em}th{background:#eee}.yes{background:#d7f0d2}.no{background:#f6d2d0}.maybe{background:#f3ecc8}"
       "code{background:#f4f4f4}</style></head><body>\n";
  h << "<h1>The paper's findings, reproduced</h1>\n<p>Made by <code>" << html_escape(report.command) << "</code> on "
    << html_escape(report.generated_utc) << ". Seeds asked for: " << report.seeds << ".</p>\n<p>Overrides: ";
  if (report.sets.empty()) h << "none (the presets as they are)";
  for (const std::string& s : report.sets) h << "<code>" << html_escape(s) << "</code> ";
  h << "</p>\n<p>" << html_escape(kRuleText) << "</p>\n";
  h << "<table><tr><th>finding</th><th>the paper says</th><th>verdict</th></tr>\n";
  for (const FindingResult& f : report.results)
    h << "<tr><td>" << html_escape(f.finding->figure) << "</td><td>" << html_escape(f.finding->paper)
      << "</td><td class=\"" << cls(f.verdict) << "\">" << to_string(f.verdict) << "</td></tr>\n";
  h << "</table>\n<table><tr><th>finding</th><th>claim</th><th>statistic L</th><th>rule</th><th>L (ours)</th>"
       "<th>values (seed mean ± std)</th><th>verdict</th></tr>\n";
  for (const FindingResult& f : report.results)
    for (const ClaimResult& c : f.claims)
      h << "<tr><td>" << html_escape(f.finding->id) << "</td><td>" << html_escape(c.spec->statement) << "</td><td>"
        << html_escape(c.spec->statistic) << "</td><td>" << html_escape(rule_text(*c.spec)) << "</td><td>"
        << html_escape(estimate_text(c)) << "</td><td>" << html_escape(values_text(c, "; ")) << "</td><td class=\""
        << cls(c.verdict) << "\">" << to_string(c.verdict) << "</td></tr>\n";
  h << "</table>\n<p>Seeds finished per preset:";
  for (const auto& [preset, n] : report.finished) h << " " << html_escape(preset) << " " << n << ";";
  h << "</p>\n</body></html>\n";
  return h.str();
}

std::string findings_json(const FindingsReport& report) {
  nlohmann::ordered_json j;
  j["command"] = report.command;
  j["sets"] = report.sets;
  j["seeds"] = report.seeds;
  j["finished"] = report.finished;
  j["generated_utc"] = report.generated_utc;
  j["findings"] = nlohmann::ordered_json::array();
  const auto num = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
  for (const FindingResult& f : report.results) {
    nlohmann::ordered_json fj{{"id", f.finding->id}, {"figure", f.finding->figure}, {"paper", f.finding->paper},
                              {"verdict", to_string(f.verdict)}};
    fj["claims"] = nlohmann::ordered_json::array();
    for (const ClaimResult& c : f.claims)
      fj["claims"].push_back({{"statement", c.spec->statement}, {"statistic", c.spec->statistic},
                              {"value", num(c.estimate.value)}, {"se", num(c.estimate.se)},
                              {"n_min", c.estimate.n_min}, {"verdict", to_string(c.verdict)},
                              {"values", values_text(c, "; ")}});
    j["findings"].push_back(fj);
  }
  return j.dump(2) + "\n";
}

}  // namespace sievelab
