#include "app/outputs/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/frame_hook.hpp"

namespace sievelab {

namespace fs = std::filesystem;

FileLock::FileLock(const fs::path& path, Wait wait) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error("cannot create the lock file " + path.string() + ": " + std::strerror(errno));
  int rc;
  do rc = ::flock(fd, LOCK_EX | (wait == Wait::no ? LOCK_NB : 0));
  while (rc != 0 && errno == EINTR);
  if (rc != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) return;  // held by another process
    throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(error));
  }
  fd_ = fd;
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

bool folder_has_content(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != kLockFileName && name != kOutputRecordName) return true;
  }
  return false;
}

FileLock claim_output_folder(const fs::path& dir, bool force, const std::string& what, const HoldsOurOutputs& holds_ours) {
  if (dir.empty()) throw UsageError("--out DIR is required");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("--out " + dir.string() + ": exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("--out " + dir.string() + ": cannot create the folder: " + ec.message());
  FileLock lock(dir / kLockFileName, FileLock::Wait::no);
  if (!lock.locked())
    throw UsageError("--out " + dir.string() + ": another sievelab command is writing into this folder (it holds " +
                     (dir / kLockFileName).string() + "); refusing to mix its files with this " + what + "'s");
  if (force || !folder_has_content(dir) || (holds_ours && holds_ours(dir))) return lock;
  throw UsageError("--out " + dir.string() + ": folder is not empty" + (holds_ours ? " and holds no " + what : "") +
                   "; refusing to overwrite it (use --force to replace the outputs of a previous " + what + " there)");
}

namespace {

std::set<std::string> recorded_outputs(const fs::path& dir) {
  std::set<std::string> names;
  std::ifstream in(dir / kOutputRecordName);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) names.insert(line);
  return names;
}

}  // namespace

void remove_recorded_outputs(const fs::path& dir, const std::vector<std::string>& names) {
  const std::set<std::string> recorded = recorded_outputs(dir);
  std::error_code ec;
  for (const std::string& name : names)
    if (fs::symlink_status(dir / name, ec).type() != fs::file_type::not_found && !recorded.count(name))
      throw UsageError("--force: " + (dir / name).string() + " was not written by a sievelab run (" + kOutputRecordName +
                       " does not list it); refusing to remove it (move it away first)");
  for (const std::string& name : names)
    if (recorded.count(name)) fs::remove(dir / name, ec);
  remove_stale_temporaries(dir, names);
}

void record_outputs(const fs::path& dir, const std::vector<std::string>& names) {
  std::set<std::string> recorded = recorded_outputs(dir);
  const std::size_t before = recorded.size();
  recorded.insert(names.begin(), names.end());
  if (recorded.size() == before && fs::exists(dir / kOutputRecordName)) return;
  std::string text;
  for (const std::string& name : recorded) text += name + "\n";
  write_file_atomically(dir / kOutputRecordName, text);
}

}  // namespace sievelab
