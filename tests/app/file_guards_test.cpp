// The writers' guards (app/outputs/atomic_write.hpp, output_folder.hpp): a failed write names
// its file and cause and leaves no temporary; no link is followed; a held folder is refused;
// --force removes only what the record lists.
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/frame_hook.hpp"
#include "app/outputs/output_folder.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = test_temp_dir("file_guards") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// While it lives, files may not grow past `bytes` (ulimit -f): a write past it fails with EFBIG
// (SIGXFSZ ignored, as a shell's ulimit leaves it for a process that handles it).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &signal_before_);
    getrlimit(RLIMIT_FSIZE, &limit_before_);
    rlimit small = limit_before_;
    small.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &small);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &limit_before_);
    sigaction(SIGXFSZ, &signal_before_, nullptr);
  }

 private:
  struct sigaction signal_before_ {};
  rlimit limit_before_{};
};

TEST(OutputStream, AFullDeviceIsNamedWithItsCause) {
  OutputStream out("/dev/full", OutputStream::Mode::append);
  out.write("a row\n");
  try {
    out.flush();
    FAIL() << "a write to /dev/full succeeded";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: no space left on the device");
  }
}

TEST(AtomicWrite, AFileTooLargeLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = fresh_dir("too_large");
  write_file_atomically(dir / "state.bin", "old");
  std::string message;
  try {
    const FileSizeLimit limit(1000);
    write_file_atomically(dir / "state.bin", std::string(5000, 'x'));
  } catch (const WriteError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("state.bin: file too large"), std::string::npos) << message;
  EXPECT_EQ(read_all(dir / "state.bin"), "old");
  EXPECT_EQ(entries(dir), 1) << "a temporary was left behind";
}

// Written in pieces (a state file): the pieces in order, or, once the file system refuses one,
// nothing of the rest, the old file kept and no temporary left.
TEST(AtomicWrite, PiecesAreWrittenInOrderOrNotAtAll) {
  const fs::path dir = fresh_dir("pieces");
  write_file_atomically(dir / "state.bin", [](const auto& sink) {
    for (const char* piece : {"one ", "two ", "three"}) sink(piece);
  });
  EXPECT_EQ(read_all(dir / "state.bin"), "one two three");
  std::string message;
  int offered = 0;
  try {
    const FileSizeLimit limit(1000);
    write_file_atomically(dir / "state.bin", [&](const auto& sink) {
      for (int k = 0; k < 10; ++k, ++offered) sink(std::string(600, 'x'));
    });
  } catch (const WriteError& e) {
    message = e.what();
  }
  EXPECT_EQ(offered, 10);  // the producer runs to its end; the writes after the refusal are skipped
  EXPECT_NE(message.find("state.bin: file too large"), std::string::npos) << message;
  EXPECT_EQ(read_all(dir / "state.bin"), "one two three");
  EXPECT_EQ(entries(dir), 1) << "a temporary was left behind";
  // a producer that fails itself leaves no temporary either
  EXPECT_THROW(write_file_atomically(dir / "state.bin", [](const auto& sink) {
                 sink("half");
                 throw std::runtime_error("the producer failed");
               }),
               std::runtime_error);
  EXPECT_EQ(read_all(dir / "state.bin"), "one two three");
  EXPECT_EQ(entries(dir), 1) << "a temporary was left behind";
}

TEST(AtomicWrite, NeverWritesThroughALinkAtTheOldTemporaryName) {
  const fs::path dir = fresh_dir("link");
  const fs::path outside = dir.parent_path() / "outside.txt";
  write_file_atomically(outside, "outside");
  fs::create_symlink(outside, dir / "summary.json.tmp");
  write_file_atomically(dir / "summary.json", "{}\n");
  EXPECT_EQ(read_all(outside), "outside");
  EXPECT_TRUE(fs::is_symlink(dir / "summary.json.tmp"));
  EXPECT_EQ(read_all(dir / "summary.json"), "{}\n");
  // a stream is never opened through a link either
  fs::create_symlink(outside, dir / "timeseries.csv");
  EXPECT_THROW(OutputStream(dir / "timeseries.csv", OutputStream::Mode::append), WriteError);
  EXPECT_THROW(OutputStream(dir / "timeseries.csv", OutputStream::Mode::create), WriteError);
  EXPECT_EQ(read_all(outside), "outside");
}

TEST(AtomicWrite, StaleTemporariesOfNamedFilesOnlyAreRemoved) {
  const fs::path dir = fresh_dir("stale");
  for (const char* name : {"state.bin.tmp.123.4", "state.bin.tmp", "notes.txt.tmp.1.2", "state.bin.tmp.x.1"})
    write_file_atomically(dir / name, "x");
  remove_stale_temporaries(dir, {"state.bin"});
  EXPECT_FALSE(fs::exists(dir / "state.bin.tmp.123.4"));
  for (const char* kept : {"state.bin.tmp", "notes.txt.tmp.1.2", "state.bin.tmp.x.1"}) EXPECT_TRUE(fs::exists(dir / kept)) << kept;
}

TEST(OutputFolder, AHeldFolderIsRefusedNamingIt) {
  const fs::path dir = fresh_dir("held");
  const FileLock first = claim_output_folder(dir, false, "run");
  ASSERT_TRUE(first.locked());
  try {
    claim_output_folder(dir, true, "run");
    FAIL() << "a second claim of a held folder succeeded";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + dir.string() + ": another sievelab command"), std::string::npos)
        << e.what();
  }
}

TEST(OutputFolder, ForceRemovesOnlyRecordedFiles) {
  const fs::path dir = fresh_dir("record");
  record_outputs(dir, {"timeseries.csv"});
  write_file_atomically(dir / "timeseries.csv", "t_s\n");
  write_file_atomically(dir / "notes.txt", "mine");
  EXPECT_THROW(claim_output_folder(dir, false, "run"), UsageError);  // not empty
  remove_recorded_outputs(dir, {"timeseries.csv", "state.bin"});
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  EXPECT_EQ(read_all(dir / "notes.txt"), "mine");
  write_file_atomically(dir / "summary.json", "{\"mine\": 1}");  // the user's, not recorded
  EXPECT_THROW(remove_recorded_outputs(dir, {"timeseries.csv", "summary.json"}), UsageError);
  EXPECT_EQ(read_all(dir / "summary.json"), "{\"mine\": 1}");
}

}  // namespace
}  // namespace sievelab
