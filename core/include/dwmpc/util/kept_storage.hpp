#pragma once
// Dense vectors and matrices that keep their storage when their size changes. Eigen's own
// free and allocate at every change of size, and a node's constraint rows change with its
// contacts: a closed-loop tick would allocate at every contact switch. Kept<MatX> reads and
// writes as the Matrix it replaces (it is a Map over its storage), but its storage only
// grows, to the largest size asked, and is then reused.

#include <Eigen/Core>
#include <new>
#include <utility>

namespace dwmpc {

template <typename Plain>
class Kept : public Eigen::Map<Plain, Eigen::AlignedMax> {
 public:
  using View = Eigen::Map<Plain, Eigen::AlignedMax>;
  using Index = Eigen::Index;
  static constexpr bool kIsVector = Plain::ColsAtCompileTime == 1;

  Kept() : View(nullptr, 0, kIsVector ? 1 : 0) {}
  Kept(Index size) : Kept() { resize(size); }  // NOLINT: as VecX(n)
  Kept(Index rows, Index cols) : Kept() { resize(rows, cols); }
  template <typename Derived>
  Kept(const Eigen::DenseBase<Derived>& x) : Kept() {  // NOLINT: as VecX v = expression
    *this = x;
  }
  Kept(const Kept& o) : Kept() { *this = o; }
  Kept(Kept&& o) noexcept : Kept() { exchange(*this, o); }
  ~Kept() = default;

  Kept& operator=(const Kept& o) {
    if (this != &o) *this = static_cast<const View&>(o);
    return *this;
  }
  Kept& operator=(Kept&& o) noexcept {
    exchange(*this, o);
    return *this;
  }
  template <typename Derived>
  Kept& operator=(const Eigen::DenseBase<Derived>& x) {
    resize(x.rows(), x.cols());
    View::operator=(x.derived());
    return *this;
  }

  /// The new size's values are unspecified, as after Matrix::resize.
  void resize(Index rows, Index cols) {
    if (rows * cols > storage_.size()) storage_.resize(rows * cols);
    new (static_cast<View*>(this)) View(storage_.data(), rows, cols);  // Eigen's way to re-seat a Map
  }
  void resize(Index size) {
    static_assert(kIsVector, "a matrix takes rows and columns");
    resize(size, 1);
  }
  Kept& setZero(Index size) { return resize(size), View::setZero(), *this; }
  Kept& setZero(Index rows, Index cols) { return resize(rows, cols), View::setZero(), *this; }
  Kept& setConstant(Index size, double value) { return resize(size), View::setConstant(value), *this; }
  using View::setConstant;
  using View::setZero;

  /// As Matrix::noalias(): an assignment resizes first (the Map's own would not).
  class NoAliasAssignment {
   public:
    explicit NoAliasAssignment(Kept& target) : target_(target) {}
    template <typename Derived>
    Kept& operator=(const Eigen::DenseBase<Derived>& x) {
      target_.resize(x.rows(), x.cols());
      target_.View::noalias() = x.derived();
      return target_;
    }
    template <typename Derived>
    Kept& operator+=(const Eigen::DenseBase<Derived>& x) {
      target_.View::noalias() += x.derived();
      return target_;
    }
    template <typename Derived>
    Kept& operator-=(const Eigen::DenseBase<Derived>& x) {
      target_.View::noalias() -= x.derived();
      return target_;
    }

   private:
    Kept& target_;
  };
  NoAliasAssignment noalias() { return NoAliasAssignment(*this); }

  /// The largest size held so far.
  Index capacity() const { return storage_.size(); }

  /// Exchanges the storage (DenseBase::swap exchanges the values and needs equal sizes).
  friend void swap(Kept& a, Kept& b) noexcept { exchange(a, b); }

 private:
  static void exchange(Kept& a, Kept& b) noexcept {
    const Index ar = a.rows(), ac = a.cols();
    a.storage_.swap(b.storage_);
    a.reseat(b.rows(), b.cols());
    b.reseat(ar, ac);
  }
  void reseat(Index rows, Index cols) { new (static_cast<View*>(this)) View(storage_.data(), rows, cols); }
  Eigen::Matrix<typename Plain::Scalar, Eigen::Dynamic, 1> storage_;
};

using KeptVector = Kept<Eigen::VectorXd>;
using KeptMatrix = Kept<Eigen::MatrixXd>;

}  // namespace dwmpc
