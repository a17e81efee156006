// The settled-bed cache: a generated bed settles once per scene, not once per run.
//
// Settling (the bed falling onto the closed shutter until at rest) takes most of a short run's
// wall time, and it is the same for every run of a scene that differs only in what settling
// never sees: the vibration's frequency and amplitude (the mesh stands still while the bed
// settles), time.duration_s and the output settings. A run stores its bed, right after settling,
// as a state file (core/io/state_file.hpp) in the cache; a later run of such a scene loads it
// and restarts the vibration with its own settings (Simulation::restart_vibration), which gives
// the same bits as settling again: the same state_hash, the same files.
//
// An entry is keyed by the scene without those settings, the time step, and a fingerprint of
// the program itself (its executable's bytes): a rebuilt program, whose physics may have
// changed, never reads a bed settled by another build. An entry that cannot be read or does
// not match is a miss (the bed settles and the entry is written again), never an error; a
// cache that cannot be written costs only the time it would have saved.
//
// Where: $SIEVELAB_BED_CACHE if set ("off" turns the cache off), else
// $XDG_CACHE_HOME/sievelab/beds, else ~/.cache/sievelab/beds. `sievelab run --no-bed-cache`
// turns it off for one run.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "core/model/scene.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {


// The cache folder from the environment (see the file's head); empty when it is off or no
// folder can be named.
std::filesystem::path default_bed_cache_dir();

class BedCache {
 public:
  explicit BedCache(std::filesystem::path dir) : dir_(std::move(dir)) {}  // empty: no cache

  struct Settled {
    bool from_cache = false;  // the bed was loaded
    bool settled = false;     // the bed settled in this call
    bool stored = false;      // ... and was written to the cache
    bool cancelled = false;   // on_progress stopped settling: the bed is not settled
    std::string note;         // why a settled bed could not be stored, or why a cached one was not used
  };
  // Settles sim's bed (sim built from scene, not stepped), or loads it when the cache holds it,
  // and stores a bed it settled; before_settling is called first when the bed must settle (a
  // progress line: that takes seconds), on_progress during it (Simulation::settle: false stops
  // it). Nothing to do for a bed that needs no settling. StabilityError from settling passes
  // through. A loaded entry is checked by the run's guards (Simulation::state_fault): one that
  // fails them is removed, said in note (naming the cache), and the bed settles anew.
  Settled settle(Simulation& sim, const Scene& scene, const std::function<void()>& before_settling = {},
                 const SettleCallback& on_progress = {}) const;

  // The key of sim's bed: sim built from scene, not yet settled (its warnings so far are part
  // of it: building the bed warns of things, such as an allowed unstable dt, that can depend on
  // the vibration, and a hit must carry the warnings this scene gives). The text its state
  // file is saved for (Simulation::save_state).
  static std::string key_of(const Simulation& sim, const Scene& scene);

 private:
  std::filesystem::path entry(const std::string& key) const;
  // Loads the bed stored under key and restarts scene's vibration at t = 0; false on a miss
  // (sim unchanged then, or rebuilt from scene when a loaded entry failed the guards: why in note).
  bool load(Simulation& sim, const Scene& scene, const std::string& key, std::string& note) const;
  // Stores sim's bed, just settled, under key: an empty string, or why it could not.
  std::string store(const Simulation& sim, const std::string& key) const;

  std::filesystem::path dir_;
};

}  // namespace sievelab
