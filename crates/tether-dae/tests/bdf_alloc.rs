//! Zero allocation per step: with the solver's workspace set up by a first solve, the number of
//! heap allocations of a solve does not depend on the number of steps (a counting global
//! allocator; it counts per thread, so allocations of the test harness's own threads never
//! enter the count).

use faer::MatMut;
use tether_dae::{
    Bdf, BdfDae, BdfOptions, EvalResult, ImplicitDae, NoProjection, Odassl, OdasslOptions,
    OdeSystem, OverdeterminedDae,
};

#[path = "support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations;

/// Van der Pol, μ = 10 (moderately stiff), finite-difference Jacobian.
struct VanDerPol;

impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        dy[0] = y[1];
        dy[1] = 10.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
        Ok(())
    }
}

impl ImplicitDae for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn residual(&mut self, t: f64, y: &[f64], yp: &[f64], res: &mut [f64]) -> EvalResult {
        self.rhs(t, y, res)?;
        res[0] = yp[0] - res[0];
        res[1] = yp[1] - res[1];
        Ok(())
    }
}

/// Harmonic oscillator with its energy as a constraint (ODASSL).
struct Oscillator;

impl OverdeterminedDae for Oscillator {
    fn dim(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn residual(&mut self, _t: f64, y: &[f64], yp: &[f64], res: &mut [f64]) -> EvalResult {
        res[0] = yp[0] - y[1];
        res[1] = yp[1] + y[0];
        Ok(())
    }
    fn constraints(&mut self, _t: f64, y: &[f64], c: &mut [f64]) -> EvalResult {
        c[0] = y[0] * y[0] + y[1] * y[1] - 1.0;
        Ok(())
    }
    fn has_constraint_jacobian(&self) -> bool {
        true
    }
    fn constraint_jacobian(&mut self, _t: f64, y: &[f64], mut jac: MatMut<'_, f64>) -> EvalResult {
        jac[(0, 0)] = 2.0 * y[0];
        jac[(0, 1)] = 2.0 * y[1];
        Ok(())
    }
}

fn count<F: FnMut() -> usize>(mut f: F) -> (usize, usize) {
    let before = allocations();
    let steps = f();
    (allocations() - before, steps)
}

#[test]
fn allocations_do_not_grow_with_the_number_of_steps() {
    let options = BdfOptions {
        rtol: 1e-6,
        atol: 1e-8,
        ..Default::default()
    };
    let y0 = [2.0, 0.0];
    let mut ode = Bdf::new(options.clone()).unwrap();
    let mut run_ode = |t_end: f64| {
        let t_out = [0.5 * t_end, t_end];
        ode.solve(&mut VanDerPol, 0.0, &y0, &t_out, &mut NoProjection)
            .unwrap()
            .stats
            .steps
    };
    run_ode(1.0);
    let (short, short_steps) = count(|| run_ode(2.0));
    let (long, long_steps) = count(|| run_ode(40.0));
    println!("Bdf: {short} allocations for {short_steps} steps, {long} for {long_steps}");
    assert!(long_steps > 5 * short_steps);
    assert_eq!(short, long);

    let mut dae = BdfDae::new(options.clone()).unwrap();
    let yp0 = [0.0, -2.0];
    let mut run_dae = |t_end: f64| {
        let t_out = [0.5 * t_end, t_end];
        dae.solve(&mut VanDerPol, 0.0, &y0, &yp0, &t_out, &mut NoProjection)
            .unwrap()
            .stats
            .steps
    };
    run_dae(1.0);
    let (short, short_steps) = count(|| run_dae(2.0));
    let (long, long_steps) = count(|| run_dae(40.0));
    println!("BdfDae: {short} allocations for {short_steps} steps, {long} for {long_steps}");
    assert!(long_steps > 5 * short_steps);
    assert_eq!(short, long);

    let mut odassl = Odassl::new(OdasslOptions {
        bdf: options,
        ..Default::default()
    })
    .unwrap();
    let mut run_odassl = |t_end: f64| {
        let t_out = [0.5 * t_end, t_end];
        odassl
            .solve(
                &mut Oscillator,
                0.0,
                &[1.0, 0.0],
                &[0.0, -1.0],
                &t_out,
                &mut NoProjection,
            )
            .unwrap()
            .stats
            .steps
    };
    run_odassl(1.0);
    let (short, short_steps) = count(|| run_odassl(2.0));
    let (long, long_steps) = count(|| run_odassl(100.0));
    println!("Odassl: {short} allocations for {short_steps} steps, {long} for {long_steps}");
    assert!(long_steps > 5 * short_steps);
    assert_eq!(short, long);
}
