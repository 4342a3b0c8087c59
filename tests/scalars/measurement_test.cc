// Linear error propagation: the algebra of Measurement (correlations through shared ids),
// the uncertainty of a mass matrix against its closed form, and σ of a simulated double
// pendulum against a Monte-Carlo run while the linearization holds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scalars/measurement_dynamics.h"
#include "models_dir.h"

namespace robodyn {
namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

TEST(Measurement, PropagatesFirstOrderWithCorrelations) {
  const Measurement x = Measurement::input(2.0, 0.1), y = Measurement::input(3.0, 0.2);
  EXPECT_EQ((x - x).uncertainty(), 0.0);  // the same input: fully correlated
  EXPECT_DOUBLE_EQ((x + x).uncertainty(), 0.2);
  EXPECT_DOUBLE_EQ((x + y).uncertainty(), std::hypot(0.1, 0.2));  // independent inputs
  const Measurement p = x * y;
  EXPECT_DOUBLE_EQ(p.value(), 6.0);
  EXPECT_DOUBLE_EQ(p.uncertainty(), std::hypot(3.0 * 0.1, 2.0 * 0.2));
  EXPECT_DOUBLE_EQ(p.derivative(x), 3.0);
  EXPECT_DOUBLE_EQ((x / y).derivative(y), -2.0 / 9.0);
  EXPECT_DOUBLE_EQ(sin(x).derivative(x), std::cos(2.0));
  EXPECT_DOUBLE_EQ(sqrt(y).derivative(y), 0.5 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(atan2(y, x).derivative(x), -3.0 / 13.0);
  EXPECT_DOUBLE_EQ(p.covariance(x), 3.0 * 0.01);
  EXPECT_DOUBLE_EQ((sin(x) * sin(x) + cos(x) * cos(x)).uncertainty() + 1.0, 1.0);
  EXPECT_THROW(p.derivative(p), Error);
  EXPECT_THROW(Measurement::input(1.0, -0.1), Error);
  Measurement many = 0.0;
  for (int i = 0; i < Measurement::kMaxInputs; ++i) many += Measurement::input(1.0, 1.0);
  EXPECT_DOUBLE_EQ(many.uncertainty(), std::sqrt(double(Measurement::kMaxInputs)));
  EXPECT_THROW(many += Measurement::input(1.0, 1.0), Error);
}

TEST(Measurement, MassMatrixUncertaintyMatchesClosedForm) {
  // Double pendulum: M11 = 3 + 2 cos q2, M12 = 2/3 + cos q2 (tests/scalars/symbolic_test.cc).
  const Mechanism m = mechanism_from_urdf(kModels + "/double_pendulum/double_pendulum.urdf");
  MechanismState<Measurement> state(m);
  VecX<Measurement> q(2);
  q << Measurement::input(0.4, 0.05), Measurement::input(0.5, 0.05);
  state.set_q(q);
  MatX<Measurement> M(2, 2);
  mass_matrix(state, M);
  EXPECT_NEAR(M(0, 0).value(), 3.0 + 2.0 * std::cos(0.5), 1e-14);
  EXPECT_NEAR(M(0, 0).uncertainty(), 2.0 * std::sin(0.5) * 0.05, 1e-14);
  EXPECT_NEAR(M(0, 1).uncertainty(), std::sin(0.5) * 0.05, 1e-14);
  EXPECT_NEAR(M(0, 0).derivative(q[0]), 0.0, 1e-14);  // M does not depend on q1
  EXPECT_NEAR(M(0, 0).covariance(M(0, 1)), 2.0 * std::pow(std::sin(0.5) * 0.05, 2), 1e-15);
}

TEST(Measurement, SimulatedSigmaMatchesMonteCarloWhileLinear) {
  const Mechanism m = mechanism_from_urdf(kModels + "/double_pendulum/double_pendulum.urdf");
  const double dt = 1e-3, sigma = 0.05;
  const int steps = 3000, every = 10, samples = 400;  // 3 s
  VecX<Measurement> x0 = VecX<Measurement>::Zero(4);
  x0[0] = Measurement::input(0.4, sigma);
  x0[1] = Measurement::input(0.5, sigma);
  std::vector<double> lin;
  simulate_passive<Measurement>(m, x0, dt, steps, every,
                                [&](double, const VecX<Measurement>& x) { lin.push_back(x[3].uncertainty()); });
  std::vector<double> sum(lin.size(), 0.0), sum2(lin.size(), 0.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int s = 0; s < samples; ++s) {
    VecX<double> x = VecX<double>::Zero(4);
    x[0] = 0.4 + noise(rng);
    x[1] = 0.5 + noise(rng);
    std::size_t i = 0;
    simulate_passive<double>(m, x, dt, steps, every, [&](double, const VecX<double>& xs) {
      sum[i] += xs[3];
      sum2[i] += xs[3] * xs[3];
      ++i;
    });
  }
  // RMS σ over 0.5 s windows (pointwise, σ_lin has near-zero dips where second-order terms
  // dominate). Measured with 2000 runs: within 4 % up to 4 s; 400 runs add ~4 % noise.
  const int window = 50;
  for (std::size_t k = 1; k + window <= lin.size(); k += window) {
    double sl = 0, sm = 0;
    for (std::size_t i = k; i < k + window; ++i) {
      const double mean = sum[i] / samples;
      sl += lin[i] * lin[i];
      sm += (sum2[i] - samples * mean * mean) / (samples - 1);
    }
    EXPECT_NEAR(std::sqrt(sl / sm), 1.0, 0.12) << "window starting at t = " << k * every * dt << " s";
  }
}

}  // namespace
}  // namespace robodyn
