#include "app/outputs/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace sievelab {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> g_temporary_counter{0};

// Writes all of bytes to fd; false with errno set when the file system refuses.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A fresh file of our own beside target; its path in tmp. Throws WriteError.
int create_temporary(const fs::path& target, fs::path& tmp, mode_t mode) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    tmp = target;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(g_temporary_counter.fetch_add(1));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (fd >= 0) return fd;
    if (errno != EEXIST) throw WriteError(write_failure_text(tmp, errno));
  }
  throw WriteError(write_failure_text(tmp, EEXIST));
}

// The temporary written piece by piece (the first refusal stops the writing), flushed to disk,
// renamed over path; a failure removes the temporary and throws WriteError.
void write_pieces_atomically(const fs::path& path, bool executable, const std::function<void(const ByteSink&)>& produce) {
  fs::path tmp;
  const int fd = create_temporary(path, tmp, executable ? 0777 : 0666);
  bool written = true;
  int write_errno = 0;
  try {
    produce([&](std::string_view piece) {
      if (written && !write_all(fd, piece)) {
        written = false;
        write_errno = errno;
      }
    });
  } catch (...) {  // the producer's own failure: no temporary left behind
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (written && ::fsync(fd) != 0) {
    written = false;
    write_errno = errno;
  }
  const bool closed = ::close(fd) == 0;
  const int close_errno = errno;
  if (!written || !closed) {
    ::unlink(tmp.c_str());
    throw WriteError(write_failure_text(path, !written ? write_errno : close_errno));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {  // replaces a link at path, never its target
    const int rename_errno = errno;
    ::unlink(tmp.c_str());
    throw WriteError(write_failure_text(path, rename_errno));
  }
}

}  // namespace

std::string write_failure_text(const fs::path& path, int error) {
  const char* cause = nullptr;
  switch (error) {
    case ENOSPC: cause = "no space left on the device"; break;
    case EFBIG: cause = "file too large (the file system's or the process's file size limit, ulimit -f)"; break;
    case EDQUOT: cause = "disk quota exceeded"; break;
    case ELOOP: cause = "it is a symbolic link (not followed)"; break;
    default: cause = std::strerror(error);
  }
  return "cannot write " + path.string() + ": " + cause;
}

void write_file_atomically(const fs::path& path, std::string_view bytes, bool executable) {
  write_pieces_atomically(path, executable, [&](const ByteSink& sink) { sink(bytes); });
}

void write_file_atomically(const fs::path& path, const std::function<void(const ByteSink&)>& produce) {
  write_pieces_atomically(path, false, produce);
}

bool is_temporary_of(const std::string& name, const std::string& target) {
  const std::string prefix = target + ".tmp.";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  int dots = 0;
  for (std::size_t k = prefix.size(); k < name.size(); ++k) {
    if (name[k] == '.') ++dots;
    else if (name[k] < '0' || name[k] > '9') return false;
  }
  return dots == 1;
}

void remove_stale_temporaries(const fs::path& dir, const std::vector<std::string>& targets) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    bool ours = false;
    for (const std::string& target : targets) ours = ours || is_temporary_of(name, target);
    if (ours && e.is_regular_file(ec) && !e.is_symlink(ec)) fs::remove(e.path(), ec);
  }
}

OutputStream::OutputStream(const fs::path& path, Mode mode) : path_(path) {
  const int flags = mode == Mode::create ? O_WRONLY | O_CREAT | O_EXCL : O_WRONLY | O_APPEND;
  fd_ = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) throw WriteError(write_failure_text(path, errno));
}

OutputStream::~OutputStream() {
  // what was added since the last flush, on a best-effort basis: flush() is where errors show
  if (fd_ < 0) return;
  write_all(fd_, buffer_);
  ::close(fd_);
}

void OutputStream::flush() {
  const bool ok = write_all(fd_, buffer_);
  buffer_.clear();
  if (!ok) throw WriteError(write_failure_text(path_, errno));
}

}  // namespace sievelab
