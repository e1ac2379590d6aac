// Times Pinocchio's C++ algorithms the same way `cargo xtask bench rbd` times tether-rbd's, on the
// same URDF files and the same seeded states, so the two tables can be read side by side.
//
// Build and run with scripts/bench_pinocchio.sh (g++ -O3 -march=native -DNDEBUG against the headers
// and libraries of the PyPI `pin` package). Usage:
//   bench_pinocchio NAME MODEL_TXT FRAME [NAME MODEL_TXT FRAME ...]
// where MODEL_TXT is the Pinocchio model of the URDF saved by
// `pinocchio.buildModelFromUrdf(URDF).saveToText(MODEL_TXT)` (the shell script does this); prints
// one JSON object {"NAME": {"ALGORITHM": median_ns_per_call, ...}, ...} on stdout.
//
// Method (identical to xtask/src/bench_rbd.rs):
// - 64 states from splitmix64 seeded with 42, drawn in the order q, v, a, tau per state, nv
//   numbers each: angles pi*u (one per degree of freedom, see seeded_states), v = 2u, a = 5u,
//   tau = 10u with u uniform in [-1, 1);
// - the calls cycle through the states; warm-up of kWarmupSeconds; the batch length is the
//   smallest power of two whose batch takes at least kMinBatchSeconds; kBatches batches;
// - the result is the median over batches of (batch time / calls in the batch).
// Pinocchio is used header-only here, so every algorithm is instantiated and compiled with
// -march=native. The model comes in through Pinocchio's own text serialisation rather than from
// the wheel's precompiled URDF parser library: that library is built for generic x86-64, and
// passing its Model into an -march=native (AVX-512) translation unit crashed (mismatched Eigen
// alignment and layout).

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int kStates = 64;
constexpr std::uint64_t kSeed = 42;
constexpr double kWarmupSeconds = 0.2;
constexpr double kMinBatchSeconds = 2e-4;
constexpr int kBatches = 201;

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    state += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53 * 2.0 - 1.0; }
};

struct State {
  Eigen::VectorXd q, v, a, tau;
};

// Draws one angle (or length) per degree of freedom, as the Rust side does, then writes it in
// Pinocchio's layout: a revolute or prismatic joint takes it as q; a continuous joint
// (Pinocchio's unbounded revolute, nq = 2) takes (cos q, sin q); a free flyer (nq 7, nv 6) takes
// its six as the translation and the rotation vector t of its quaternion
// (sin(|t|/2) t/|t|, cos(|t|/2)), stored (x, y, z, qx, qy, qz, qw) as on the Rust side.
std::vector<State> seeded_states(const pinocchio::Model &model) {
  const double pi = 3.14159265358979323846;
  SplitMix64 rng{kSeed};
  std::vector<State> states(kStates);
  for (State &s : states) {
    s.q.resize(model.nq);
    s.v.resize(model.nv);
    s.a.resize(model.nv);
    s.tau.resize(model.nv);
    Eigen::VectorXd angles(model.nv);
    for (int i = 0; i < model.nv; ++i) angles[i] = pi * rng.uniform();
    for (int i = 0; i < model.nv; ++i) s.v[i] = 2.0 * rng.uniform();
    for (int i = 0; i < model.nv; ++i) s.a[i] = 5.0 * rng.uniform();
    for (int i = 0; i < model.nv; ++i) s.tau[i] = 10.0 * rng.uniform();
    for (std::size_t j = 1; j < model.joints.size(); ++j) {
      const auto &joint = model.joints[j];
      const int iq = joint.idx_q(), iv = joint.idx_v();
      if (joint.nv() == 6 && joint.nq() == 7) {
        for (int k = 0; k < 3; ++k) s.q[iq + k] = angles[iv + k];
        const double t0 = angles[iv + 3], t1 = angles[iv + 4], t2 = angles[iv + 5];
        const double n = std::sqrt(t0 * t0 + t1 * t1 + t2 * t2);
        const double sn = n > 0.0 ? std::sin(0.5 * n) / n : 0.5;
        s.q[iq + 3] = t0 * sn;
        s.q[iq + 4] = t1 * sn;
        s.q[iq + 5] = t2 * sn;
        s.q[iq + 6] = std::cos(0.5 * n);
      } else if (joint.nv() != 1) {
        std::fprintf(stderr, "joint %zu has nv %d: only 1-DOF joints and free flyers are supported\n",
                     j, joint.nv());
        std::exit(1);
      } else if (joint.nq() == 2) {
        s.q[iq] = std::cos(angles[iv]);
        s.q[iq + 1] = std::sin(angles[iv]);
      } else {
        s.q[iq] = angles[iv];
      }
    }
  }
  return states;
}

