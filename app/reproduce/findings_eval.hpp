// The findings judged on a reproduce folder's finished runs (DIR/<preset>/seed-<n>/, as
// `sievelab sweep` lays them out), and the result as Markdown, HTML and JSON.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/reproduce/findings.hpp"

namespace sievelab {

struct ClaimResult {
  const ClaimSpec* spec = nullptr;
  Estimate estimate;
  Verdict verdict = Verdict::inconclusive;
  std::vector<std::pair<std::string, MeanStd>> values;  // per term: "preset: measure", its seed mean and spread
};

struct FindingResult {
  const Finding* finding = nullptr;
  std::vector<ClaimResult> claims;
  Verdict verdict = Verdict::inconclusive;
};

// The finished runs of each preset (preset name -> one RunData per finished seed).
using RunsByPreset = std::map<std::string, std::vector<RunData>>;

FindingResult judge_finding(const Finding& finding, const RunsByPreset& runs);

struct FindingsReport {
  std::string command;              // how it was made
  std::vector<std::string> sets;    // the overrides of every run (the choice under test)
  int seeds = 0;                    // asked for
  std::map<std::string, int> finished;  // preset -> finished seeds
  std::vector<FindingResult> results;
  std::string generated_utc;
};

std::string findings_markdown(const FindingsReport& report);
std::string findings_html(const FindingsReport& report);
std::string findings_json(const FindingsReport& report);

}  // namespace sievelab
