//! `report.md` of the reproduction: how every figure was obtained (command, commit, build,
//! integrator tolerance, counts beside times), the settings, the trajectories, the estimates
//! and their validation, and the timed regression.

use std::fmt::Write as _;

use tether_control::SimulationOptions;

use super::experiment::{Experiment, Run, ESTIMATORS, SEEDS};
use super::Options;

fn vector(x: &[f64], digits: usize) -> String {
    let v: Vec<String> = x.iter().map(|v| format!("{v:.digits$}")).collect();
    format!("[{}]", v.join(", "))
}

fn plain(x: &[f64]) -> String {
    let v: Vec<String> = x.iter().map(|v| format!("{v}")).collect();
    format!("[{}]", v.join(", "))
}

fn sci(x: &[f64]) -> String {
    let v: Vec<String> = x.iter().map(|v| format!("{v:.2e}")).collect();
    format!("[{}]", v.join(", "))
}

fn run_row(s: &mut String, name: &str, r: &Run) {
    let x = &r.excitation;
    let _ = writeln!(
        s,
        "| {name} | {:.1} → {:.1} | {} / {} | {:.2} | {:.2} | {} | {} | {} |",
        x.initial_condition_number,
        x.condition_number,
        x.evaluations,
        x.accepted,
        r.optimisation_s,
        r.simulation_s,
        r.log.len(),
        sci(&r.tracking_rms),
        sci(&r.max_torque),
    );
}

