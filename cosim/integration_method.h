#pragma once
/// @file
/// The plant's integration methods (integrators/ode_integrator.h says what each is), as a
/// scenario names them (`integrator.method`).

#include <string>

namespace aerocosim {

enum class IntegrationMethod { Erk8, Erk4, Rk6, Cvode };

inline const char* methodName(IntegrationMethod m) {
  switch (m) {
    case IntegrationMethod::Erk8:
      return "erk8";
    case IntegrationMethod::Erk4:
      return "erk4";
    case IntegrationMethod::Rk6:
      return "rk6";
    case IntegrationMethod::Cvode:
      return "cvode";
  }
  return "?";
}

/// false (out untouched) for a name that is none of them.
inline bool parseIntegrationMethod(const std::string& name, IntegrationMethod& out) {
  for (auto m : {IntegrationMethod::Erk8, IntegrationMethod::Erk4, IntegrationMethod::Rk6, IntegrationMethod::Cvode})
    if (name == methodName(m)) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace aerocosim
