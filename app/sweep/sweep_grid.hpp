// The grid of `sievelab sweep`: --vary axes, their Cartesian product as named points, and the
// child `sievelab run` command of each point and seed. Pure data, no processes (sweep_runner
// runs them), so the expansion and the names are unit-tested (tests/app/sweep_test.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sievelab {

// One --vary KEY=V1,V2,...: a scene key and the values it takes, as written (TOML or a bare word).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// Parses "vibration.frequency_hz=20,28,36"; throws UsageError for a missing '=', an empty key
// or an empty value. Does not check the key (resolve_points does, through the scene loader).
SweepAxis parse_vary(const std::string& text);

// One point of the grid: the scene it runs and the --set overrides that make it the point.
struct SweepPoint {
  std::string name;               // folder name: "frequency_hz=20,kind=woven", or a preset's name
  std::string scene;              // a scene file or a preset name
  std::vector<std::string> sets;  // "key=value", one per axis, in axis order
};

// The Cartesian product, the first axis varying slowest. No axes: one point named after the
// scene's file stem. Names use each key's last part ("frequency_hz"), or the whole key when two
// axes share it; characters a folder name should not hold become '_'.
std::vector<SweepPoint> expand_grid(const std::string& scene, const std::vector<SweepAxis>& axes);

// One point per scene (a figure's presets: `report fig6`), named after the scene's file stem.
std::vector<SweepPoint> scene_points(const std::vector<std::string>& scenes);

// One child run: a point at one seed, into out_dir.
struct SweepJob {
  std::size_t point = 0;          // index into the points
  std::uint64_t seed = 0;
  std::string out_dir;            // <sweep dir>/<point name>/seed-<seed>
  std::vector<std::string> sets;  // point sets, then the user's --set, then particles.seed (wins)
  std::vector<std::string> argv;  // the whole command, argv[0] the sievelab executable
};

inline constexpr const char* kSeedKey = "particles.seed";
// Seeds per point of `sweep`, `report` and `converge` unless --seeds says otherwise: three give a
// standard deviation to compare differences with, at three times the cost of one.
inline constexpr int kDefaultSeeds = 3;

struct JobSettings {
  std::string executable;                // absolute path of sievelab (/proc/self/exe)
  std::string sweep_dir;                 // absolute
  std::vector<std::string> user_sets;    // the sweep's own --set, for every point
  std::vector<std::uint64_t> seeds;      // particles.seed of each run, e.g. {1, 2, 3}
  bool particles_of_first_seed = false;  // output.particles=true for the first seed (report frames)
};

// Point-major: every seed of point 0, then of point 1, ...
std::vector<SweepJob> make_jobs(const std::vector<SweepPoint>& points, const JobSettings& settings);

// A shell word: as is when it is safe, else in single quotes ('\'' for a quote inside). A word
// with a control character (a newline would split jobs.txt's one command a line) is refused:
// UsageError.
std::string shell_quote(const std::string& word);
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace sievelab
