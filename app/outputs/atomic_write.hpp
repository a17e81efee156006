// Every file the command line writes goes through here: whole files are written atomically
// (a temporary file created exclusively beside the target, written, flushed to disk, then
// renamed over the target), streamed files (the CSVs that grow sample by sample) through
// OutputStream. Neither ever follows a symbolic link it did not make: temporaries are created
// with O_CREAT | O_EXCL | O_NOFOLLOW under a name of their own (PATH.tmp.PID.N), so a link or
// file a user left at PATH.tmp is never written through or removed. A write that fails removes
// its temporary and throws WriteError naming the file and the cause (ENOSPC: "no space left on
// the device", EFBIG: "file too large", EDQUOT: "disk quota exceeded").
#pragma once
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/binary_stream.hpp"  // ByteSink

namespace sievelab {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "cannot write PATH: CAUSE" for errno value error (the cause in plain words).
std::string write_failure_text(const std::filesystem::path& path, int error);

// PATH written whole or not at all (see the file's head); the file gets mode 0666 & ~umask,
// or the executable bits too when executable. Throws WriteError.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes, bool executable = false);
// The same for bytes that `produce` hands to its sink piece by piece (a large state file is not
// held whole in memory); after a refused write the rest of the pieces are not written.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(const ByteSink&)>& produce);

// Whether name is a temporary of write_file_atomically for target (TARGET.tmp.PID.N): a
// killed process leaves them behind, the next writer holding the folder's lock removes them.
bool is_temporary_of(const std::string& name, const std::string& target);

// Removes the temporaries of the named files that a killed process left in dir (regular files
// only; the caller holds dir's lock, app/outputs/output_folder.hpp).
void remove_stale_temporaries(const std::filesystem::path& dir, const std::vector<std::string>& targets);

// A file written as it grows (a CSV of a run): created exclusively (a fresh file, never through
// a link) or opened for appending (a resumed run; never through a link), buffered, and written
// out by flush(). Throws WriteError naming the file and the cause.
class OutputStream {
 public:
  enum class Mode { create, append };
  OutputStream(const std::filesystem::path& path, Mode mode);
  ~OutputStream();
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;
  void write(std::string_view bytes) { buffer_ += bytes; }
  void flush();  // the buffer to the file (not to the disk: a crash may cut the last line)
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace sievelab
