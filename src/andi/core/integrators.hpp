#pragma once
// Fixed-step integration of x_dot = f(x) for the plant between controller frames.
#include <Eigen/Dense>

namespace andi {

// One classical fourth-order Runge-Kutta step of length h for an autonomous right-hand side
// f(x) (the control is held constant over the step by the caller: zero-order hold). Vector is
// the state's type: with a fixed-size one (and f taking it) no stage touches the heap.
template <typename F, typename Vector>
Vector rk4_step(const F& f, const Vector& x, double h) {
  const Vector k1 = f(x);
  const Vector k2 = f(x + 0.5 * h * k1);
  const Vector k3 = f(x + 0.5 * h * k2);
  const Vector k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace andi
