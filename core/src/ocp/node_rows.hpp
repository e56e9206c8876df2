#pragma once
// Private to the OCP's sources: constants their terms share.

#include <dwmpc/ocp/ocp_problem.hpp>
#include <limits>

namespace dwmpc::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A plain matrix, not the Identity() expression: a Ref<const MatX> binds to it in place,
// while an expression would be evaluated into a heap temporary at every call.
inline const Mat3 kIdentity3 = Mat3::Identity();

}  // namespace dwmpc::detail
