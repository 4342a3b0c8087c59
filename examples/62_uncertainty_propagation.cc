// Uncertainty propagation through a simulation (issue 8, the paper's Figure 4): the double
// pendulum (models/double_pendulum) released at rest from q = (0.4 ± 0.05, 0.5 ± 0.05) rad,
// simulated by the sim module's RK4 with robodyn::Measurement (linear error propagation),
// against a Monte-Carlo run of the double simulation from normally distributed starts.
// Writes uncertainty_propagation.csv and .svg (elbow velocity: mean ± σ) into the directory
// given as argv[1] (default: the system's temporary directory) and prints until when the
// linearized σ stays within 15 % of the Monte-Carlo σ.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scalars/band_plot.h"
#include "robodyn/scalars/measurement_dynamics.h"

using namespace robodyn;

int main(int argc, char** argv) {
  const bool short_run = std::getenv("ROBODYN_EXAMPLE_SHORT") != nullptr;
  const std::filesystem::path dir = argc > 1 ? argv[1] : std::filesystem::temp_directory_path().string();
  const Mechanism pendulum = mechanism_from_urdf("models/double_pendulum/double_pendulum.urdf");
  const double dt = 1e-3, duration = short_run ? 3.0 : 10.0;
  const int steps = static_cast<int>(std::lround(duration / dt)), every = 10;
  const int samples = short_run ? 200 : 2000;
  const double q1 = 0.4, q2 = 0.5, sigma = 0.05;

  // Linear propagation: one run with two independent inputs.
  VecX<Measurement> x0 = VecX<Measurement>::Zero(4);
  x0[0] = Measurement::input(q1, sigma);
  x0[1] = Measurement::input(q2, sigma);
  std::vector<double> t, lin_mean, lin_sigma;
  simulate_passive<Measurement>(pendulum, x0, dt, steps, every, [&](double time, const VecX<Measurement>& x) {
    t.push_back(time);
    lin_mean.push_back(x[3].value());  // elbow velocity
    lin_sigma.push_back(x[3].uncertainty());
  });

  // Monte Carlo: the same system in double from N(q, σ²) starts.
  std::vector<double> sum(t.size(), 0.0), sum2(t.size(), 0.0);
  std::mt19937 rng(2019);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int s = 0; s < samples; ++s) {
    VecX<double> x = VecX<double>::Zero(4);
    x[0] = q1 + noise(rng);
    x[1] = q2 + noise(rng);
    std::size_t i = 0;
    simulate_passive<double>(pendulum, x, dt, steps, every, [&](double, const VecX<double>& xs) {
      sum[i] += xs[3];
      sum2[i] += xs[3] * xs[3];
      ++i;
    });
  }
  std::vector<double> mc_mean(t.size()), mc_sigma(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    mc_mean[i] = sum[i] / samples;
    mc_sigma[i] = std::sqrt(std::max(0.0, (sum2[i] - samples * mc_mean[i] * mc_mean[i]) / (samples - 1)));
  }

  // Where the linearization holds. Pointwise, σ_lin dips towards 0 wherever the first-order
  // sensitivity of the elbow velocity nearly vanishes while second-order terms keep σ_MC up,
  // so compare the RMS of σ over 0.5 s windows: the first window off by more than 15 %.
  const int window = static_cast<int>(std::lround(0.5 / (dt * every)));
  double valid_until = t.back(), worst = 0.0;
  for (std::size_t k = 1; k + window <= t.size(); k += window) {
    double sl = 0, sm = 0;
    for (std::size_t i = k; i < k + window; ++i) { sl += lin_sigma[i] * lin_sigma[i]; sm += mc_sigma[i] * mc_sigma[i]; }
    const double ratio = std::sqrt(sl / sm);
    if (std::abs(ratio - 1.0) > 0.15) { valid_until = t[k - 1]; break; }
    worst = std::max(worst, std::abs(ratio - 1.0));
  }
  double pointwise_until = t.back();
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(lin_sigma[i] - mc_sigma[i]) > 0.15 * mc_sigma[i]) { pointwise_until = t[i]; break; }

  const std::string csv = (dir / "uncertainty_propagation.csv").string();
  const std::string svg = (dir / "uncertainty_propagation.svg").string();
  std::ofstream out(csv);
  out << "t,linear_mean,linear_sigma,monte_carlo_mean,monte_carlo_sigma\n";
  for (std::size_t i = 0; i < t.size(); ++i)
    out << t[i] << "," << lin_mean[i] << "," << lin_sigma[i] << "," << mc_mean[i] << "," << mc_sigma[i] << "\n";
  out.close();
  write_band_plot_svg(svg, "Double pendulum from q = (0.4 ± 0.05, 0.5 ± 0.05) rad: elbow velocity",
                      "elbow velocity [rad/s]", t,
                      {{"linear propagation (Measurement): value ± σ", lin_mean, lin_sigma, "#1f77b4"},
                       {"Monte Carlo (" + std::to_string(samples) + " runs): mean ± σ", mc_mean, mc_sigma, "#d62728", true}});
  std::printf("double pendulum, %g s, RK4 at %g s, %d Monte-Carlo runs\n", duration, dt, samples);
  for (double probe : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0}) {
    if (probe > duration) break;
    const std::size_t i = static_cast<std::size_t>(std::lround(probe / (dt * every)));
    std::printf("  t = %4.1f s: elbow velocity %+.4f ± %.4f (linear), %+.4f ± %.4f (Monte Carlo)\n", t[i], lin_mean[i],
                lin_sigma[i], mc_mean[i], mc_sigma[i]);
  }
  std::printf("RMS sigma over 0.5 s windows within 15 %% of Monte Carlo until t = %.2f s (largest difference "
              "before: %.1f %%); pointwise within 15 %% until t = %.2f s\n", valid_until, 100 * worst, pointwise_until);
  std::printf("wrote %s and %s\n", csv.c_str(), svg.c_str());
  return 0;
}
