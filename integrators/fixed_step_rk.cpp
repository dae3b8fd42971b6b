#include "integrators/fixed_step_rk.h"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace aerocosim {

namespace {

/// out = sum_t w[terms[t]] F_{terms[t]} + x for a state of N components: every component
/// summed in the same order as the general loop (the same bits), the partial sums held in
/// registers across the terms, which a size known only at run time does not allow. True if
/// some component of the result is a zero.
template <int N>
bool sumOfSize(const double* w, const int* terms, std::size_t n_terms, const double* stages, const double* x,
               double* out) {
  double z[N];
  const double* F0 = stages + static_cast<std::size_t>(terms[0]) * N;
  const double w0 = w[terms[0]];
  for (int i = 0; i < N; ++i) z[i] = w0 * F0[i];
  for (std::size_t t = 1; t < n_terms; ++t) {
    const double* Ft = stages + static_cast<std::size_t>(terms[t]) * N;
    const double wt = w[terms[t]];
    for (int i = 0; i < N; ++i) z[i] += wt * Ft[i];
  }
  bool zero = false;
  for (int i = 0; i < N; ++i) {
    out[i] = z[i] + x[i];
    zero |= out[i] == 0.0;
  }
  return zero;
}

constexpr int kLargestFixedSize = 24;  // the PVTOL states are 11 to 14 long (the omni MAV's 40: the general loop)

template <std::size_t... I>
constexpr std::array<FixedStepRk::Sum, sizeof...(I)> sumsOfSizes(std::index_sequence<I...>) {
  return {&sumOfSize<static_cast<int>(I) + 1>...};
}

FixedStepRk::Sum sumFor(int n) {
  static constexpr auto sums = sumsOfSizes(std::make_index_sequence<kLargestFixedSize>{});
  return n >= 1 && n <= kLargestFixedSize ? sums[static_cast<std::size_t>(n - 1)] : nullptr;
}

}  // namespace

FixedStepRk::FixedStepRk(int n, Rhs rhs, void* user, const ExplicitTableau& tableau, double step_s)
    : n_(n), rhs_(rhs), user_(user), tableau_(tableau), h_(step_s), sum_(sumFor(n)) {
  if (!(step_s > 0.0)) throw std::invalid_argument("FixedStepRk: the step must be positive");
  const int s = tableau.stages;
  hA_.assign(static_cast<std::size_t>(s) * s, 0.0);
  hb_.assign(s, 0.0);
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < i; ++j) hA_[i * s + j] = h_ * tableau.A[i][j];
    hb_[i] = h_ * tableau.b[i];
  }
  dead_.assign(s, 0);
  for (int k = 1; k < s; ++k) {
    bool used = tableau.b[k] != 0.0 || (tableau.last_stage_starts_next_step && k == s - 1);
    for (int i = k + 1; i < s; ++i) used = used || tableau.A[i][k] != 0.0;
    dead_[k] = !used;
  }
  stage_terms_.resize(s);
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < i; ++j)
      if (tableau.A[i][j] != 0.0) stage_terms_[i].push_back(j);
  for (int j = 0; j < s; ++j)
    if (tableau.b[j] != 0.0) solution_terms_.push_back(j);
  for (int i = 1; i < s; ++i)
    if (stage_terms_[i].empty())
      throw std::invalid_argument(std::string("FixedStepRk: tableau ") + tableau.name + " has a stage with no weight");
  if (solution_terms_.empty())
    throw std::invalid_argument(std::string("FixedStepRk: tableau ") + tableau.name + " has no solution weight");
  evaluated_.assign(s, 0);
  stages_.assign(static_cast<std::size_t>(s) * n, 0.0);
  on_demand_.assign(static_cast<std::size_t>(s) * n, 0.0);
  y_.assign(n, 0.0);
  x_.assign(n, 0.0);
}

void FixedStepRk::reset(double t, const double* x) {
  std::memcpy(x_.data(), x, sizeof(double) * n_);
  t_ = t;
  restarted_ = true;
}

void FixedStepRk::combine(const double* w, const std::vector<int>& terms, int stages, double* out) {
  // Term by term over the components (the loops vectorize; each component still sums in
  // ARKODE's order).
  const int n = n_;
  double* __restrict z = out;
  if (sum_) {
    if (!sum_(w, terms.data(), terms.size(), stages_.data(), x_.data(), z)) return;  // no zero to sign
  } else {
    const double* __restrict F0 = F(terms[0]);
    const double w0 = w[terms[0]];
    for (int i = 0; i < n; ++i) z[i] = w0 * F0[i];
    for (std::size_t t = 1; t < terms.size(); ++t) {
      const double* __restrict Ft = F(terms[t]);
      const double wt = w[terms[t]];
      for (int i = 0; i < n; ++i) z[i] += wt * Ft[i];
    }
    const double* __restrict x = x_.data();
    for (int i = 0; i < n; ++i) z[i] += x[i];
  }
  for (int i = 0; i < n; ++i)
    if (z[i] == 0.0) z[i] = combineExactly(w, stages, i);  // a zero: its sign, as ARKODE's
}

double FixedStepRk::combineExactly(const double* w, int stages, int i) {
  double z = w[0] * F(0)[i];
  for (int k = 1; k < stages; ++k) {
    if (dead_[k] && !evaluated_[k]) {
      if (!(z == 0.0 && std::signbit(z))) continue;  // 0 * F_k leaves any other sum as it is
      evaluateStage(k);
    }
    z += w[k] * F(k)[i];
  }
  return z + x_[i];
}

void FixedStepRk::evaluateStage(int k) {
  // A dead stage evaluated on demand builds its Y apart: y_ may hold the stage being built.
  double* y = dead_[k] ? &on_demand_[static_cast<std::size_t>(k) * n_] : y_.data();
  combine(&hA_[static_cast<std::size_t>(k) * tableau_.stages], stage_terms_[k], k, y);
  rhs_(t_ + tableau_.c[k] * h_, y, F(k), user_);
  ++evaluations_;
  evaluated_[k] = 1;
}

void FixedStepRk::step() {
  const int s = tableau_.stages;
  std::memset(evaluated_.data(), 0, evaluated_.size());
  if (!restarted_ && tableau_.last_stage_starts_next_step) {
    std::memcpy(F(0), F(s - 1), sizeof(double) * n_);
  } else {
    rhs_(t_, x_.data(), F(0), user_);
    ++evaluations_;
  }
  evaluated_[0] = 1;
  for (int k = 1; k < s; ++k)
    if (!dead_[k]) evaluateStage(k);
  combine(hb_.data(), solution_terms_, s, y_.data());
  x_.swap(y_);
  t_ = t_ + h_;
  restarted_ = false;
}

void FixedStepRk::advanceTo(double t_out, double* x) {
  do {
    step();
  } while (t_ < t_out - 0.5 * h_);
  if (std::fabs(t_ - t_out) > 1e-6 * h_)  // rounding of the summed steps aside
    throw std::logic_error("FixedStepRk: a fixed-step method reaches only multiples of its step; asked for " +
                           std::to_string(t_out) + ", reached " + std::to_string(t_));
  std::memcpy(x, x_.data(), sizeof(double) * n_);
}

}  // namespace aerocosim
