// `sievelab reproduce [FINDING...] --seeds N -j J --out DIR [--set KEY=VALUE ...]`: the presets
// behind each finding (findings.hpp; none named: all) run over N seeds as a sweep into
// DIR/<preset>/seed-<n>/ (app/sweep: a rerun runs only what is not finished, Ctrl-C keeps what
// finished), then every finding judged on the finished runs (verdict.hpp) and written as
// DIR/findings.md, DIR/findings.html (one self-contained page) and DIR/findings.json.
// --set applies to every run: the open choice under test (e.g. contact.restitution_particle).
// --judge-only runs nothing and writes the tables from what has finished (runs made elsewhere,
// e.g. from DIR/jobs.txt, or still going).
// Exit: 2 naming an unknown finding, seeds < 1 or a bad --set before anything runs; 130 after
// Ctrl-C (the tables written from what finished); else as `sievelab sweep`.
#pragma once
#include <string>
#include <vector>

namespace sievelab {

struct ReproduceOptions {
  std::vector<std::string> findings;  // ids; empty: all
  std::vector<std::string> sets;
  int seeds = 5;
  int parallel = 1;
  std::string out_dir;
  bool force = false;
  bool quiet = false;
  bool list = false;                  // print the findings and their presets, run nothing
  bool judge_only = false;            // run nothing: the tables from the runs finished so far
};

int reproduce_command(const ReproduceOptions& options);

}  // namespace sievelab
