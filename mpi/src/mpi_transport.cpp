#include <mpi.h>
#include <sched.h>

#include <csignal>
#include <dwmpc/mpi/mpi_transport.hpp>
#include <stdexcept>

namespace dwmpc {

namespace {

volatile std::sig_atomic_t stop_signal = 0;

extern "C" void onTerminate(int signal) { stop_signal = signal; }

constexpr int kBroadcastTag = 1 << 20;  // above every subsystem's tag (its index)
constexpr int kGatherTag = kBroadcastTag + 1;

void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(call) +
                           " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

/// A receive that is still awaited: from `source` with `tag` into `target`.
struct Awaited {
  int source, tag;
  std::vector<double>* target;
  std::string what;  // for the message when the job stops first
  bool done = false;
};

/// Receives everything awaited and completes the sends, polling so that a SIGTERM (the job
/// ending because a process failed) stops the wait with the names of what never came.
/// Yields between polls: with more processes than cores (mpirun --oversubscribe) a busy
/// wait would take the core from the process it waits for.
void await(std::vector<Awaited>& receives, std::vector<MPI_Request>& sends, const std::string& self) {
  std::size_t pending = receives.size();
  int sent = sends.empty();
  while (pending > 0 || !sent) {
    bool progressed = false;
    for (Awaited& r : receives) {
      if (r.done) continue;
      int arrived = 0;
      MPI_Status status;
      check(MPI_Iprobe(r.source, r.tag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
      if (!arrived) continue;
      int count = 0;
      check(MPI_Get_count(&status, MPI_DOUBLE, &count), "MPI_Get_count");
      r.target->resize(static_cast<std::size_t>(count));
      check(MPI_Recv(r.target->data(), count, MPI_DOUBLE, r.source, r.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "MPI_Recv");
      r.done = true;
      --pending;
      progressed = true;
    }
    if (!sent)
      check(MPI_Testall(static_cast<int>(sends.size()), sends.data(), &sent, MPI_STATUSES_IGNORE),
            "MPI_Testall");
    if (MpiSession::stopRequested()) {
      std::string missing;
      for (const Awaited& r : receives)
        if (!r.done) missing += (missing.empty() ? "" : ", ") + r.what;
      throw std::runtime_error(self +
                               ": the MPI job was ended (SIGTERM: mpirun ends it when a process fails) " +
                               (missing.empty() ? std::string("while handing on this process's results")
                                                : "while waiting for " + missing));
    }
    if (!progressed) sched_yield();
  }
  sends.clear();
}

}  // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw std::logic_error("MpiSession: MPI is already initialised");
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);  // errors become exceptions (check)
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  struct sigaction action {};
  action.sa_handler = onTerminate;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
}

MpiSession::~MpiSession() {
  // After a stop the peers are gone: finalising would wait for them.
  if (!stopRequested()) MPI_Finalize();
}

bool MpiSession::stopRequested() { return stop_signal != 0; }

MpiTransport::MpiTransport(const MpiSession& session, std::vector<std::string> subsystem_names)
    : rank_(session.rank()), size_(session.size()), names_(std::move(subsystem_names)) {
  if (names_.empty()) throw std::invalid_argument("MPI transport: no subsystems");
  if (size_ > static_cast<int>(names_.size())) {
    std::string names;
    for (const auto& n : names_) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument(
        "MPI transport: " + std::to_string(size_) + " processes for a split of " +
        std::to_string(names_.size()) + (names_.size() == 1 ? " subsystem" : " subsystems") + " (" + names +
        "): start at most one process per subsystem (mpirun -np " + std::to_string(names_.size()) + ")");
  }
}

std::string MpiTransport::subsystemsOf(int rank) const {
  std::string out;
  for (int i = 0; i < static_cast<int>(names_.size()); ++i)
    if (ownerOf(i) == rank) out += (out.empty() ? "" : ", ") + names_[static_cast<std::size_t>(i)];
  return out.empty() ? "no subsystem" : out;
}

std::string MpiTransport::describe() const {
  return "mpi, " + std::to_string(size_) + " process" + (size_ == 1 ? "" : "es") + ": " + placement();
}

std::string MpiTransport::placement() const {
  std::string out;
  for (int i = 0; i < static_cast<int>(names_.size()); ++i)
    out += (out.empty() ? "" : ", ") + names_[static_cast<std::size_t>(i)] + " on rank " +
           std::to_string(ownerOf(i));
  return out;
}

std::string MpiTransport::self() const {
  return "rank " + std::to_string(rank_) + " (" + subsystemsOf(rank_) + ")";
}

void MpiTransport::shareFromOwners(std::vector<PackedMessage>& messages) {
  if (messages.size() != names_.size())
    throw std::logic_error("MpiTransport::shareFromOwners: one message per subsystem expected");
  std::vector<MPI_Request> sends;
  std::vector<Awaited> receives;
  for (int i = 0; i < static_cast<int>(messages.size()); ++i) {
    std::vector<double>& data = messages[static_cast<std::size_t>(i)].data();
    if (solvesHere(i)) {
      for (int dest = 0; dest < size_; ++dest) {
        if (dest == rank_) continue;
        sends.emplace_back();
        check(MPI_Isend(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, dest, i, MPI_COMM_WORLD,
                        &sends.back()),
              "MPI_Isend");
      }
    } else {
      receives.push_back({ownerOf(i), i, &data,
                          "subsystem '" + names_[static_cast<std::size_t>(i)] + "' (rank " +
                              std::to_string(ownerOf(i)) + ")"});
    }
  }
  await(receives, sends, self());
}

void MpiTransport::broadcastFromRoot(PackedMessage& message) {
  std::vector<MPI_Request> sends;
  std::vector<Awaited> receives;
  std::vector<double>& data = message.data();
  if (isRoot()) {
    for (int dest = 1; dest < size_; ++dest) {
      sends.emplace_back();
      check(MPI_Isend(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, dest, kBroadcastTag,
                      MPI_COMM_WORLD, &sends.back()),
            "MPI_Isend");
    }
  } else {
    receives.push_back({0, kBroadcastTag, &data, "rank 0 (" + subsystemsOf(0) + ", the root)"});
  }
  await(receives, sends, self());
}

std::vector<std::string> gatherToRoot(const MpiSession& session, const std::string& text) {
  const std::string self = "rank " + std::to_string(session.rank());
  PackedMessage mine;
  mine.put(text);
  std::vector<MPI_Request> sends;
  std::vector<Awaited> receives;
  std::vector<PackedMessage> received(static_cast<std::size_t>(session.size()));
  if (session.rank() != 0) {
    sends.emplace_back();
    check(MPI_Isend(mine.data().data(), static_cast<int>(mine.data().size()), MPI_DOUBLE, 0, kGatherTag,
                    MPI_COMM_WORLD, &sends.back()),
          "MPI_Isend");
  } else {
    for (int r = 1; r < session.size(); ++r)
      receives.push_back(
          {r, kGatherTag, &received[static_cast<std::size_t>(r)].data(), "rank " + std::to_string(r)});
  }
  await(receives, sends, self);
  std::vector<std::string> out;
  if (session.rank() != 0) return out;
  out.push_back(text);
  for (int r = 1; r < session.size(); ++r) {
    received[static_cast<std::size_t>(r)].rewind();
    out.push_back(received[static_cast<std::size_t>(r)].takeString());
  }
  return out;
}

}  // namespace dwmpc
