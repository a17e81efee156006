#include "core/io/state_file.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/io/state_cycles.hpp"
#include "core/sim/world.hpp"
#include "core/util/fnv.hpp"

namespace sievelab {

namespace {

constexpr char kMagic[8] = {'S', 'I', 'E', 'V', 'S', 'T', 'A', 'T'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

// The real-valued particle arrays, in the order they are stored.
template <class P>
auto real_arrays(P& p) {
  return Particles::real_arrays(p);
}

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// One pair of the neighbour list by the ids of its particles, with its spring.
struct SavedPair {
  std::uint64_t key;
  double xi[3];
  std::uint8_t touching;
  std::uint8_t pad[7];
};

// What the file holds, read in full before anything of the world is touched.
struct Saved {
  std::string scene_text;
  double dt_s = 0;
  double frequency_hz = 0, amplitude_m = 0;  // the model's (a live change moves them)
  Particles particles;
  double skin_m = 0;
  std::uint64_t builds = 0;
  std::vector<SavedPair> pairs;
  Vibration vibration;
  std::uint8_t shutter_closed = 0, settled = 0;
  double t_s = 0;
  std::uint64_t step = 0, settle_steps = 0;
  std::int32_t small_initial = 0, small_sieved = 0, large_leaked = 0;
  double removed_energy_j = 0, removed_work_j = 0, removed_dissipated_j = 0, initial_energy_j = 0;
  std::vector<ApertureState> apertures;
  std::vector<Sample> curve;
  std::vector<std::string> warnings;
  SpacedArray<double> elastic;
  SavedCycles cycles;
};

void put_vibration(ByteWriter& out, const Vibration& v) {
  for (double x : {v.phase_rad, v.t_s, v.f0_hz, v.a0_m, v.f1_hz, v.a1_m, v.ramp_start_s, v.ramp_s}) out.put(x);
  out.put<std::uint8_t>(v.running);
}
Vibration get_vibration(ByteReader& in) {
  Vibration v;
  for (double* x : {&v.phase_rad, &v.t_s, &v.f0_hz, &v.a0_m, &v.f1_hz, &v.a1_m, &v.ramp_start_s, &v.ramp_s})
    *x = in.get<double>();
  v.running = in.get<std::uint8_t>() != 0;
  return v;
}

void put_aperture(ByteWriter& out, const ApertureState& a) {
  out.put<std::int32_t>(a.index.i);
  out.put<std::int32_t>(a.index.j);
  out.put(a.centre_x_m);
  out.put(a.centre_y_m);
  out.put<std::uint8_t>(a.blocked);
  out.put(a.particle_id);
  out.put(a.blocked_since_s);
}
ApertureState get_aperture(ByteReader& in) {
  ApertureState a;
  a.index.i = in.get<std::int32_t>();
  a.index.j = in.get<std::int32_t>();
  a.centre_x_m = in.get<float>();
  a.centre_y_m = in.get<float>();
  a.blocked = in.get<std::uint8_t>() != 0;
  a.particle_id = in.get<std::uint32_t>();
  a.blocked_since_s = in.get<double>();
  return a;
}

void put_sample(ByteWriter& out, const Sample& s) {
  for (double x : {s.t_s, s.residue, s.blocked_fraction, s.rel_velocity_mps, s.small_bottom_fraction}) out.put(x);
  out.put<std::int32_t>(s.particles_left);
  out.put<std::int32_t>(s.blocked_apertures);
}
Sample get_sample(ByteReader& in) {
  Sample s;
  for (double* x : {&s.t_s, &s.residue, &s.blocked_fraction, &s.rel_velocity_mps, &s.small_bottom_fraction})
    *x = in.get<double>();
  s.particles_left = in.get<std::int32_t>();
  s.blocked_apertures = in.get<std::int32_t>();
  return s;
}

void put_payload(const World& w, const std::string& scene_text, ByteWriter& out) {
  const State& s = w.state;
  const Particles& p = s.particles;
  out.put_string(scene_text);
  out.put(w.model.dt_s);
  out.put(w.model.scene.vibration.frequency_hz);
  out.put(w.model.scene.vibration.amplitude_m);
  out.put<std::uint64_t>(p.size());
  for (const auto* v : real_arrays(p)) out.put_vec(*v);
  out.put_vec(p.id);
  out.put_vec(p.size_class);
  out.put_vec(p.wall);
  out.put_vec(p.wall_live);
  // the list by ids: its order is checked on load, its springs are put back by key
  const VerletList& l = s.neighbours;
  out.put(l.skin_m);
  out.put(l.builds);
  out.put<std::uint64_t>(l.pairs());  // a vector of SavedPair, put one by one
  for (std::size_t k = 0; k < l.pairs(); ++k) {
    SavedPair sp{};
    sp.key = pair_key(p.id[l.owner[k]], p.id[l.partner[k]]);
    std::memcpy(sp.xi, &l.xi[3 * k], sizeof sp.xi);
    sp.touching = l.touching[k];
    out.put(sp);
  }
  put_vibration(out, s.vibration);
  out.put<std::uint8_t>(s.shutter_closed);
  out.put<std::uint8_t>(s.settled);
  out.put(s.t_s);
  out.put(s.step);
  out.put(s.settle_steps);
  for (int n : {s.small_initial, s.small_sieved, s.large_leaked}) out.put<std::int32_t>(n);
  for (double e : {s.removed_energy_j, s.removed_work_j, s.removed_dissipated_j, s.initial_energy_j}) out.put(e);
  out.put<std::uint64_t>(s.apertures.size());
  for (const ApertureState& a : s.apertures) put_aperture(out, a);
  out.put<std::uint64_t>(s.curve.size());
  for (const Sample& c : s.curve) put_sample(out, c);
  out.put<std::uint64_t>(s.warnings.size());
  for (const std::string& t : s.warnings) out.put_string(t);
  out.put_vec(w.elastic);  // the energy ledger's elastic term as of the last force pass
  put_cycle_section(out, s);
}

Saved parse_payload(ByteReader& in) {
  Saved s;
  s.scene_text = in.get_string();
  s.dt_s = in.get<double>();
  s.frequency_hz = in.get<double>();
  s.amplitude_m = in.get<double>();
  const auto n = in.get<std::uint64_t>();
  Particles& p = s.particles;
  for (auto* v : real_arrays(p)) in.get_vec_into(*v);
  in.get_vec_into(p.id);
  in.get_vec_into(p.size_class);
  in.get_vec_into(p.wall);
  in.get_vec_into(p.wall_live);
  for (const auto* v : real_arrays(p))
    if (v->size() != n) throw StateFileError("state file is damaged: particle arrays of different lengths");
  if (p.id.size() != n || p.size_class.size() != n || p.wall.size() != n * kWallSlots || p.wall_live.size() != n)
    throw StateFileError("state file is damaged: particle arrays of different lengths");
  s.skin_m = in.get<double>();
  s.builds = in.get<std::uint64_t>();
  s.pairs = in.get_vec<SavedPair>();
  s.vibration = get_vibration(in);
  s.shutter_closed = in.get<std::uint8_t>();
  s.settled = in.get<std::uint8_t>();
  s.t_s = in.get<double>();
  s.step = in.get<std::uint64_t>();
  s.settle_steps = in.get<std::uint64_t>();
  s.small_initial = in.get<std::int32_t>();
  s.small_sieved = in.get<std::int32_t>();
  s.large_leaked = in.get<std::int32_t>();
  for (double* e : {&s.removed_energy_j, &s.removed_work_j, &s.removed_dissipated_j, &s.initial_energy_j})
    *e = in.get<double>();
  const auto apertures = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < apertures && !in.at_end(); ++k) s.apertures.push_back(get_aperture(in));
  if (s.apertures.size() != apertures) throw StateFileError("state file is damaged: the blocking map is cut short");
  const auto samples = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < samples && !in.at_end(); ++k) s.curve.push_back(get_sample(in));
  if (s.curve.size() != samples) throw StateFileError("state file is damaged: the residue curve is cut short");
  const auto warnings = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < warnings && !in.at_end(); ++k) s.warnings.push_back(in.get_string());
  if (s.warnings.size() != warnings) throw StateFileError("state file is damaged: its warnings are cut short");
  in.get_vec_into(s.elastic);
  s.cycles = get_cycle_section(in);
  check_cycle_section(s.cycles, s.apertures.size(), s.curve.size());
  if (!in.at_end()) throw StateFileError("state file is damaged: bytes after the last record");
  return s;
}

