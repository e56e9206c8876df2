#include <cstring>
#include <dwmpc/solver/tangent_nlp.hpp>

namespace dwmpc {

TangentNlp::TangentNlp(StageNlp& problem, const OcpTrajectory& start)
    : ocp_(problem), start_(start), current_(start) {
  const int N = problem.horizon(), nx = problem.nx();
  offset_.assign(N + 2, 0);
  for (int k = 0; k <= N; ++k) offset_[k + 1] = offset_[k] + problem.nz(k);
  ocp_.evaluate(start_, eval_);
  rows_.assign(N + 1, 0);
  constraints_ = nx;
  for (int k = 0; k <= N; ++k) {
    rows_[k] = static_cast<int>(eval_.nodes[k].c.size());
    constraints_ += rows_[k] + (k < N ? nx : 0);
  }
  dz_.resize(N + 1);
  for (int k = 0; k <= N; ++k) dz_[k] = VecX::Zero(problem.nz(k));
  last_x_ = VecX::Zero(variables());
}

void TangentNlp::bounds(double* lower, double* upper) const {
  const int N = ocp_.horizon(), nx = ocp_.nx();
  int row = 0;
  for (int i = 0; i < nx; ++i, ++row) lower[row] = upper[row] = 0.0;
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < rows_[k]; ++i, ++row) {
      lower[row] = eval_.nodes[k].lower[i];
      upper[row] = eval_.nodes[k].upper[i];
    }
    if (k < N)
      for (int i = 0; i < nx; ++i, ++row) lower[row] = upper[row] = 0.0;
  }
}

bool TangentNlp::at(const double* x) {
  const Eigen::Map<const VecX> xv(x, variables());
  if (xv == last_x_ && !eval_.nodes.empty()) return eval_.ok();
  last_x_ = xv;
  for (int k = 0; k <= ocp_.horizon(); ++k) dz_[k] = xv.segment(offset_[k], ocp_.nz(k));
  current_ = start_;
  ocp_.retract(current_, dz_, 1.0);
  ocp_.evaluate(current_, eval_);
  return eval_.ok();
}

MatX TangentNlp::chain(int k) const {
  MatX T = MatX::Identity(ocp_.nz(k), ocp_.nz(k));
  if (const int r = ocp_.rotationOffset(); r >= 0)
    T.block<3, 3>(r, r) = rightJacobianSO3(dz_[k].segment<3>(r));
  return T;
}

void TangentNlp::gradient(double* grad) const {
  for (int k = 0; k <= ocp_.horizon(); ++k) {
    const VecX g = chain(k).transpose() * eval_.nodes[k].gradient;
    std::memcpy(grad + offset_[k], g.data(), sizeof(double) * g.size());
  }
}

void TangentNlp::values(double* g) const {
  const int N = ocp_.horizon(), nx = ocp_.nx();
  int row = 0;
  for (int i = 0; i < nx; ++i) g[row++] = eval_.initial_defect[i];
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < rows_[k]; ++i) g[row++] = eval_.nodes[k].c[i];
    if (k < N)
      for (int i = 0; i < nx; ++i) g[row++] = eval_.nodes[k].defect[i];
  }
}

void TangentNlp::forEachJacobianBlock(const std::function<void(int, int, const MatX&)>& f,
                                      bool values) const {
  const int N = ocp_.horizon(), nx = ocp_.nx();
  auto emit = [&](int r, int c, int rows, int cols, const std::function<MatX()>& make) {
    f(r, c, values ? make() : MatX(rows, cols));
  };
  emit(0, 0, nx, nx, [&] { return MatX(eval_.initial_defect_z * chain(0).topLeftCorner(nx, nx)); });
  int row = nx;
  for (int k = 0; k <= N; ++k) {
    const int nz = ocp_.nz(k);
    emit(row, offset_[k], rows_[k], nz, [&] { return MatX(eval_.nodes[k].c_z * chain(k)); });
    row += rows_[k];
    if (k < N) {
      emit(row, offset_[k], nx, nz, [&] { return MatX(eval_.nodes[k].defect_z * chain(k)); });
      emit(row, offset_[k + 1], nx, nx,
           [&] { return MatX(eval_.nodes[k].defect_next * chain(k + 1).topLeftCorner(nx, nx)); });
      row += nx;
    }
  }
}

void TangentNlp::forEachHessianBlock(const std::function<void(int, const MatX&)>& f, bool values) const {
  for (int k = 0; k <= ocp_.horizon(); ++k) {
    const int nz = ocp_.nz(k);
    if (!values) {
      f(offset_[k], MatX(nz, nz));
      continue;
    }
    const MatX T = chain(k);
    f(offset_[k], T.transpose() * eval_.nodes[k].hessian * T);
  }
}

std::vector<int> TangentNlp::defectRows() const {
  std::vector<int> first(ocp_.horizon());
  int row = ocp_.nx();  // after the initial-state defect, node by node: path rows, defects
  for (int k = 0; k < ocp_.horizon(); ++k) {
    first[k] = row + rows_[k];
    row = first[k] + ocp_.nx();
  }
  return first;
}

}  // namespace dwmpc