/// The markdown report.
pub fn markdown(options: &Options, e: &Experiment) -> String {
    let st = &e.settings;
    let sim = SimulationOptions::default();
    let mut s = String::new();
    let _ = writeln!(s, "# Dynamic identification of the PUMA 560\n");
    let _ = writeln!(
        s,
        "Command: `{}`{}. Commit: {}. Built with{} debug assertions. Every number below comes from this run (docs/reproductions/identification.md explains each).\n",
        options.command,
        if options.quick { " (quick: fewer optimiser iterations and timing repeats)" } else { "" },
        crate::commit_description(),
        if cfg!(debug_assertions) { "" } else { "out" },
    );

    let _ = writeln!(s, "## Set-up\n");
    let _ = writeln!(s, "- Plant: `models/puma560.urdf` (`CompliantPlant`, frame `tool`, surface 10 m below the base: never touched) with joint friction τ_f = f_v q̇ + f_c sat(q̇ / v_s), f_v = {} N·m·s/rad (`with_joint_friction`), f_c = {} N·m, v_s = {} rad/s (`with_coulomb_band`: a sign outside |q̇| < v_s, linear inside, so that sticking phases integrate); our choice, scaled to the link inertias of the URDF, which has no rotor inertia.", plain(&st.viscous), plain(&st.coulomb), st.coulomb_band);
    let _ = writeln!(s, "- Controller: `JointComputedTorque` on the rigid-body model (no friction), K_P = {} s⁻², K_D = {} s⁻¹, {} Hz zero-order hold; start on the reference. Integrator: Dormand–Prince 5(4), rtol {:.0e}, atol {:.0e}, restarted at every sample.", vector(&st.kp, 0), vector(&st.kd, 0), st.rate_hz, sim.integrator.rtol, sim.integrator.atol);
    let _ = writeln!(s, "- Trajectories: Fourier series of {} harmonics of {} Hz (one period, {} s), optimised for the condition number of the base regressor at {} samples per period ((1+1)-ES, seeds {} and {}) within {} % of the limits: URDF position limits {} rad inside, |q̇| ≤ {} rad/s, rigid-body |τ| ≤ {} N·m; the full limits checked on a 10× finer grid.", st.harmonics, st.base_hz, 1.0 / st.base_hz, st.excitation_samples, SEEDS[0], SEEDS[1], st.limit_fraction * 100.0, st.position_margin, st.velocity_limit, vector(&st.torque_limits, 1));
    let _ = writeln!(s, "- Measurement: the applied torques plus Gaussian noise σ = {} N·m (seeds {} and {}), encoder {} bits per revolution ({:.3e} rad), second-order Butterworth at {} Hz forward and backward on positions and torques, central differences; {} samples left out at each end.", vector(&st.noise_sigma, 2), SEEDS[2], SEEDS[3], st.encoder_bits, st.encoder_resolution(), st.cutoff_hz, st.margin_samples);
    let _ = writeln!(s, "- Base parameters: {} (Gram–Schmidt in the Gautier–Khalil order, 400 random states, seed 1; {} standard parameters: 10 per body and f_v, f_c per joint). Samples stacked: {} (identification), {} (validation), 6 rows each.", e.base.count(), e.base.standard().len(), e.samples.0, e.samples.1);
    let _ = writeln!(s, "- Prior of the consistent estimator: the true standard parameters with each body's ten parameters scaled by one factor and each joint's two friction coefficients by another, drawn uniformly in 1 ± {} (seed {}): bodies {}, joints {}. λ = {:.0e}, ε = {:.0e} kg·m², weights 1/σ̂ of WLS, at most {} Levenberg–Marquardt iterations.\n", st.prior_spread, SEEDS[4], vector(&e.prior_factors[..6], 3), vector(&e.prior_factors[6..], 3), st.regularization, st.consistency_margin, st.consistent_iterations);

    let _ = writeln!(s, "## Trajectories and closed loop\n");
    let _ = writeln!(s, "| run | condition number (start → optimised) | evaluations / accepted | optimisation (s) | simulation (s) | logged samples | RMS tracking error (rad) | max applied |τ| (N·m) |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    run_row(&mut s, "identification", &e.identification);
    run_row(&mut s, "validation", &e.validation);
    let _ = writeln!(s, "\nThe applied torques include friction; the torque limits bound the rigid-body torques of the reference (the URDF has none, the plant saturates nothing).\n");

    let _ = writeln!(s, "## Estimates\n");
    let _ = writeln!(s, "Condition number of the stacked measured base regressor (identification, unweighted): {:.1}. σ̂ of WLS (residuals of the filtered torques): {} N·m against the raw σ {} N·m.\n", e.condition_number, sci(&e.wls_sigma), vector(&st.noise_sigma, 2));
    let _ = writeln!(s, "| estimator | validation torque RMS per joint (N·m) | RMS / σ (max) | ‖β̂ − β‖ / ‖β‖ | mean ((β̂ − β)/std)² | physically consistent | smallest pseudo-inertia eigenvalue per body |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for (name, r) in ESTIMATORS.iter().zip(&e.estimators) {
        let ratio = r
            .validation_rms
            .iter()
            .zip(&st.noise_sigma)
            .map(|(a, b)| a / b)
            .fold(0.0f64, f64::max);
        let rel = (&r.estimated - &e.true_base).norm() / e.true_base.norm();
        let n = e.true_base.len() as f64;
        let z2 = (0..e.true_base.len())
            .map(|i| ((r.estimated[i] - e.true_base[i]) / r.std[i]).powi(2))
            .sum::<f64>()
            / n;
        let _ = writeln!(
            s,
            "| {name} | {} | {:.3} | {:.3e} | {:.2} | {} | {} |",
            vector(&r.validation_rms, 4),
            ratio,
            rel,
            z2,
            r.physically_consistent(),
            sci(&r.body_margins)
        );
    }
    let _ = writeln!(s, "\nOLS and WLS are lifted to the standard parameters nearest the prior, π = π_prior + S⁺(β̂ − S π_prior) (S the standard-to-base map), and their pseudo-inertias are checked there. The consistent estimator's std is the WLS std (not computed for it); its {} iterations took {:.3} s.\n", e.consistent_iterations, e.consistent_s);
    let bad: Vec<String> = e
        .true_margins
        .iter()
        .enumerate()
        .filter(|(_, &m)| m <= 0.0)
        .map(|(b, _)| format!("link{}", b + 1))
        .collect();
    let _ = writeln!(
        s,
        "The true standard parameters' smallest pseudo-inertia eigenvalues per body: {}.{}\n",
        sci(&e.true_margins),
        if bad.is_empty() {
            " Every body of the plant is physically consistent.".to_string()
        } else {
            format!(" Not physically consistent: {} (the URDF's comments: link 1 has zero mass and a single moment; link 3 carries the published tensor, split over `link3` and its fixed rotor, which violates the triangle inequality). The consistent estimator cannot reach the true standard parameters of these bodies; the prior, scaled from them, is moved to the nearest consistent one.", bad.join(", "))
        }
    );
    let _ = writeln!(s, "The std are those of the least-squares formulas for white noise. The residuals here are the filtered noise (20 Hz of the 500 Hz band: strongly correlated from sample to sample) plus what the model does not have (the friction band, the ZOH staircase, sign q̇ of the filtered velocity near reversals), so the std understate the scatter: mean ((β̂ − β)/std)² above 1 measures by how much (its square root is the factor).\n");
    let t = &e.timing;
    let _ = writeln!(s, "## Speed\n");
    let _ = writeln!(s, "Building the stacked base regressor of {} samples ({} rows × {} columns: standard regressor, column selection, push) and solving WLS with σ given (`RegressionData::weighted`: the normal equations by one matrix product and Cholesky, as the condition number is far below 1e6; the standard deviations): median of {} repeats in this process, **{:.1} ms** (build {:.1} ms, solve {:.1} ms; goal under 50 ms). WLS with σ estimated (OLS, three reweighting passes, final solve): {:.1} ms. The samples are the measured identification samples, cycled.\n", t.samples, 6 * t.samples, e.base.count(), t.repeats, t.total_ms, t.build_ms, t.solve_ms, t.solve_estimated_sigma_ms);

    let _ = writeln!(s, "## Files\n");
    let _ = writeln!(s, "- `validation_torques.svg`, `validation_torques.csv`: measured and predicted torques on the validation trajectory (every 10th sample).");
    let _ = writeln!(s, "- `estimates_ols.svg`, `estimates_wls.svg`, `estimates_physically_consistent.svg`: estimate − true per base parameter with the ±2 std band, and normalised.");
    let _ = writeln!(
        s,
        "- `estimates.csv`: the base parameters written out, true values, estimates and std."
    );
    let _ = writeln!(
        s,
        "- `trajectories.csv`: the Fourier coefficients of both trajectories."
    );
    let _ = writeln!(s, "- `summary.json`.\n");

    let _ = writeln!(s, "## Base parameters\n");
    let _ = writeln!(
        s,
        "| # | base parameter | true | OLS ± std | WLS ± std | consistent |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for i in 0..e.true_base.len() {
        let [o, w, c] = &e.estimators;
        let _ = writeln!(
            s,
            "| {i} | `{}` | {:.4e} | {:.4e} ± {:.1e} | {:.4e} ± {:.1e} | {:.4e} |",
            e.descriptions[i],
            e.true_base[i],
            o.estimated[i],
            o.std[i],
            w.estimated[i],
            w.std[i],
            c.estimated[i]
        );
    }
    s
}
