#pragma once
/// @file
/// A system integrated by OdeIntegrator from x0 over [0, T] with a fixed output step, the state
/// kept at every step (x0 first): what the integrator tests compare between methods.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "integrators/ode_integrator.h"

namespace aerocosim {

template <typename System>
std::vector<Eigen::VectorXd> integrateOnAGrid(System& sys, Eigen::VectorXd x, IntegrationMethod method, double T,
                                              double step, double tolerance) {
  OdeIntegrator dut(static_cast<int>(x.size()), &System::rhs, &sys, method, step, tolerance, tolerance);
  dut.reset(0.0, x.data());
  std::vector<Eigen::VectorXd> out{x};
  const int steps = static_cast<int>(std::lround(T / step));
  for (int k = 1; k <= steps; ++k) {
    dut.advanceTo(k * step, x.data());
    out.push_back(x);
  }
  return out;
}

}  // namespace aerocosim
