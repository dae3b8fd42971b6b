#pragma once
/// @file
/// A sensor's seeded Gaussian noise, given by its 3-sigma value. A draw is made even when the
/// noise is disabled, so that switching it off changes no other sample of the stream.

#include <cstdint>
#include <random>

namespace aerocosim {

class GaussianNoise {
 public:
  GaussianNoise(uint64_t seed, bool enabled) : rng_(seed), enabled_(enabled) {}
  double operator()(double three_sigma) {
    const double draw = gauss_(rng_);
    return enabled_ ? draw * three_sigma / 3.0 : 0.0;
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  bool enabled_;
};

}  // namespace aerocosim