// Header checks, then the payload (its checksum first).
Saved parse_bytes(std::string_view bytes, const std::string& where) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw StateFileError(where + " is not a sievelab state file (no SIEVSTAT header)");
  ByteReader head(bytes.data() + sizeof kMagic, kHeaderBytes - sizeof kMagic);
  const auto version = head.get<std::uint32_t>();
  const auto mark = head.get<std::uint32_t>();
  const auto size = head.get<std::uint64_t>();
  const auto checksum = head.get<std::uint64_t>();
  if (version != kStateFormatVersion)
    throw StateFileError(where + " has state format version " + std::to_string(version) + "; this sievelab reads "
                         "version " + std::to_string(kStateFormatVersion));
  if (mark != kByteOrderMark) throw StateFileError(where + " was written on a machine of another byte order");
  const std::size_t have = bytes.size() - kHeaderBytes;
  if (size != have)
    throw StateFileError(where + " is " + (have < size ? "truncated" : "too long") + ": " + std::to_string(have) +
                         " bytes of state where its header says " + std::to_string(size));
  Fnv h;
  h.bytes(bytes.data() + kHeaderBytes, have);
  if (h.get() != checksum) throw StateFileError(where + " is damaged: its checksum does not match its contents");
  ByteReader in(bytes.data() + kHeaderBytes, have);
  try {
    return parse_payload(in);
  } catch (const StateFileError& e) {
    throw StateFileError(where + ": " + e.what());
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The list rebuilt from the positions of its last build, in the saved order, its springs back.
void restore_neighbours(World& w, const Saved& saved) {
  State& s = w.state;
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const SpacedArray<double> x = p.x, y = p.y, z = p.z;
  p.x = p.x0; p.y = p.y0; p.z = p.z0;
  const SpacedArray<std::uint32_t> ids = p.id;
  s.neighbours = VerletList{};
  s.neighbours.skin_m = saved.skin_m;
  s.alive.assign(n, 1);
  rebuild_neighbours(w);
  const VerletList& l = s.neighbours;
  bool same = p.id == ids && l.pairs() == saved.pairs.size();
  for (std::size_t k = 0; same && k < l.pairs(); ++k)
    same = pair_key(p.id[l.owner[k]], p.id[l.partner[k]]) == saved.pairs[k].key;
  if (!same)
    throw StateFileError("the neighbour list rebuilt from the saved positions differs from the saved one (was the "
                         "state written by another version of the engine?)");
  p.x = x; p.y = y; p.z = z;
  for (std::size_t k = 0; k < l.pairs(); ++k) {
    std::memcpy(&s.neighbours.xi[3 * k], saved.pairs[k].xi, sizeof saved.pairs[k].xi);
    s.neighbours.touching[k] = saved.pairs[k].touching;
  }
  s.neighbours.builds = saved.builds;
}

}  // namespace

