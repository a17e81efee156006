// The folder a command writes into (--out of run, sweep, report, converge, export): one lock
// and one "refusing to overwrite" rule for all of them.
//
// Lock: an advisory lock (flock) on DIR/.sievelab.lock, held from before the command looks at
// the folder until it exits (the kernel drops it when the process ends, however it ends). A
// second command into the same folder is refused with exit 2 naming the folder, so two runs
// never mix their files. The lock file stays in the folder; it is empty.
//
// Overwrite: a folder that is missing, empty (but for the lock file and the record below), or
// holds this command's earlier outputs (the command says how it knows them) is written into;
// anything else only with --force.
//
// Record: DIR/.sievelab-outputs lists, one name a line, the files a run wrote there. `--force`
// removes only files named in it (and their stale temporaries); a file of an output's name that
// the record does not list (the user's own) makes the run refuse, naming it.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sievelab {

inline constexpr const char* kLockFileName = ".sievelab.lock";
inline constexpr const char* kOutputRecordName = ".sievelab-outputs";

// An exclusive advisory lock on a file, released by the destructor (or the process's end).
class FileLock {
 public:
  enum class Wait { no, yes };
  // Creates path (never through a link) and locks it; locked() false when another process
  // holds it and wait is no. Throws std::runtime_error when path cannot be made.
  FileLock(const std::filesystem::path& path, Wait wait);
  ~FileLock();
  FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  FileLock& operator=(FileLock&&) = delete;
  bool locked() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Whether dir (which exists) holds a command's own earlier outputs.
using HoldsOurOutputs = std::function<bool(const std::filesystem::path& dir)>;

// Creates dir if needed and locks it for the caller's life; then applies the overwrite rule
// (see the file's head; what: "run", "sweep", ... names the kind of outputs in the message).
// Throws UsageError (exit 2): another command holds the folder, it is not a folder, or it is
// not empty and holds none of our outputs without force.
FileLock claim_output_folder(const std::filesystem::path& dir, bool force, const std::string& what,
                             const HoldsOurOutputs& holds_ours = {});

// Whether dir holds anything but the lock file and the record.
bool folder_has_content(const std::filesystem::path& dir);

// --force in a run's folder: removes the files among names that the record lists (and stale
// temporaries of all names); throws UsageError naming the first of names present but not
// recorded (a file the run did not write), before removing anything.
void remove_recorded_outputs(const std::filesystem::path& dir, const std::vector<std::string>& names);

// Adds names to dir's record (atomically), before the files are written.
void record_outputs(const std::filesystem::path& dir, const std::vector<std::string>& names);

}  // namespace sievelab
