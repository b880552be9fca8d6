#include "systems/reference/accuracy_method.hpp"

#include <vector>

namespace plume {
namespace {

AccuracyMethod integrator_method(Integrator m) {
  AccuracyMethod method;
  method.name = std::string(name(m));
  method.integrator = m;
  return method;
}

AccuracyMethod odeint_method(std::string name, AccuracyMethod::Kind kind, std::string peer_of) {
  AccuracyMethod method;
  method.name = std::move(name);
  method.kind = kind;
  method.peer_of = std::move(peer_of);
  return method;
}

}  // namespace

AccuracyMethod tableau_method(const ButcherTableau& tableau) {
  AccuracyMethod method;
  method.name = tableau.name;
  method.kind = AccuracyMethod::Kind::tableau;
  method.tableau = tableau;
  return method;
}

AccuracyMethod adaptive_method(const ButcherTableau& pair) {
  AccuracyMethod method = tableau_method(pair);
  method.kind = AccuracyMethod::Kind::adaptive;
  return method;
}

std::span<const AccuracyMethod> accuracy_methods() {
  static const std::vector<AccuracyMethod> methods = [] {
    AccuracyMethod dopri5 = tableau_method(tableaux::dormand_prince54());
    dopri5.name = "dopri5";
    return std::vector<AccuracyMethod>{
        // The engine's own hand-written steps where it has them, the tableau step otherwise.
        integrator_method(Integrator::euler),
        integrator_method(Integrator::midpoint),
        tableau_method(tableaux::heun()),
        tableau_method(tableaux::ralston()),
        tableau_method(tableaux::kutta3()),
        integrator_method(Integrator::rk4),
        tableau_method(tableaux::rk38()),
        dopri5,
        integrator_method(Integrator::symplectic_euler),
        integrator_method(Integrator::verlet),
        integrator_method(Integrator::implicit_euler),
        integrator_method(Integrator::bdf2),
        adaptive_method(tableaux::bogacki_shampine32()),
        adaptive_method(tableaux::dormand_prince54()),
        odeint_method("odeint_rk4", AccuracyMethod::Kind::odeint_rk4, "rk4"),
        odeint_method("odeint_dopri5", AccuracyMethod::Kind::odeint_dopri5, "dopri54"),
    };
  }();
  return methods;
}

const AccuracyMethod* find_accuracy_method(std::string_view name) {
  for (const AccuracyMethod& m : accuracy_methods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace plume
