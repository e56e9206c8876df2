#pragma once
// A suite's runs as records, so that a suite can run in shards (dwmpc suite --shard I/N, or
// one shard per MPI process) and be merged into the summary one process would have written:
// each record holds what the summary reads of a run (ClosedLoopResult's figures, the health
// verdict, the per-tick times and residuals), numbers in hexadecimal floating point so that
// they come back to the bit.
#include <iosfwd>
#include <string>
#include <vector>

#include "closed_loop.hpp"

namespace dwmpc::app {

/// What makes two shards parts of one suite: the same command line but for the shard.
struct SuiteIdentity {
  std::string scenario, split, baseline;
  int runs = 0;
  unsigned seed = 1;
  double duration = -1;
  int shard = 0, shards = 1;  // this part: runs r with r % shards == shard
  bool sameSuiteAs(const SuiteIdentity& other) const;
  std::string describe() const;  // "scenario S, runs R from seed K, ..."
};

/// One run of one MPC: its index r (seed = first seed + r), which MPC (0 distributed, 1
/// centralised) and its result as far as the summary reads it.
struct SuiteRun {
  int run = 0, mpc = 0;
  unsigned seed = 0;
  ClosedLoopResult result;
};

void writeSuiteHeader(std::ostream& out, const SuiteIdentity& id);
void writeSuiteRun(std::ostream& out, const SuiteRun& run);

/// A shard's records; throws std::runtime_error naming the file and line of anything
/// malformed, or a file that was cut short.
struct SuiteShard {
  SuiteIdentity id;
  std::vector<SuiteRun> runs;
};
SuiteShard readSuiteShard(std::istream& in, const std::string& file);

}  // namespace dwmpc::app
