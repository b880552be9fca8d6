#pragma once
// The lecture's q-stage Runge-Kutta method as data: a Butcher tableau
//
//   c_1 |                          k_i = f(x + h sum_{j<i} a_ij k_j, t + c_i h)
//   c_2 | a_21                     x(t+h) = x + h sum_i b_i k_i
//   ... | ...   ...
//   c_q | a_q1  ...  a_q,q-1       an embedded pair adds a second weight row b_hat whose
//   ----+------------------        solution is of lower order: the difference of the two
//       | b_1   ...  b_q           estimates the step's error (adaptive_runge_kutta.hpp).
//
// A is strictly lower-triangular (each stage uses only earlier ones: an explicit method),
// its rows sum to c, and the weights sum to 1. The orders are not declared but found from
// the order conditions, so a tableau read from a file reports the order it really has.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace plume {

// What makes a tableau unusable: the entry at fault as a JSON pointer into the tableau's
// file layout ("/a/1/2", "/c", "/b_hat") and the reason.
struct TableauDefect {
  std::string where;
  std::string message;
};

struct ButcherTableau {
  std::string name;
  std::vector<double> c;
  std::vector<std::vector<double>> a;  // q rows of q entries, zero on and above the diagonal
  std::vector<double> b;
  std::optional<std::vector<double>> b_hat;
  int order = 0;           // of the solution b gives
  int embedded_order = 0;  // of the solution b_hat gives; 0 without b_hat

  [[nodiscard]] std::size_t stages() const noexcept { return b.size(); }
  [[nodiscard]] bool embedded() const noexcept { return b_hat.has_value(); }
  // The stages the solution needs: up to the last with a non-zero weight in b. Later
  // stages only feed the embedded error estimate (Dormand-Prince's seventh).
  [[nodiscard]] std::size_t solution_stages() const noexcept;
  // First same as last: the last stage is evaluated at the step's result (its row of A is
  // b and c = 1), so it is the next step's first stage and costs nothing there.
  [[nodiscard]] bool first_same_as_last() const noexcept;

  // The first defect found, in the order sizes (the rows of A count the stages), finite
  // entries, triangularity, row sums, weight sums.
  [[nodiscard]] std::optional<TableauDefect> find_defect() const;
  // Throws std::invalid_argument "Butcher tableau "name": /a/1/2: <reason>" on a defect.
  void validate() const;
};

// The highest order p <= kMaxCheckedOrder whose conditions sum_i w_i Phi_i(t) = 1/gamma(t)
// hold within 1e-10 for every rooted tree t of up to p nodes (Butcher's theory; c and A
// must already satisfy the row-sum condition). 0 when even sum w = 1 fails.
inline constexpr int kMaxCheckedOrder = 8;
int runge_kutta_order(const std::vector<std::vector<double>>& a, std::span<const double> weights);

// Validates the tableau and fills in its orders; throws std::invalid_argument on a defect.
ButcherTableau make_butcher_tableau(std::string name, std::vector<double> c, std::vector<std::vector<double>> a,
                                    std::vector<double> b, std::optional<std::vector<double>> b_hat = std::nullopt);

namespace tableaux {
const ButcherTableau& euler();               // 1st order
const ButcherTableau& midpoint();            // 2nd order, the lecture's midpoint method
const ButcherTableau& heun();                // 2nd order, the trapezoidal predictor-corrector
const ButcherTableau& ralston();             // 2nd order with the least error constant
const ButcherTableau& kutta3();              // Kutta's 3rd order
const ButcherTableau& rk4();                 // classic 4th order
const ButcherTableau& rk38();                // Kutta's 3/8 rule, 4th order
const ButcherTableau& dormand_prince54();    // 5(4), FSAL: the pair of MATLAB's ode45
const ButcherTableau& bogacki_shampine32();  // 3(2), FSAL: the pair of MATLAB's ode23
}  // namespace tableaux

// Every preset, in the order above; names are euler, midpoint, heun, ralston, kutta3, rk4,
// rk38, dopri54, bs32.
std::span<const ButcherTableau* const> butcher_tableau_presets();
const ButcherTableau* find_butcher_tableau(std::string_view name);

}  // namespace plume
