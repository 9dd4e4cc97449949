// Helpers for tests: a DDS domain of one's own, and waiting on conditions with deadlines.
//
// DomainLease takes an exclusive lock on one domain id (a lock file per id in the temp
// directory), so tests that run in parallel never share a domain, and sets ROS_DOMAIN_ID and
// ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST for this process and the processes it starts.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "veer_runtime/context.hpp"
#include "veer_runtime/node.hpp"

namespace veer::testing {

class DomainLease {
 public:
  DomainLease() {
    std::random_device rd;
    const int first = 100 + static_cast<int>(rd() % 100);
    for (int i = 0; i < 100; ++i) {
      const int id = 100 + (first - 100 + i) % 100;
      const auto path = std::filesystem::temp_directory_path() /
                        ("veer-test-domain-" + std::to_string(id) + ".lock");
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        id_ = id;
        break;
      }
      ::close(fd);
    }
    if (id_ < 0) throw std::runtime_error("no free DDS domain id for the test");
    ::setenv("ROS_DOMAIN_ID", std::to_string(id_).c_str(), 1);
    ::setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST", 1);
  }
  ~DomainLease() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  int id() const { return id_; }

 private:
  int id_{-1};
  int fd_{-1};
};

/// Polls `condition` until true or `timeout` (generous by default) passes.
inline bool wait_until(const std::function<bool()>& condition,
                       std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// Spins a context's executor on its own thread for the lifetime of the object.
class Spinner {
 public:
  explicit Spinner(Context& context)
      : context_(context), thread_([this] { context_.executor().spin(); }) {}
  ~Spinner() {
    context_.executor().shutdown();
    thread_.join();
  }
  Spinner(const Spinner&) = delete;
  Spinner& operator=(const Spinner&) = delete;

 private:
  Context& context_;
  std::thread thread_;
};

/// Options of a node named `name`, without parameter services unless asked.
inline NodeOptions node_options(const std::string& name, bool parameter_services = false) {
  NodeOptions o;
  o.name = name;
  o.parameter_services = parameter_services;
  return o;
}

}  // namespace veer::testing
