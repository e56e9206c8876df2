#pragma once
// 0, 1, ..., n - 1: every joint or contact, for the whole body's index lists.
#include <numeric>
#include <vector>

namespace dwmpc {

inline std::vector<int> indexRange(int n) {
  std::vector<int> r(n);
  std::iota(r.begin(), r.end(), 0);
  return r;
}

}  // namespace dwmpc
