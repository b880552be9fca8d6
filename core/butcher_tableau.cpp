#include "core/butcher_tableau.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace plume {
namespace {

constexpr double kCoefficientTolerance = 1e-12;  // row sums against c, weight sums against 1
constexpr double kOrderConditionTolerance = 1e-10;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// "/field" and "/field/i". Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on
// "literal" + std::string temporaries.
std::string field_path(std::string_view field) {
  std::string path = "/";
  path += field;
  return path;
}

std::string index_path(std::string_view field, std::size_t i) {
  std::string path = field_path(field);
  path += '/';
  path += std::to_string(i);
  return path;
}

// "1 row", "2 rows".
std::string count(std::size_t n, std::string_view one, std::string_view many) {
  std::string text = std::to_string(n);
  text += ' ';
  text += n == 1 ? one : many;
  return text;
}

// One entry per stage: q of them, q the number of rows of A.
std::optional<TableauDefect> size_defect(std::string_view field, std::size_t size, std::size_t q,
                                         std::string_view what) {
  if (size == q) return std::nullopt;
  return TableauDefect{field_path(field), "expected one " + std::string(what) + " per stage (" + count(q, "row", "rows") +
                                              " of A), got " + std::to_string(size)};
}

std::optional<TableauDefect> finite_defect(std::string_view field, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return TableauDefect{index_path(field, i), "expected a finite number"};
  }
  return std::nullopt;
}

std::optional<TableauDefect> sum_defect(std::string_view field, const std::vector<double>& w) {
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  if (std::abs(sum - 1.0) <= kCoefficientTolerance) return std::nullopt;
  return TableauDefect{field_path(field),
                       "the weights must sum to 1 (consistency: the method must reproduce x' = 1), got " + number(sum)};
}

// A rooted tree of Butcher's order theory: its children (indices of earlier, smaller
// trees, in non-increasing order so each multiset of children appears once), its node
// count and its density gamma(t) = |t| * prod gamma(child).
struct RootedTree {
  std::vector<std::size_t> children;
  int nodes = 1;
  double density = 1.0;
};

// Every rooted tree of up to kMaxCheckedOrder nodes, ordered by node count.
const std::vector<RootedTree>& rooted_trees() {
  static const std::vector<RootedTree> trees = [] {
    std::vector<RootedTree> all{RootedTree{}};
    for (int n = 2; n <= kMaxCheckedOrder; ++n) {
      const std::size_t smaller = all.size();  // every tree found so far has fewer than n nodes
      std::vector<std::size_t> children;
      // Chooses children with indices <= `largest` whose nodes add up to `left`.
      auto choose = [&](auto& self, std::size_t largest, int left) -> void {
        if (left == 0) {
          RootedTree t{children, n, static_cast<double>(n)};
          for (std::size_t child : children) t.density *= all[child].density;
          all.push_back(std::move(t));
          return;
        }
        for (std::size_t i = 0; i <= largest && i < smaller; ++i) {
          if (all[i].nodes > left) break;
          children.push_back(i);
          self(self, i, left - all[i].nodes);
          children.pop_back();
        }
      };
      choose(choose, smaller - 1, n - 1);
    }
    return all;
  }();
  return trees;
}

}  // namespace

std::size_t ButcherTableau::solution_stages() const noexcept {
  std::size_t used = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b[i] != 0.0) used = i + 1;
  }
  return used;
}

bool ButcherTableau::first_same_as_last() const noexcept {
  const std::size_t q = stages();
  if (q < 2 || b[q - 1] != 0.0 || c[q - 1] != 1.0) return false;
  for (std::size_t j = 0; j + 1 < q; ++j) {
    if (a[q - 1][j] != b[j]) return false;
  }
  return true;
}

