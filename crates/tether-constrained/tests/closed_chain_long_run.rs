//! A long closed-chain run: the four-bar of `models/fourbar.urdf` driven at its crank by a
//! speed controller (`τ₁ = K (ω_ref − q̇₁)`, about one turn per second) for 100 s under
//! gravity, about a hundred crank turns through every configuration of the linkage, with
//! analytic iteration matrices (the controller provides its derivative). ODASSL
//! (outputs projected) and index 1 + coordinate projection after every step keep the closure
//! `‖Φ‖∞ ≤ 1e-12`: ODASSL measured at 2000 outputs, the projection at every accepted step (a
//! wrapper evaluates Φ after each projection).

#[path = "support/fourbar.rs"]
mod fourbar;

use std::sync::Arc;

use fourbar::{fourbar_loop, fourbar_model, odassl_run};

use nalgebra::DMatrix;
use tether_constrained::{
    ClosedChain, ClosedChainOptions, ConstrainedError, DescriptorOptions, DescriptorSystem,
    TorqueInput,
};
use tether_dae::mechanical::{
    consistent_initial_values, CoordinateProjection, Index1Ode, ProjectionOptions,
};
use tether_dae::{
    Bdf, BdfOptions, DaeError, MechanicalSystem, OdeIntegrator, SolverStats, StepProjection,
};

/// Crank speed reference (rad/s) and gain (N·m·s).
const OMEGA: f64 = 2.0 * std::f64::consts::PI;
const GAIN: f64 = 0.5;
const T_END: f64 = 100.0;
const TOL: f64 = 1e-8;
/// The closure tolerance the run must keep.
const CLOSURE: f64 = 1e-12;

/// The crank's speed controller, with its derivative (`∂τ₁/∂q̇₁ = −K`) so that the formulations
/// use the descriptor's analytic iteration matrices.
#[derive(Debug, Clone, Copy)]
struct Drive;

impl TorqueInput for Drive {
    fn torque(
        &mut self,
        _: f64,
        _: &[f64],
        v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        tau.fill(0.0);
        tau[0] = GAIN * (OMEGA - v[0]);
        Ok(())
    }
    fn has_derivatives(&self) -> bool {
        true
    }
    fn torque_jacobians(
        &mut self,
        _: f64,
        _: &[f64],
        _: &[f64],
        _: &mut DMatrix<f64>,
        dtau_dv: &mut DMatrix<f64>,
    ) -> Result<(), ConstrainedError> {
        dtau_dv[(0, 0)] = -GAIN;
        Ok(())
    }
}

/// Index-1 + projection's projection, with `‖Φ‖∞` recorded after every call.
struct Measured<S: MechanicalSystem> {
    inner: CoordinateProjection<S>,
    check: S,
    phi: Vec<f64>,
    worst: f64,
    calls: usize,
}

impl<S: MechanicalSystem> StepProjection for Measured<S> {
    fn project(&mut self, t: f64, y: &mut [f64], stats: &mut SolverStats) -> Result<(), DaeError> {
        self.inner.project(t, y, stats)?;
        let n = self.check.n();
        self.check
            .constraint(t, &y[..n], &mut self.phi)
            .map_err(|e| DaeError::Callback {
                callback: "constraint",
                t,
                source: e,
            })?;
        self.worst = self.phi.iter().fold(self.worst, |w, x| w.max(x.abs()));
        self.calls += 1;
        Ok(())
    }
}

#[test]
fn the_driven_fourbar_stays_closed_for_100_s() {
    let model = fourbar_model();
    let (chain, assembly) = ClosedChain::new(
        Arc::clone(&model),
        fourbar_loop(&model),
        &["crank_joint"],
        &["crank_joint"],
        &[0.0, 0.9, 1.9],
        DescriptorOptions::default(),
        ClosedChainOptions::default(),
    )
    .unwrap();
    let descriptor = chain.descriptor();
    let system = || -> DescriptorSystem<Drive> { descriptor.system(Drive) };
    let mut s0 = system();
    let start = consistent_initial_values(
        &mut s0,
        0.0,
        &assembly.q,
        &[0.0; 3],
        &ProjectionOptions::default(),
    )
    .unwrap();
    let (q0, v0) = (start.q, start.v);
    assert!(system().has_derivatives());
    let t_out: Vec<f64> = (1..=2000).map(|k| T_END * k as f64 / 2000.0).collect();

    let sol = odassl_run(system(), false, (&q0, &v0), &t_out, TOL);
    let mut check = system();
    let mut phi = [0.0; 2];
    let mut odassl_worst = 0.0f64;
    for state in sol.y.chunks(6) {
        check.constraint(0.0, &state[..3], &mut phi).unwrap();
        odassl_worst = odassl_worst.max(phi[0].abs().max(phi[1].abs()));
    }
    let (t_last, last) = sol.last().unwrap();
    let turns = last[0] / (2.0 * std::f64::consts::PI);
    println!(
        "odassl, {t_last} s: ‖Φ‖∞ ≤ {odassl_worst:e} at {} outputs, crank {turns:.1} turns, \
         speed {:.4} rad/s; steps {}, f evals {}, fd evals {}, jacobians {}",
        sol.len(),
        last[3],
        sol.stats.steps,
        sol.stats.f_evals,
        sol.stats.fd_evals,
        sol.stats.jac_evals
    );
    assert_eq!(sol.len(), t_out.len());
    assert!(odassl_worst <= CLOSURE, "odassl: ‖Φ‖∞ {odassl_worst:e}");
    // The drive works: close to a turn per second on average (gravity varies the speed).
    assert!(turns > 90.0 && turns < 101.0, "{turns} turns");

    let mut ode = Index1Ode::new(system());
    let mut projection = Measured {
        inner: CoordinateProjection::new(system(), ProjectionOptions::default()).unwrap(),
        check: system(),
        phi: vec![0.0; 2],
        worst: 0.0,
        calls: 0,
    };
    let y0: Vec<f64> = q0.iter().chain(&v0).copied().collect();
    let sol2 = Bdf::new(BdfOptions::with_tolerances(TOL, TOL))
        .unwrap()
        .solve_with_projection(&mut ode, 0.0, &y0, &t_out, &mut projection)
        .unwrap();
    let last2 = sol2.last().unwrap().1;
    println!(
        "index 1 + projection: ‖Φ‖∞ ≤ {:e} after {} projections (every accepted step); crank \
         {:.1} turns; steps {}, f evals {}; crank angle differs from ODASSL's by {:e} rad",
        projection.worst,
        projection.calls,
        last2[0] / (2.0 * std::f64::consts::PI),
        sol2.stats.steps,
        sol2.stats.f_evals,
        (last2[0] - last[0]).abs()
    );
    assert!(projection.calls >= sol2.stats.steps);
    assert!(
        projection.worst <= CLOSURE,
        "projection: ‖Φ‖∞ {:e}",
        projection.worst
    );
}
