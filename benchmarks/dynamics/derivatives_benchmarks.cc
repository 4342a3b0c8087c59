// Derivatives of the dynamics on floating-base Atlas (issue 8): the analytical RNEA and
// ABA derivatives and the Dual (forward-mode) Jacobian of forward dynamics, each from a new
// state of the pool per iteration (atlas_states.h, as the other rows: kinematics included).
// Pinocchio 3.7 measured 14.4 µs (RNEA derivatives) and 23.9 µs (ABA derivatives) on Atlas
// on this machine class.
#include <benchmark/benchmark.h>

#include "robodyn_atlas.h"
#include "robodyn/dynamics/dynamics.h"

namespace robodyn::bench {
namespace {

struct DerivativesAtlas : RobodynAtlasPool {
  InverseDynamicsDerivatives<double> id{mechanism};
  ForwardDynamicsDerivatives<double> fd{mechanism};
};

DerivativesAtlas& atlas() {
  static DerivativesAtlas instance;
  return instance;
}

void BM_robodyn_rnea_derivatives(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    inverse_dynamics_derivatives(a.state, s.vdot, a.id);
    benchmark::DoNotOptimize(a.id.dtau_dq.data());
    benchmark::DoNotOptimize(a.id.dtau_dv.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_rnea_derivatives);

void BM_robodyn_aba_derivatives(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    forward_dynamics_derivatives(a.state, s.tau, a.fd);
    benchmark::DoNotOptimize(a.fd.dvdot_dq.data());
    benchmark::DoNotOptimize(a.fd.dvdot_dv.data());
    benchmark::DoNotOptimize(a.fd.dvdot_dtau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_aba_derivatives);

void BM_robodyn_autodiff_forward_dynamics_jacobian(benchmark::State& bm) {
  auto& a = atlas();
  static ForwardDynamicsJacobianAutodiff ad(a.mechanism);
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    forward_dynamics_jacobian_autodiff(a.state, s.tau, ad);
    benchmark::DoNotOptimize(ad.dvdot_dq.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_autodiff_forward_dynamics_jacobian);

}  // namespace
}  // namespace robodyn::bench