std::optional<TableauDefect> ButcherTableau::find_defect() const {
  const std::size_t q = a.size();
  if (q == 0) return TableauDefect{"/a", "expected at least one stage (a row of A)"};
  for (std::size_t i = 0; i < q; ++i) {
    if (a[i].size() != q) {
      return TableauDefect{index_path("a", i), "expected " + count(q, "entry", "entries") + " (A is square, " + count(q, "row", "rows") +
                                                   "), got " + std::to_string(a[i].size())};
    }
  }
  if (auto defect = size_defect("c", c.size(), q, "node")) return defect;
  if (auto defect = size_defect("b", b.size(), q, "weight")) return defect;
  if (b_hat) {
    if (auto defect = size_defect("b_hat", b_hat->size(), q, "weight")) return defect;
  }
  if (auto defect = finite_defect("c", c)) return defect;
  for (std::size_t i = 0; i < q; ++i) {
    for (std::size_t j = 0; j < q; ++j) {
      const std::string where = index_path("a", i) + "/" + std::to_string(j);
      if (!std::isfinite(a[i][j])) return TableauDefect{where, "expected a finite number"};
      if (j >= i && a[i][j] != 0.0) {
        return TableauDefect{where, "A must be strictly lower-triangular (an explicit stage uses only earlier "
                                    "stages): expected 0 on and above the diagonal, got " + number(a[i][j])};
      }
    }
  }
  if (auto defect = finite_defect("b", b)) return defect;
  if (b_hat) {
    if (auto defect = finite_defect("b_hat", *b_hat)) return defect;
  }
  for (std::size_t i = 0; i < q; ++i) {
    const double sum = std::accumulate(a[i].begin(), a[i].end(), 0.0);
    if (std::abs(sum - c[i]) > kCoefficientTolerance) {
      return TableauDefect{index_path("c", i), "each row of A must sum to its node c (stage " + std::to_string(i) +
                                                   " is evaluated at time t + c h): row sums to " + number(sum) +
                                                   ", c is " + number(c[i])};
    }
  }
  if (auto defect = sum_defect("b", b)) return defect;
  if (b_hat) return sum_defect("b_hat", *b_hat);
  return std::nullopt;
}

void ButcherTableau::validate() const {
  if (const auto defect = find_defect()) {
    throw std::invalid_argument("Butcher tableau \"" + name + "\": " + defect->where + ": " + defect->message);
  }
}

int runge_kutta_order(const std::vector<std::vector<double>>& a, std::span<const double> weights) {
  const std::vector<RootedTree>& trees = rooted_trees();
  const std::size_t q = weights.size();
  // For each tree t the stage vector u(t)_i = prod over children s of (A u(s))_i, u = 1
  // for the single node; the tree's condition is w . u(t) = 1 / gamma(t).
  std::vector<std::vector<double>> a_times_u(trees.size(), std::vector<double>(q));
  int order = 0;
  for (std::size_t t = 0; t < trees.size(); ++t) {
    std::vector<double> u(q, 1.0);
    for (std::size_t child : trees[t].children) {
      for (std::size_t i = 0; i < q; ++i) u[i] *= a_times_u[child][i];
    }
    for (std::size_t i = 0; i < q; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < q; ++j) sum += a[i][j] * u[j];
      a_times_u[t][i] = sum;
    }
    double phi = 0.0;
    for (std::size_t i = 0; i < q; ++i) phi += weights[i] * u[i];
    const bool holds = std::abs(phi - 1.0 / trees[t].density) <= kOrderConditionTolerance;
    const bool last_of_its_size = t + 1 == trees.size() || trees[t + 1].nodes != trees[t].nodes;
    if (!holds) return order;
    if (last_of_its_size) order = trees[t].nodes;
  }
  return order;
}

ButcherTableau make_butcher_tableau(std::string name, std::vector<double> c, std::vector<std::vector<double>> a,
                                    std::vector<double> b, std::optional<std::vector<double>> b_hat) {
  ButcherTableau t{std::move(name), std::move(c), std::move(a), std::move(b), std::move(b_hat)};
  t.validate();
  t.order = runge_kutta_order(t.a, t.b);
  if (t.b_hat) t.embedded_order = runge_kutta_order(t.a, *t.b_hat);
  return t;
}

