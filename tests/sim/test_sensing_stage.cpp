// The sensing stage: delay, filter, bias and noise, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensing_stage.hpp"

namespace limbmpc::sim {
namespace {

Measurement reading(double q0, double f0) {
  Measurement m;
  m.q.resize(2);
  m.q << q0, -q0;
  m.paddles.resize(2);
  m.paddles[0].force = limb::Vec2(f0, 2 * f0);
  m.paddles[1].force = limb::Vec2(-f0, 0.5 * f0);
  return m;
}

TEST(SensingStage, PerfectSensingIsInactive) {
  SensingParams p;
  EXPECT_FALSE(p.active());
  p.angle_bias = limb::JointVector::Zero(2);
  EXPECT_FALSE(p.active());
  p.latency = 0.001;
  EXPECT_TRUE(p.active());
}

TEST(SensingStage, LatencyIsADelayLineOfWholeSteps) {
  SensingParams p;
  p.latency = 0.05;  // 50 steps at 1 kHz
  SensingStage stage(p, 0.001);
  EXPECT_EQ(stage.latency_steps(), 50);
  stage.reset(reading(0.0, 0.0));
  for (int k = 1; k <= 200; ++k) {
    stage.push(reading(k, k));
    const double expected = std::max(0, k - 50);
    ASSERT_EQ(stage.output().q[0], expected) << k;
    ASSERT_EQ(stage.output().force[2], -expected) << k;
  }
}

TEST(SensingStage, TheForceFilterIsAFirstOrderLowPass) {
  SensingParams p;
  p.force_filter_hz = 5.0;
  SensingStage stage(p, 0.001);
  stage.reset(reading(0.0, 0.0));
  // A unit step settles to 1 - e^-1 after one time constant, 1 / (2 pi 5 Hz) = 31.8 ms.
  const double tau = 1.0 / (2.0 * M_PI * 5.0);
  const int n = static_cast<int>(std::lround(tau / 0.001));
  for (int k = 0; k < n; ++k) stage.push(reading(0.0, 1.0));
  EXPECT_NEAR(stage.output().force[0], 1.0 - std::exp(-1.0), 0.01);
  EXPECT_EQ(stage.output().q[0], 0.0);  // angles are not filtered
}

TEST(SensingStage, BiasAndNoiseHaveTheirSizeAndTheSeedDecides) {
  SensingParams p;
  p.angle_noise = 0.01;
  p.force_noise = 2.0;
  p.angle_bias = limb::JointVector::Constant(2, 0.005);
  p.force_bias = limb::ContactVector::Constant(4, -1.0);
  p.seed = 7;
  SensingStage a(p, 0.001), b(p, 0.001);
  p.seed = 8;
  SensingStage c(p, 0.001);
  const Measurement truth = reading(0.3, 10.0);
  a.reset(truth);
  b.reset(truth);
  c.reset(truth);
  double sum_q = 0, sq_q = 0, sum_f = 0, sq_f = 0;
  bool differs = false;
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) {
    a.push(truth);
    b.push(truth);
    c.push(truth);
    ASSERT_EQ(a.output().q, b.output().q);  // same seed, same values
    ASSERT_EQ(a.output().force, b.output().force);
    differs |= a.output().q[0] != c.output().q[0];
    const double eq = a.output().q[0] - truth.q[0], ef = a.output().force[1] - truth.paddles[0].force.y();
    sum_q += eq;
    sq_q += eq * eq;
    sum_f += ef;
    sq_f += ef * ef;
  }
  EXPECT_TRUE(differs);
  const double mean_q = sum_q / samples, mean_f = sum_f / samples;
  EXPECT_NEAR(mean_q, 0.005, 4 * 0.01 / std::sqrt(samples));
  EXPECT_NEAR(std::sqrt(sq_q / samples - mean_q * mean_q), 0.01, 0.0005);
  EXPECT_NEAR(mean_f, -1.0, 4 * 2.0 / std::sqrt(samples));
  EXPECT_NEAR(std::sqrt(sq_f / samples - mean_f * mean_f), 2.0, 0.1);
}

}  // namespace
}  // namespace limbmpc::sim
