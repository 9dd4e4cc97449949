// `veer bench pubsub`: one-way latency and throughput of Twist and LaserScan through Veer's
// runtime (intra-process and between processes) next to a plain Fast DDS writer/reader pair.
#pragma once

#include <string>

namespace veer::cli {

struct PubSubBenchOptions {
  int latency_count{2000};      // messages of the latency phase, 1 kHz pacing
  int throughput_count{20000};  // messages sent back to back
  int scan_ranges{1440};
  int rounds{3};         // each configuration runs this often, plain and veer alternating
  std::string out_json;  // optional results file
  // Internal: the subscriber side in its own process.
  std::string role;   // "" or "sub"
  std::string impl;   // veer | plain
  std::string type;   // twist | scan
  std::string phase;  // latency | throughput
  int count{0};
};

int run_pubsub_bench(const PubSubBenchOptions& options);

}  // namespace veer::cli
