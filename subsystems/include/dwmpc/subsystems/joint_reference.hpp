#pragma once
// What the joint loop tracks between two nodes of the MPC's plan.

namespace dwmpc {

enum class JointReference {
  Interpolated,  // the plan's joint state at the time, between the node before and after:
                 // continuous across ticks, no step in the PD error at a tick
  NextNode,      // the next node's state, held over the interval: a stiffer look-ahead
};

}  // namespace dwmpc
