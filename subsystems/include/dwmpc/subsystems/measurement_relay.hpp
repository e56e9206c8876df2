#pragma once
// A closed loop over a consensus transport: the root measures and every process must tick
// its MPC with the same measurement at the same time. The root sends each tick's time and
// state, then the end of the run; the other processes tick on what they receive.
#include <dwmpc/subsystems/consensus_transport.hpp>

namespace dwmpc {

class MeasurementRelay {
 public:
  explicit MeasurementRelay(ConsensusTransport* transport) : transport_(transport) {}
  /// Ends the run for the others if the root has not (a fall, an error).
  ~MeasurementRelay();
  MeasurementRelay(const MeasurementRelay&) = delete;
  MeasurementRelay& operator=(const MeasurementRelay&) = delete;

  /// Root: the tick's measurement to every process (nothing without a transport).
  void send(double t, const VecX& q, const VecX& v);
  /// Root: the run is over.
  void end();
  /// The others: the next tick's measurement into t, q, v (sized as the root's), or false
  /// when the run is over.
  bool receive(double& t, VecX& q, VecX& v);

 private:
  ConsensusTransport* transport_;
  PackedMessage message_;
  bool ended_ = false;
};

}  // namespace dwmpc
