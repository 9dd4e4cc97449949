// veer launch FILE [name:=value ...]: starts the processes of a launch file (containers,
// single-component nodes, executables) and supervises them: Ctrl-C stops them all; one that
// fails stops the others and its status becomes veer's.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/launch_description.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;

std::string process_label(const ProcessDescription& p, std::size_t index) {
  if (!p.name.empty()) return p.name;
  if (!p.components.empty()) return p.components.front().name;
  return "process " + std::to_string(index);
}

/// The child side: runs process `index` of the launch file.
int run_process(const std::string& file, std::size_t index,
                const std::map<std::string, std::string>& args) {
  const auto desc = load_launch_file(file, args, find_package_share);
  if (index >= desc.processes.size())
    throw Error("launch file has no process " + std::to_string(index));
  const auto& p = desc.processes[index];
  if (p.kind == ProcessKind::Executable) {
    std::vector<std::string> argv{p.command};
    argv.insert(argv.end(), p.args.begin(), p.args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execvp(cargv[0], cargv.data());
    throw Error("cannot run '" + p.command + "': " + std::strerror(errno));
  }
  auto context = Context::create();
  Container container(context);
  for (const auto& c : p.components) container.load(to_spec(c));
  container.check_wildcard_parameters();
  container.spin();
  return 0;
}

std::vector<pid_t> g_children;

int supervise(const std::string& file, const std::vector<std::string>& raw_args) {
  const auto args = parse_launch_arguments(raw_args);
  const auto desc = load_launch_file(file, args, find_package_share);
  if (desc.processes.empty()) throw Error(file + ": the launch file starts no process");
  for (const auto& [k, v] : desc.env) ::setenv(k.c_str(), v.c_str(), 1);
  // Validate the environment once here, so a bad ROS_DOMAIN_ID is one clear line.
  ContextOptions::from_environment();
  std::map<pid_t, std::string> labels;
  sigset_t mask, old;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, &old);
  for (std::size_t i = 0; i < desc.processes.size(); ++i) {
    const auto& p = desc.processes[i];
    const pid_t pid = fork();
    if (pid < 0) throw Error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) {
      sigprocmask(SIG_SETMASK, &old, nullptr);
      for (const auto& [k, v] : p.env) ::setenv(k.c_str(), v.c_str(), 1);
      std::vector<std::string> argv{"veer", "launch", "--process", std::to_string(i), file};
      argv.insert(argv.end(), raw_args.begin(), raw_args.end());
      std::vector<char*> cargv;
      for (auto& a : argv) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      execv("/proc/self/exe", cargv.data());
      std::perror("veer launch: exec");
      _exit(127);
    }
    labels[pid] = process_label(p, i);
    std::cerr << "[veer launch] started '" << labels[pid] << "' (pid " << pid << ")" << std::endl;
  }
  int result = 0;
  bool stopping = false;
  auto stop_all = [&](int sig) {
    for (const auto& [pid, label] : labels) kill(pid, sig);
  };
  const timespec poll{0, 100000000};
  auto kill_deadline = std::chrono::steady_clock::time_point::max();
  while (!labels.empty()) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      const std::string label = labels[done];
      labels.erase(done);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (code != 0 && !stopping) {
        std::cerr << "[veer launch] '" << label << "' exited with status " << code
                  << "; stopping the others" << std::endl;
        result = code;
        stopping = true;
        stop_all(SIGINT);
        kill_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      } else {
        std::cerr << "[veer launch] '" << label << "' finished" << std::endl;
      }
      continue;
    }
    siginfo_t info;
    if (sigtimedwait(&mask, &info, &poll) > 0 && !stopping) {
      stopping = true;
      stop_all(SIGINT);
      kill_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    }
    if (std::chrono::steady_clock::now() > kill_deadline) {
      stop_all(SIGKILL);
      kill_deadline = std::chrono::steady_clock::time_point::max();
    }
  }
  return result;
}

}  // namespace

void add_launch_commands(CLI::App& root, int& rc) {
  static std::string file;
  static std::vector<std::string> args;
  static int process = -1;
  static bool show_args = false;
  auto* launch = root.add_subcommand("launch", "Start the processes of a YAML launch file.");
  launch->add_option("file", file, "Launch file (launch-scripts/*.launch.yaml).")->required();
  launch->add_option("args", args, "Launch arguments NAME:=VALUE.");
  launch->add_flag("-s,--show-args", show_args, "List the file's arguments and exit.");
  launch->add_option("--process", process, "Internal: run only process N of the file.")->group("");
  launch->callback([&] {
    if (show_args) {
      const auto desc = load_launch_file(file, parse_launch_arguments(args), find_package_share);
      for (const auto& a : desc.arguments) {
        std::cout << "'" << a.name << "':\n    " << a.description << "\n    (default: '"
                  << a.default_value.value_or("") << "')\n\n";
      }
      rc = 0;
      return;
    }
    rc = process >= 0
             ? run_process(file, static_cast<std::size_t>(process), parse_launch_arguments(args))
             : supervise(file, args);
  });
}

}  // namespace veer::cli