std::string scene_text_differences(const std::string& saved, const std::string& now, int max_lines) {
  const std::vector<std::string> a = lines_of(saved), b = lines_of(now);
  std::string out, section;
  int found = 0;
  for (std::size_t k = 0; k < std::max(a.size(), b.size()) && found < max_lines; ++k) {
    const std::string& la = k < a.size() ? a[k] : std::string("(nothing)");
    const std::string& lb = k < b.size() ? b[k] : std::string("(nothing)");
    if (k < b.size() && !lb.empty() && lb.front() == '[') section = lb + " ";
    if (la == lb) continue;
    if (found++) out += "; ";
    out += section + "saved " + la + ", now " + lb;
  }
  return out;
}

void write_state(const World& w, const std::string& scene_text, const ByteSink& sink) {
  // Two passes over the world, the first for the payload's size and checksum that the header
  // gives before it: the state is never held whole beside the world.
  Fnv h;
  std::uint64_t size = 0;
  ByteWriter measure([&](std::string_view piece) {
    h.bytes(piece.data(), piece.size());
    size += piece.size();
  });
  put_payload(w, scene_text, measure);
  measure.flush();
  ByteWriter head;
  for (char c : kMagic) head.put(c);
  head.put(kStateFormatVersion);
  head.put(kByteOrderMark);
  head.put(size);
  head.put(h.get());
  sink(std::string_view(head.bytes().data(), head.bytes().size()));
  ByteWriter out(sink);
  put_payload(w, scene_text, out);
  out.flush();
}

