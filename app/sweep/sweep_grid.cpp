#include "app/sweep/sweep_grid.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "app/outputs/frame_hook.hpp"  // UsageError

namespace sievelab {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A folder name is one path component that a shell word needs no quotes for, mostly.
std::string folder_safe(std::string s) {
  for (char& c : s)
    if (c == '/' || c == '\\' || c == ' ' || c == '"' || c == '\'' || c == '*' || c == '?' || c == '$' || c == '`')
      c = '_';
  return s;
}

std::string last_part(const std::string& key) { return key.substr(key.rfind('.') + 1); }

std::string scene_stem(const std::string& scene) {
  // a scene file loses its .toml; a preset's name is kept whole ("fig8_woven_a0.75mm")
  const std::filesystem::path path(scene);
  const std::string stem = path.extension() == ".toml" ? path.stem().string() : path.filename().string();
  return folder_safe(stem.empty() ? scene : stem);
}

}  // namespace

SweepAxis parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw UsageError("--vary " + text + ": expected KEY=V1,V2,... (e.g. vibration.frequency_hz=20,28,36)");
  SweepAxis axis;
  axis.key = trim(text.substr(0, eq));
  if (axis.key.empty()) throw UsageError("--vary " + text + ": the key is empty");
  std::string rest = text.substr(eq + 1);
  std::size_t start = 0;
  while (true) {
    const auto comma = rest.find(',', start);
    const std::string value = trim(rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (value.empty()) throw UsageError("--vary " + text + ": an empty value for " + axis.key);
    axis.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return axis;
}

std::vector<SweepPoint> expand_grid(const std::string& scene, const std::vector<SweepAxis>& axes) {
  if (axes.empty()) return {SweepPoint{scene_stem(scene), scene, {}}};
  std::map<std::string, int> short_uses;  // a last part two keys share is ambiguous in a name
  for (const SweepAxis& a : axes) ++short_uses[last_part(a.key)];
  std::vector<SweepPoint> points{SweepPoint{"", scene, {}}};
  for (const SweepAxis& axis : axes) {
    const std::string label = short_uses[last_part(axis.key)] > 1 ? axis.key : last_part(axis.key);
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (const std::string& value : axis.values) {
        SweepPoint q = p;
        if (!q.name.empty()) q.name += ',';
        q.name += folder_safe(label + "=" + value);
        q.sets.push_back(axis.key + "=" + value);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  return points;
}

std::vector<SweepPoint> scene_points(const std::vector<std::string>& scenes) {
  std::vector<SweepPoint> points;
  for (const std::string& s : scenes) points.push_back(SweepPoint{scene_stem(s), s, {}});
  return points;
}

std::vector<SweepJob> make_jobs(const std::vector<SweepPoint>& points, const JobSettings& settings) {
  std::vector<SweepJob> jobs;
  const std::filesystem::path dir(settings.sweep_dir);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < settings.seeds.size(); ++k) {
      SweepJob job;
      job.point = i;
      job.seed = settings.seeds[k];
      job.out_dir = (dir / points[i].name / ("seed-" + std::to_string(job.seed))).string();
      job.sets = points[i].sets;
      job.sets.insert(job.sets.end(), settings.user_sets.begin(), settings.user_sets.end());
      job.sets.push_back(std::string(kSeedKey) + "=" + std::to_string(job.seed));
      if (settings.particles_of_first_seed && k == 0) job.sets.push_back("output.particles=true");
      job.argv = {settings.executable, "run", points[i].scene};
      for (const std::string& s : job.sets) job.argv.insert(job.argv.end(), {"--set", s});
      job.argv.insert(job.argv.end(), {"--threads", "1", "--quiet", "--force", "--out", job.out_dir});
      jobs.push_back(std::move(job));
    }
  return jobs;
}

std::string shell_quote(const std::string& word) {
  // inside single quotes a newline is kept as it is: a job file's line would become two
  for (const char c : word)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw UsageError("a command-line word holds a control character (a newline?), which a one-line shell "
                       "command cannot carry (" + std::to_string(word.size()) + " bytes, starting '" +
                       word.substr(0, word.find_first_of("\n\r\t")).substr(0, 40) + "')");
  const bool safe = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_-.,/=:+@%").find(c) != std::string_view::npos;
  });
  if (safe) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& w : argv) {
    if (!out.empty()) out += ' ';
    out += shell_quote(w);
  }
  return out;
}

}  // namespace sievelab
