#pragma once
// The consensus engine over MPI (Debian's OpenMPI): every process runs the same engine,
// solves the subsystems it owns (subsystem i on rank i mod size) and exchanges the local
// iterates with the others after every pass of local solves (ConsensusTransport). Rank 0
// is the root: it measures (the closed loop's MuJoCo runs there) and hands out the first
// plan. mpi.h stays in the sources: users of the transport need no MPI headers.
#include <dwmpc/subsystems/consensus_transport.hpp>
#include <string>
#include <vector>

namespace dwmpc {

/// MPI for the life of a command: MPI_Init_thread (funneled: only the thread that runs the
/// engine calls MPI; its worker threads do not) and MPI_Finalize. mpirun ends a job by
/// SIGTERM when one of its processes fails; the session catches it, so that a process
/// waiting for the failed one stops with a message naming what it waited for instead of
/// being killed silently or waiting forever.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// A SIGTERM has arrived.
  static bool stopRequested();

 private:
  int rank_ = 0, size_ = 1;
};

class MpiTransport : public ConsensusTransport {
 public:
  /// One name per subsystem of the split, in its order. Throws std::invalid_argument when
  /// there are more processes than subsystems (a process would have nothing to solve).
  MpiTransport(const MpiSession& session, std::vector<std::string> subsystem_names);

  std::string describe() const override;
  bool solvesHere(int subsystem) const override { return ownerOf(subsystem) == rank_; }
  bool isRoot() const override { return rank_ == 0; }
  void shareFromOwners(std::vector<PackedMessage>& messages) override;
  void broadcastFromRoot(PackedMessage& message) override;

  int ownerOf(int subsystem) const { return subsystem % size_; }
  /// "front on rank 0, back on rank 1, arm on rank 2".
  std::string placement() const;
  /// "rank 1 (back)": who speaks in this process's messages.
  std::string self() const;

 private:
  std::string subsystemsOf(int rank) const;
  int rank_, size_;
  std::vector<std::string> names_;
};

/// Every process's text at rank 0, in rank order (the others get an empty list): shards of
/// a suite run by one mpirun. Waits as the transport does (a process that fails stops it).
std::vector<std::string> gatherToRoot(const MpiSession& session, const std::string& text);

}  // namespace dwmpc
