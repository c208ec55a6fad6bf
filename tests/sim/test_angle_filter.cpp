// The joint-angle estimator (sim/angle_filter.hpp) on synthetic samples.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/angle_filter.hpp"

namespace limbmpc::sim {
namespace {

constexpr double kDt = 0.001;

double rms_error(AngleFilterKind kind, double rate, double sigma, double process_noise, bool give_rate) {
  AngleFilterParams p;
  p.kind = kind;
  p.measurement_noise = sigma;
  p.process_noise = process_noise;
  AngleFilter f(p, kDt);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  limb::JointVector z(1), u(1);
  z[0] = 0.3;
  u[0] = rate;
  f.reset(z);
  if (give_rate) f.set_rate(u);
  double sq = 0.0;
  int n = 0;
  for (int k = 1; k <= 20000; ++k) {
    const double truth = 0.3 + rate * k * kDt;
    z[0] = truth + noise(rng);
    f.update(z);
    if (k > 2000) {  // after the start-up
      sq += (f.estimate()[0] - truth) * (f.estimate()[0] - truth);
      ++n;
    }
  }
  return std::sqrt(sq / n);
}

TEST(AngleFilter, NoneIsTheSample) {
  AngleFilter f(AngleFilterParams{}, kDt);
  limb::JointVector z(2);
  z << 0.1, -0.2;
  f.reset(z);
  z << 0.4, 0.5;
  f.update(z);
  EXPECT_EQ(f.estimate(), z);
}

// A held angle, sigma 0.01 rad per 1 kHz sample: the Kalman filter's steady
// variance is about sqrt(Q R) (Q = 0.005^2 dt), an RMS error near 0.0013 rad.
TEST(AngleFilter, KalmanCutsTheNoiseOfAHeldAngle) {
  const double e = rms_error(AngleFilterKind::kalman, 0.0, 0.01, 0.005, false);
  EXPECT_LT(e, 0.0025);
  EXPECT_GT(e, 0.0005);
  EXPECT_LT(rms_error(AngleFilterKind::lowpass, 0.0, 0.01, 0.005, false), 0.005);
}

// A ramp at the paper's 0.017 rad/s: told the commanded rate, the Kalman
// filter follows it without lag; not told it lags (rate x its time
// constant); a 2 Hz low-pass lags 0.017 / (2 pi 2) = 1.4 mrad.
TEST(AngleFilter, KalmanUsesTheCommandedMotion) {
  const double told = rms_error(AngleFilterKind::kalman, 0.017, 1e-6, 0.005, true);
  const double not_told = rms_error(AngleFilterKind::kalman, 0.017, 0.01, 0.005, false);
  const double told_noisy = rms_error(AngleFilterKind::kalman, 0.017, 0.01, 0.005, true);
  EXPECT_LT(told, 1e-5);
  EXPECT_LT(told_noisy, not_told);
  EXPECT_NEAR(rms_error(AngleFilterKind::lowpass, 0.017, 1e-9, 0.005, false), 0.017 / (2 * M_PI * 2.0), 2e-4);
}

TEST(AngleFilter, NamesReadBack) {
  for (const AngleFilterKind k : {AngleFilterKind::none, AngleFilterKind::lowpass, AngleFilterKind::kalman}) {
    AngleFilterKind out = AngleFilterKind::none;
    ASSERT_TRUE(parse_angle_filter(to_string(k), out));
    EXPECT_EQ(out, k);
  }
  AngleFilterKind out;
  EXPECT_FALSE(parse_angle_filter("median", out));
}

}  // namespace
}  // namespace limbmpc::sim
