#pragma once
// Where the consensus engine's subsystems are solved and how their results meet. Without a
// transport every subsystem is solved in this process, on the engine's worker threads. A
// transport (e.g. MPI, dwmpc/mpi/mpi_transport.hpp) runs the same engine in every process:
// each process solves the subsystems it owns, and after each pass of local solves every
// process receives the others' iterates, so that all of them form the same consensus, the
// same duals and the same plan from the same numbers (the engine's results do not depend on
// where a subsystem was solved).
#include <cstring>
#include <dwmpc/model/spatial.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dwmpc {

/// A message as doubles: what a transport moves. Written and read in the same order.
class PackedMessage {
 public:
  void clear() { data_.clear(); }
  std::vector<double>& data() { return data_; }
  const std::vector<double>& data() const { return data_; }

  void put(double x) { data_.push_back(x); }
  void put(const VecX& x) { data_.insert(data_.end(), x.data(), x.data() + x.size()); }
  /// Bytes packed eight to a double, after their count.
  void put(const std::string& text);

  /// Reading starts at the front.
  void rewind() { read_ = 0; }
  double takeDouble();
  /// Into x, whose size is the receiver's (both sides have the same problems).
  void take(VecX& x);
  std::string takeString();

 private:
  void need(std::size_t count) const;
  std::vector<double> data_;
  std::size_t read_ = 0;
};

class ConsensusTransport {
 public:
  virtual ~ConsensusTransport() = default;
  /// For reports, e.g. "mpi, 3 processes".
  virtual std::string describe() const = 0;
  /// Whether this process solves subsystem i.
  virtual bool solvesHere(int subsystem) const = 0;
  /// The process that decides: it measures, logs and hands out the initial plan.
  virtual bool isRoot() const = 0;
  /// messages[i] is subsystem i's, filled in by the process that solves it; afterwards
  /// every process holds every subsystem's. Throws std::runtime_error naming the subsystems
  /// not heard from when the exchange cannot complete.
  virtual void shareFromOwners(std::vector<PackedMessage>& messages) = 0;
  /// The root's message, afterwards in every process.
  virtual void broadcastFromRoot(PackedMessage& message) = 0;
};

/// Makes the transport for a split once its subsystems are known (their names, in order).
using TransportFactory =
    std::function<std::shared_ptr<ConsensusTransport>(const std::vector<std::string>& subsystem_names)>;

}  // namespace dwmpc