std::string state_bytes(const World& w, const std::string& scene_text) {
  std::string bytes;
  write_state(w, scene_text, [&](std::string_view piece) { bytes.append(piece); });
  return bytes;
}

void read_state_bytes(World& w, std::string_view bytes, const std::string& scene_text, const std::string& where) {
  Saved saved = parse_bytes(bytes, where);
  if (saved.scene_text != scene_text)
    throw StateFileError(where + " was saved for a different scene or overrides: " +
                         scene_text_differences(saved.scene_text, scene_text));
  State& s = w.state;
  if (saved.dt_s != w.model.dt_s)
    throw StateFileError(where + " was saved with dt " + std::to_string(saved.dt_s) + " s, this scene gives " +
                         std::to_string(w.model.dt_s) + " s");
  bool same_map = saved.apertures.size() == s.apertures.size();
  for (std::size_t k = 0; same_map && k < s.apertures.size(); ++k)
    same_map = saved.apertures[k].index.i == s.apertures[k].index.i && saved.apertures[k].index.j == s.apertures[k].index.j;
  if (!same_map) throw StateFileError(where + ": its blocking map does not match this scene's apertures");

  // from here on nothing can fail but the list check, which restores the world it changed
  State before = std::move(s);
  try {
    s = State{};
    s.particles = std::move(saved.particles);
    s.aperture_lookup = before.aperture_lookup;
    s.lookup_half = before.lookup_half;
    restore_neighbours(w, saved);
  } catch (...) {
    s = std::move(before);
    throw;
  }
  s.vibration = saved.vibration;
  s.shutter_closed = saved.shutter_closed != 0;
  s.settled = saved.settled != 0;
  s.t_s = saved.t_s;
  s.step = saved.step;
  s.settle_steps = saved.settle_steps;
  s.small_initial = saved.small_initial;
  s.small_sieved = saved.small_sieved;
  s.large_leaked = saved.large_leaked;
  s.removed_energy_j = saved.removed_energy_j;
  s.removed_work_j = saved.removed_work_j;
  s.removed_dissipated_j = saved.removed_dissipated_j;
  s.initial_energy_j = saved.initial_energy_j;
  s.apertures = std::move(saved.apertures);
  s.curve = std::move(saved.curve);
  s.warnings = std::move(saved.warnings);
  w.elastic = std::move(saved.elastic);
  apply_cycle_section(s, std::move(saved.cycles));
  w.model.scene.vibration.frequency_hz = saved.frequency_hz;
  w.model.scene.vibration.amplitude_m = saved.amplitude_m;
}

}  // namespace sievelab