namespace tableaux {

const ButcherTableau& euler() {
  static const ButcherTableau t = make_butcher_tableau("euler", {0.0}, {{0.0}}, {1.0});
  return t;
}

const ButcherTableau& midpoint() {
  static const ButcherTableau t = make_butcher_tableau("midpoint", {0.0, 0.5}, {{0.0, 0.0}, {0.5, 0.0}}, {0.0, 1.0});
  return t;
}

const ButcherTableau& heun() {
  static const ButcherTableau t = make_butcher_tableau("heun", {0.0, 1.0}, {{0.0, 0.0}, {1.0, 0.0}}, {0.5, 0.5});
  return t;
}

const ButcherTableau& ralston() {
  static const ButcherTableau t =
      make_butcher_tableau("ralston", {0.0, 2.0 / 3}, {{0.0, 0.0}, {2.0 / 3, 0.0}}, {0.25, 0.75});
  return t;
}

const ButcherTableau& kutta3() {
  static const ButcherTableau t = make_butcher_tableau(
      "kutta3", {0.0, 0.5, 1.0}, {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {-1.0, 2.0, 0.0}}, {1.0 / 6, 2.0 / 3, 1.0 / 6});
  return t;
}

const ButcherTableau& rk4() {
  static const ButcherTableau t = make_butcher_tableau(
      "rk4", {0.0, 0.5, 0.5, 1.0},
      {{0.0, 0.0, 0.0, 0.0}, {0.5, 0.0, 0.0, 0.0}, {0.0, 0.5, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}},
      {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6});
  return t;
}

const ButcherTableau& rk38() {
  static const ButcherTableau t = make_butcher_tableau(
      "rk38", {0.0, 1.0 / 3, 2.0 / 3, 1.0},
      {{0.0, 0.0, 0.0, 0.0}, {1.0 / 3, 0.0, 0.0, 0.0}, {-1.0 / 3, 1.0, 0.0, 0.0}, {1.0, -1.0, 1.0, 0.0}},
      {1.0 / 8, 3.0 / 8, 3.0 / 8, 1.0 / 8});
  return t;
}

// Dormand & Prince (1980). The 5th-order solution is propagated (local extrapolation) and
// the 4th-order one only measures the error.
const ButcherTableau& dormand_prince54() {
  static const ButcherTableau t = make_butcher_tableau(
      "dopri54", {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0},
      {{0, 0, 0, 0, 0, 0, 0},
       {1.0 / 5, 0, 0, 0, 0, 0, 0},
       {3.0 / 40, 9.0 / 40, 0, 0, 0, 0, 0},
       {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0, 0},
       {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0, 0},
       {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0, 0},
       {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0}},
      {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0},
      std::vector<double>{5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200, 187.0 / 2100,
                          1.0 / 40});
  return t;
}

// Bogacki & Shampine (1989): 3rd-order solution, 2nd-order estimate.
const ButcherTableau& bogacki_shampine32() {
  static const ButcherTableau t = make_butcher_tableau(
      "bs32", {0.0, 0.5, 0.75, 1.0},
      {{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.75, 0, 0}, {2.0 / 9, 1.0 / 3, 4.0 / 9, 0}},
      {2.0 / 9, 1.0 / 3, 4.0 / 9, 0}, std::vector<double>{7.0 / 24, 0.25, 1.0 / 3, 0.125});
  return t;
}

}  // namespace tableaux

std::span<const ButcherTableau* const> butcher_tableau_presets() {
  static const std::array<const ButcherTableau*, 9> presets = {
      &tableaux::euler(), &tableaux::midpoint(), &tableaux::heun(),
      &tableaux::ralston(), &tableaux::kutta3(), &tableaux::rk4(),
      &tableaux::rk38(), &tableaux::dormand_prince54(), &tableaux::bogacki_shampine32()};
  return presets;
}

const ButcherTableau* find_butcher_tableau(std::string_view name) {
  for (const ButcherTableau* t : butcher_tableau_presets()) {
    if (t->name == name) return t;
  }
  return nullptr;
}

}  // namespace plume
