#include <dwmpc/subsystems/measurement_relay.hpp>
#include <exception>

namespace dwmpc {

namespace {
constexpr double kTick = 1.0, kEnd = 0.0;  // the message's first number
}

MeasurementRelay::~MeasurementRelay() {
  // While an exception unwinds the root exits with it and mpirun stops the others.
  if (transport_ && transport_->isRoot() && !ended_ && std::uncaught_exceptions() == 0) {
    try {
      end();
    } catch (...) {  // the others are gone already
    }
  }
}

void MeasurementRelay::send(double t, const VecX& q, const VecX& v) {
  if (!transport_) return;
  message_.clear();
  message_.put(kTick);
  message_.put(t);
  message_.put(q);
  message_.put(v);
  transport_->broadcastFromRoot(message_);
}

void MeasurementRelay::end() {
  if (!transport_ || ended_) return;
  ended_ = true;
  message_.clear();
  message_.put(kEnd);
  transport_->broadcastFromRoot(message_);
}

bool MeasurementRelay::receive(double& t, VecX& q, VecX& v) {
  transport_->broadcastFromRoot(message_);
  message_.rewind();
  if (message_.takeDouble() == kEnd) return false;
  t = message_.takeDouble();
  message_.take(q);
  message_.take(v);
  return true;
}

}  // namespace dwmpc
