#pragma once
// The Kepler problem: a planet of unit mass round a sun of GM = 1,
//   q' = p,   p' = -q / |q|^3.
// It starts at perihelion, q0 = (1 - e, 0), p0 = (0, sqrt((1 + e) / (1 - e))), which puts it
// on an ellipse of semi-major axis a = 1 and eccentricity e, so its period is 2 pi for every
// e; e = 0.6 gives the classic test orbit q0 = (0.4, 0), p0 = (0, 2). The exact motion comes
// from Kepler's equation for the eccentric anomaly E at time t (mean anomaly M = t):
//   E - e sin E = M,   q = (cos E - e, b sin E),   p = (-sin E, b cos E) / (1 - e cos E),
// b = sqrt(1 - e^2), solved by Newton's method. The energy |p|^2/2 - 1/|q| = -1/2 and the
// angular momentum q x p = b are conserved. A second-order system: x = (q, p).
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

#include "systems/reference/reference_state.hpp"

namespace plume {

class KeplerProblem : public ReferenceState {
 public:
  static constexpr bool second_order = true;

  explicit KeplerProblem(double eccentricity = 0.6) : ReferenceState(4), e_(eccentricity) {
    if (!(eccentricity >= 0.0 && eccentricity < 1.0)) {
      throw std::invalid_argument("KeplerProblem needs an eccentricity in [0, 1) (a closed orbit)");
    }
    x_ = exact(0.0);
  }

  void derivative(State& dx) const {
    const Eigen::Vector2d q = x_.head<2>();
    const double r = q.norm();
    dx.head<2>() = x_.tail<2>();
    dx.tail<2>() = -q / (r * r * r);
  }
  // d(-q/r^3)/dq = -I/r^3 + 3 q q^T / r^5.
  void jacobian(Eigen::MatrixXd& j) const {
    const Eigen::Vector2d q = x_.head<2>();
    const double r2 = q.squaredNorm();
    const double r3 = r2 * std::sqrt(r2);
    j.setZero(4, 4);
    j.topRightCorner<2, 2>().setIdentity();
    j.bottomLeftCorner<2, 2>() = (3.0 / (r3 * r2)) * q * q.transpose() - Eigen::Matrix2d::Identity() / r3;
  }

  [[nodiscard]] State exact(double t) const {
    const double anomaly = eccentric_anomaly(std::remainder(t, 2.0 * std::numbers::pi));
    const double b = std::sqrt(1.0 - e_ * e_);
    const double cs = std::cos(anomaly), sn = std::sin(anomaly);
    const double rate = 1.0 / (1.0 - e_ * cs);  // dE/dt
    State x(4);
    x << cs - e_, b * sn, -sn * rate, b * cs * rate;
    return x;
  }

  [[nodiscard]] double period() const { return 2.0 * std::numbers::pi; }
  [[nodiscard]] double energy() const { return 0.5 * x_.tail<2>().squaredNorm() - 1.0 / x_.head<2>().norm(); }
  [[nodiscard]] double angular_momentum() const { return x_[0] * x_[3] - x_[1] * x_[2]; }

 private:
  // Newton on g(E) = E - e sin E - M, g' = 1 - e cos E >= 1 - e > 0, from E = M (for
  // e < 0.8) or E = pi (beyond, where the start near M can overshoot); converges in a
  // handful of iterations to the last bit.
  [[nodiscard]] double eccentric_anomaly(double mean) const {
    double anomaly = e_ < 0.8 ? mean : std::copysign(std::numbers::pi, mean);
    for (int i = 0; i < 50; ++i) {
      const double change = (anomaly - e_ * std::sin(anomaly) - mean) / (1.0 - e_ * std::cos(anomaly));
      anomaly -= change;
      if (std::abs(change) <= 1e-15) break;
    }
    return anomaly;
  }

  double e_;
};

}  // namespace plume