template <typename T> inline void keep(T const &value) {
  asm volatile("" : : "g"(&value) : "memory");
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Median ns per call of `call(state_index)` (a template, so the call is inlined as on the Rust side).
template <typename F> double median_ns(F &&call) {
  int k = 0;
  const Clock::time_point warm = Clock::now();
  while (seconds_since(warm) < kWarmupSeconds) {
    for (int i = 0; i < 64; ++i) call((k++) % kStates);
  }
  long batch = 1;
  for (;;) {
    const Clock::time_point t0 = Clock::now();
    for (long i = 0; i < batch; ++i) call((k++) % kStates);
    if (seconds_since(t0) >= kMinBatchSeconds) break;
    batch *= 2;
  }
  std::vector<double> per_call(kBatches);
  for (int b = 0; b < kBatches; ++b) {
    const Clock::time_point t0 = Clock::now();
    for (long i = 0; i < batch; ++i) call((k++) % kStates);
    per_call[b] = seconds_since(t0) * 1e9 / static_cast<double>(batch);
  }
  std::nth_element(per_call.begin(), per_call.begin() + kBatches / 2, per_call.end());
  return per_call[kBatches / 2];
}

void bench_model(const std::string &name, const std::string &model_txt,
                 const std::string &frame_name, bool first) {
  pinocchio::Model model;
  model.loadFromText(model_txt);
  pinocchio::Data data(model);
  if (!model.existFrame(frame_name)) {
    std::fprintf(stderr, "model %s has no frame %s\n", name.c_str(), frame_name.c_str());
    std::exit(1);
  }
  const pinocchio::FrameIndex frame = model.getFrameId(frame_name);
  const std::vector<State> states = seeded_states(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, model.nv);
  jac.setZero();
  const auto lwa = pinocchio::LOCAL_WORLD_ALIGNED;

  // Sanity output on stderr: tau at the first state, to check the states match the Rust side.
  const Eigen::VectorXd tau0 = pinocchio::rnea(model, data, states[0].q, states[0].v, states[0].a);
  std::fprintf(stderr, "%s: nq %d nv %d, rnea(state 0)[0] = %.12e, frame %s\n", name.c_str(),
              model.nq, model.nv, tau0(0), frame_name.c_str());

  std::printf("%s\"%s\": {", first ? "" : ", ", name.c_str());
  bool first_algorithm = true;
  auto run = [&](const char *algorithm, auto &&call) {
    const double ns = median_ns(call);
    std::printf("%s\"%s\": %.1f", first_algorithm ? "" : ", ", algorithm, ns);
    std::fflush(stdout);
    first_algorithm = false;
  };
  run("rnea",
      [&](int s) { keep(pinocchio::rnea(model, data, states[s].q, states[s].v, states[s].a)(0)); });
  run("crba",
      [&](int s) {
        keep(pinocchio::crba(model, data, states[s].q, pinocchio::Convention::WORLD)(0, 0));
      });
  run("crba_local",
      [&](int s) {
        keep(pinocchio::crba(model, data, states[s].q, pinocchio::Convention::LOCAL)(0, 0));
      });
  run("aba",
      [&](int s) {
        keep(pinocchio::aba(model, data, states[s].q, states[s].v, states[s].tau,
                            pinocchio::Convention::WORLD)(0));
      });
  run("aba_local",
      [&](int s) {
        keep(pinocchio::aba(model, data, states[s].q, states[s].v, states[s].tau,
                            pinocchio::Convention::LOCAL)(0));
      });
  run("nonlinear_effects",
      [&](int s) { keep(pinocchio::nonLinearEffects(model, data, states[s].q, states[s].v)(0)); });
  run("gravity",
      [&](int s) { keep(pinocchio::computeGeneralizedGravity(model, data, states[s].q)(0)); });
  run("forward_kinematics",
      [&](int s) {
        pinocchio::forwardKinematics(model, data, states[s].q, states[s].v, states[s].a);
        keep(data.oMi[model.njoints - 1].translation()(0));
      });
  run("frame_jacobian",
      [&](int s) {
        pinocchio::computeFrameJacobian(model, data, states[s].q, frame, lwa, jac);
        keep(jac(0, 0));
      });
  run("frame_classical_acceleration",
      [&](int s) {
        pinocchio::forwardKinematics(model, data, states[s].q, states[s].v, states[s].a);
        keep(pinocchio::getFrameClassicalAcceleration(model, data, frame, lwa).linear()(0));
      });
  run("coriolis_matrix",
      [&](int s) {
        keep(pinocchio::computeCoriolisMatrix(model, data, states[s].q, states[s].v)(0, 0));
      });
  run("joint_torque_regressor",
      [&](int s) {
        keep(pinocchio::computeJointTorqueRegressor(model, data, states[s].q, states[s].v,
                                                    states[s].a)(0, 0));
      });

  run("rnea_derivatives",
      [&](int s) {
        pinocchio::computeRNEADerivatives(model, data, states[s].q, states[s].v, states[s].a);
        keep(data.dtau_dq(0, 0));
        keep(data.dtau_dv(0, 0));
      });
  run("aba_derivatives",
      [&](int s) {
        pinocchio::computeABADerivatives(model, data, states[s].q, states[s].v, states[s].tau);
        keep(data.ddq_dq(0, 0));
        keep(data.ddq_dv(0, 0));
        keep(data.Minv(0, 0));
      });

  std::printf("}");
}

} // namespace

int main(int argc, char **argv) {
  if (argc < 4 || (argc - 1) % 3 != 0) {
    std::fprintf(stderr, "usage: %s NAME MODEL_TXT FRAME [NAME MODEL_TXT FRAME ...]\n", argv[0]);
    return 2;
  }
  std::printf("{");
  for (int i = 1; i + 2 < argc; i += 3) {
    bench_model(argv[i], argv[i + 1], argv[i + 2], i == 1);
  }
  std::printf("}\n");
  return 0;
}
