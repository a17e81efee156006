#include "app/sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "app/commands/interrupt_guard.hpp"

namespace sievelab {

namespace {

using Clock = std::chrono::steady_clock;

// fork + exec; the child's output goes to log (created), in a process group of its own.
pid_t start_child(const SweepJob& job, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;  // parent (or -1)
  setpgid(0, 0);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  execv(argv[0], argv.data());
  std::fprintf(stderr, "exec %s: %s\n", argv[0], std::strerror(errno));
  _exit(127);
}

}  // namespace

std::string JobResult::describe() const {
  switch (state) {
    case State::pending: return "pending";
    case State::done_before: return "ok (done before)";
    case State::ok: return "ok";
    case State::failed: return "failed (exit " + std::to_string(exit_code) + ")";
    case State::interrupted: return "interrupted";
    case State::not_started: return "not started";
  }
  return "?";
}

std::string own_executable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("sievelab") : path.string();
}

std::vector<JobResult> run_jobs(const std::vector<SweepJob>& jobs, const RunnerSettings& settings, bool& interrupted) {
  std::vector<JobResult> results(jobs.size());
  std::map<pid_t, std::size_t> running;
  std::map<std::size_t, Clock::time_point> started;
  std::size_t next = 0, finished = 0;
  InterruptGuard guard(InterruptGuard::Second::ignored);
  bool forwarded = false;
  const auto report = [&](std::size_t i) {
    ++finished;
    if (settings.quiet) return;
    std::printf("%s: [%zu/%zu] seed-%llu of %s: %s (%.1f s)\n", settings.label.c_str(), finished, jobs.size(),
                static_cast<unsigned long long>(jobs[i].seed), jobs[i].out_dir.c_str(), results[i].describe().c_str(),
                results[i].wall_s);
    std::fflush(stdout);
  };
  while (true) {
    const bool stop = g_interrupted.load();
    if (stop && !forwarded) {  // one SIGINT each: they write their partial outputs
      for (const auto& [pid, i] : running) kill(pid, SIGINT);
      forwarded = true;
    }
    while (!stop && next < jobs.size() && static_cast<int>(running.size()) < settings.parallel) {
      const std::size_t i = next++;
      if (settings.already_done && settings.already_done(jobs[i])) {
        results[i].state = JobResult::State::done_before;
        report(i);
        continue;
      }
      std::error_code ec;
      std::filesystem::create_directories(std::filesystem::path(settings.log_path(jobs[i])).parent_path(), ec);
      const pid_t pid = start_child(jobs[i], settings.log_path(jobs[i]));
      if (pid < 0) {
        results[i].state = JobResult::State::failed;
        report(i);
        continue;
      }
      running[pid] = i;
      started[i] = Clock::now();
    }
    if (running.empty()) break;
    // Polled, so that a Ctrl-C between the check above and the wait is seen within 50 ms.
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      usleep(50000);
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    JobResult& r = results[i];
    r.wall_s = std::chrono::duration<double>(Clock::now() - started[i]).count();
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.state = r.exit_code == 0 ? JobResult::State::ok
              : r.exit_code == 130 ? JobResult::State::interrupted
                                   : JobResult::State::failed;
    report(i);
  }
  for (JobResult& r : results)
    if (r.state == JobResult::State::pending) r.state = JobResult::State::not_started;
  interrupted = g_interrupted.load();
  return results;
}

}  // namespace sievelab
