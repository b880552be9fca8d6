#pragma once
// A symmetric 3x3 block kept as its upper triangle: the diagonal (a00, a11, a22) and the
// off-diagonal (a01, a12, a02). The spring systems' blocks are all symmetric (every spring's
// coupling is a multiple of I plus one of u u^T, and a coarse level's blocks are sums of
// those), and a product streams its blocks through the cache, so six numbers a block
// instead of nine are bytes saved on every product. The implicit step's system keeps each
// half in a vector of three doubles; the multigrid's single-precision levels in four floats,
// the fourth zero, so that a block times a vector is a few 4-wide operations.
#include <Eigen/Core>

namespace plume {

template <class Vector>
struct SymmetricBlock {
  using Scalar = typename Vector::Scalar;

  Vector diagonal = Vector::Zero();  // a00, a11, a22 (, 0)
  Vector off = Vector::Zero();       // a01, a12, a02 (, 0)

  // s I + c u u^T.
  static SymmetricBlock scaled_outer(double s, double c, const Eigen::Vector3d& u) noexcept {
    const Eigen::Vector3d cu = c * u;
    return of(Eigen::Vector3d(cu.cwiseProduct(u).array() + s), Eigen::Vector3d(cu[0] * u[1], cu[1] * u[2], cu[0] * u[2]));
  }
  // The upper triangle of m.
  static SymmetricBlock of(const Eigen::Matrix3d& m) noexcept {
    return of(Eigen::Vector3d(m.diagonal()), Eigen::Vector3d(m(0, 1), m(1, 2), m(0, 2)));
  }
  // The same block at another precision.
  template <class Other>
  static SymmetricBlock of(const SymmetricBlock<Other>& b) noexcept {
    return of(Eigen::Vector3d(b.diagonal.template head<3>().template cast<double>()),
              Eigen::Vector3d(b.off.template head<3>().template cast<double>()));
  }

  [[nodiscard]] Eigen::Matrix3d matrix() const noexcept {
    Eigen::Matrix3d m;
    m << diagonal[0], off[0], off[2], off[0], diagonal[1], off[1], off[2], off[1], diagonal[2];
    return m;
  }
  SymmetricBlock& operator+=(const SymmetricBlock& b) noexcept {
    diagonal += b.diagonal;
    off += b.off;
    return *this;
  }
  SymmetricBlock& operator-=(const SymmetricBlock& b) noexcept {
    diagonal -= b.diagonal;
    off -= b.off;
    return *this;
  }

 private:
  static SymmetricBlock of(const Eigen::Vector3d& d, const Eigen::Vector3d& o) noexcept {
    SymmetricBlock b;
    b.diagonal.template head<3>() = d.cast<Scalar>();
    b.off.template head<3>() = o.cast<Scalar>();
    return b;
  }
};

}  // namespace plume
