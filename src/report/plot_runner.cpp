#include "drivesweep/report/plot_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "drivesweep/sweep/stop_request.hpp"

extern char** environ;

namespace drivesweep {
namespace {

// Exit codes of scripts/plot.py, and the shell's "command not found".
constexpr int kScriptNoMatplotlib = 3;
constexpr int kNotFound = 127;
constexpr std::size_t kMaxOutput = 1 << 16;
// How often a running script is checked for a stop (Ctrl-C), in milliseconds.
constexpr int kStopPollMs = 50;

struct ProcessResult {
  int exit_code = 0;         // 128 + signal when killed; kNotFound when it could not start
  std::string output;        // stdout and stderr, the last kMaxOutput bytes
  bool interrupted = false;  // stopped by `stop`
};

// Runs argv[0] (searched on PATH when it has no slash) in a process group of its own, with
// stdin from /dev/null and its stdout and stderr captured. When `stop` is set the group is
// sent SIGTERM (within kStopPollMs); a terminal's Ctrl-C reaches only drivesweep, which sets it.
ProcessResult run_process(const std::vector<std::string>& args, const std::atomic<bool>* stop) {
  ProcessResult r;
  int fds[2];
  if (::pipe(fds) != 0) return {kNotFound, std::strerror(errno)};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  const int err = ::posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    return {kNotFound, std::strerror(err)};
  }
  char buf[4096];
  for (;;) {
    if (stop_requested(stop)) {
      ::kill(-pid, SIGTERM);
      r.interrupted = true;
      break;
    }
    pollfd ready{fds[0], POLLIN, 0};
    const int polled = ::poll(&ready, 1, kStopPollMs);
    if (polled == 0 || (polled < 0 && errno == EINTR)) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    r.output.append(buf, static_cast<std::size_t>(n));
    if (r.output.size() > kMaxOutput) r.output.erase(0, r.output.size() - kMaxOutput);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// The last non-empty line of a program's output, for a one-line message.
std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "no output";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

}  // namespace

std::vector<std::filesystem::path> plot_script_candidates() {
  std::vector<std::filesystem::path> out;
  if (const std::string s = env("DRIVESWEEP_PLOT_SCRIPT"); !s.empty()) {
    out.emplace_back(s);
    return out;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / ".." / "share" / "drivesweep" / "plot.py");
#ifdef DRIVESWEEP_SOURCE_DIR
  out.push_back(std::filesystem::path(DRIVESWEEP_SOURCE_DIR) / "scripts" / "plot.py");
#endif
  return out;
}

std::vector<std::string> python_candidates() {
  if (const std::string p = env("DRIVESWEEP_PYTHON"); !p.empty()) return {p};
  return {"/usr/bin/python3", "python3"};
}

PlotRun run_plot_script(const std::filesystem::path& data_file,
                        const std::filesystem::path& out_dir, const std::atomic<bool>* stop) {
  PlotRun run;
  std::filesystem::path script;
  std::vector<std::string> looked;
  for (const auto& candidate : plot_script_candidates()) {
    looked.push_back(candidate.lexically_normal().string());
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) {
      script = candidate;
      break;
    }
  }
  run.script = script.lexically_normal().string();
  if (script.empty()) {
    run.problem = "the plotting script plot.py was not found (looked for " + joined(looked) +
                  "); set DRIVESWEEP_PLOT_SCRIPT to scripts/plot.py";
    return run;
  }
  std::vector<std::string> missing_python, missing_matplotlib;
  for (const std::string& python : python_candidates()) {
    const ProcessResult r =
        run_process({python, script.string(), data_file.string(), out_dir.string()}, stop);
    if (r.interrupted) {
      run.interrupted = true;
      run.problem = "interrupted (Ctrl-C or SIGTERM) while drawing them";
      return run;
    }
    if (r.exit_code == kNotFound) {
      missing_python.push_back(python);
      continue;
    }
    if (r.exit_code == kScriptNoMatplotlib) {
      missing_matplotlib.push_back(python);
      continue;
    }
    run.interpreter = python;
    run.ok = r.exit_code == 0;
    if (!run.ok) {
      run.problem = script.string() + " failed (exit " + std::to_string(r.exit_code) +
                    "): " + last_line(r.output);
    }
    return run;
  }
  if (!missing_matplotlib.empty()) {
    run.problem = "matplotlib is missing for " + joined(missing_matplotlib);
  } else {
    run.problem = "python3 was not found (tried " + joined(missing_python) + ")";
  }
  run.problem += "; install it with `" + std::string(kPlotToolInstall) + "`";
  return run;
}

}  // namespace drivesweep
