// The paper's findings as testable claims: each as the paper states it, the presets behind it
// (assets/scenes) and, per claim, the statistic and the rule of verdict.hpp.
#pragma once
#include <string>
#include <vector>

#include "app/reproduce/run_measures.hpp"
#include "app/reproduce/verdict.hpp"

namespace sievelab {

// c * (the seed mean of a per-run measure of one preset)
struct Term {
  std::string preset = "";
  double coefficient = 1;
  RunMeasure measure;
};

struct ClaimSpec {
  std::string statement;  // the claim in words ("R(2 s) at 36 Hz below 20 Hz")
  std::string statistic;  // L in words
  double constant = 0;    // c0 of L
  std::vector<Term> terms;
  Claim claim;
  std::string unit = "";  // of L ("", "1/s", "m/s")
};

struct Finding {
  std::string id;       // what `sievelab reproduce` takes: "fig6", "fig11-13", ...
  std::string figure;   // "Fig. 6"
  std::string paper;    // the finding as the paper states it
  std::vector<ClaimSpec> claims;
};

const std::vector<Finding>& paper_findings();
const Finding* find_finding(const std::string& id);
std::string finding_ids();  // "fig6, fig7a, ..." for messages

// The presets the findings need, each once, in the order they first appear.
std::vector<std::string> presets_of(const std::vector<const Finding*>& findings);

}  // namespace sievelab
