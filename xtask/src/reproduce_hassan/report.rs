//! `report.md` of the reproduction: the runs, the identified parameters and how the errors
//! compare with the independent figures of docs/theory/hassan.md and with the paper's.

use std::fmt::Write as _;

use crate::scenarios::hassan::{ArmParameters, RADIUS};

use super::{Options, Outcome, RunMetrics};

/// docs/theory/hassan.md: RMS motion error of an independent simulation with nominal parameters
/// (rad).
pub const SPEC_RMS_MOTION: f64 = 0.056;
/// docs/theory/hassan.md: RMS force error of that simulation (λ units, N/m).
pub const SPEC_RMS_FORCE: f64 = 1.2;

fn params(p: &ArmParameters) -> String {
    format!("a = {:.6}, b = {:.6}, c = {:.6}", p.a, p.b, p.c)
}

fn row(s: &mut String, name: &str, m: &RunMetrics, work: (usize, usize)) {
    let _ = writeln!(
        s,
        "| {name} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.1e} | {} / {} |",
        m.rms_motion,
        m.max_motion,
        m.rms_force,
        2.0 * RADIUS * m.rms_force,
        m.max_force,
        m.max_constraint,
        work.0,
        work.1
    );
}

/// The report.
pub fn markdown(options: &Options, o: &Outcome) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Hassan, Wali & Abdalla: hybrid motion/force control of a constrained two-link arm\n"
    );
    let _ = writeln!(
        s,
        "Command: `{}`; {} s, log at {} Hz, controller {:?}.\n",
        options.command, options.duration, options.log_rate_hz, options.sampling
    );
    let _ = writeln!(s, "Values (docs/theory/hassan.md): ℓ₁ = 1, ℓ₂ = 0.8 m, r = 0.6 m, θ₂₀ = arccos(−0.8) = 2.49809 rad, K_P = K_D = 10, K_I = 2, K_λ = 0.2, θ₁d = 0.9 cos(1.26 t) − 1 rad, λ_d = 20 N/m (normal force 2 r λ_d = 24 N). The plant carries a 0.5 kg tool at the tip. Plant: rigid-contact descriptor model, index 1 + projection, Dormand–Prince 5(4) at rtol 1e-10; the K_λ(λ_d − λ) term uses λ at the same instant (solved with the constrained dynamics).\n");
    let _ = writeln!(s, "## Parameters\n");
    let _ = writeln!(s, "- true (tool included): {}", params(&o.truth));
    let _ = writeln!(
        s,
        "- nominal (controller, paper): {}",
        params(&ArmParameters::NOMINAL)
    );
    let _ = writeln!(s, "- identified, least squares on the closed-form regressor from the nominal run (θ̈ by central differences of the logged velocities): {}", params(&o.identified));
    let _ = writeln!(
        s,
        "- identified with the plant's exact accelerations instead: {}\n",
        params(&o.identified_exact_acceleration)
    );
    let _ = writeln!(s, "Regressor check at logged states: |Y·[a, b, c] − RNEA| ≤ {:.1e} N·m; |Y − Y_rbd·D| ≤ {:.1e} (tether_rbd::joint_torque_regressor on planar2).\n", o.regressor_check.0, o.regressor_check.1);
    let _ = writeln!(s, "## Tracking errors\n");
    let _ = writeln!(s, "| controller model | RMS e (rad) | max abs e (rad) | RMS e_λ (N/m) | RMS normal force error (N) | max abs e_λ (N/m) | max abs Φ (m²) | steps / f evals |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    row(&mut s, "nominal", &o.nominal, o.work[0]);
    row(&mut s, "true", &o.exact, o.work[1]);
    row(&mut s, "identified", &o.identified_run, o.work[2]);
    let _ = writeln!(s, "\n## Comparison\n");
    let dm = (o.nominal.rms_motion / SPEC_RMS_MOTION - 1.0) * 100.0;
    let df = (o.nominal.rms_force / SPEC_RMS_FORCE - 1.0) * 100.0;
    let _ = writeln!(s, "- The independent simulation of docs/theory/hassan.md with the nominal parameters: RMS motion error ≈ {SPEC_RMS_MOTION} rad and RMS force error ≈ {SPEC_RMS_FORCE} (λ units). Here: {:.4} rad ({dm:+.1} %) and {:.3} N/m ({df:+.1} %), i.e. {:.3} N of normal force.", o.nominal.rms_motion, o.nominal.rms_force, 2.0 * RADIUS * o.nominal.rms_force);
    let _ = writeln!(s, "- With the true parameters both errors vanish, as the error equations H2.41–H2.42 predict from a start on the desired motion: {:.1e} rad and {:.1e} N/m (integration tolerance level).", o.exact.rms_motion, o.exact.rms_force);
    let _ = writeln!(s, "- With the identified parameters: {:.1e} rad and {:.1e} N/m; the residual comes from the central-difference accelerations of the identification data.", o.identified_run.rms_motion, o.identified_run.rms_force);
    let _ = writeln!(s, "- The paper's figures 1–2 plot the motion and force errors with and without identification and its figures 3–4 the motion before and after; here figs. 1–2 are the errors of the nominal run, figs. 3–4 those of the identified run, tracking_nominal.svg the motion of the nominal run and errors_compared.svg all three runs; the identification from noisy measurements (below) has its own fig1_2_errors_identification.svg and fig3_4_theta_identification.svg with least squares and ANFIS overlaid; as docs/theory/hassan.md records, the paper's axes do not match a simulation of the stated law and values, so they are not a numeric target.");
    anfis_section(&mut s, o);
    let _ = writeln!(s, "\n## Files\n\n`nominal.csv`, `true.csv`, `identified.csv`, `identified_least_squares_noisy.csv`, `identified_anfis.csv` (when the ANFIS parameters are physical; all logged signals); figures `fig1_motion_error_nominal.svg`, `fig2_force_error_nominal.svg`, `fig3_motion_error_identified.svg`, `fig4_force_error_identified.svg`, `errors_compared.svg`, `tracking_nominal.svg`, `fig1_2_errors_identification.svg`, `fig3_4_theta_identification.svg`; `summary.json`.");
    s
}

/// Least squares and ANFIS from noisy measurements, side by side.
fn anfis_section(s: &mut String, o: &Outcome) {
    use super::anfis::{FACTORS, NOISE};
    let _ = writeln!(
        s,
        "\n## Identification from noisy measurements: least squares and ANFIS\n"
    );
    let _ = writeln!(s, "Measurements of the nominal run with Gaussian noise (seeded): σ_q = {:.0e} rad, σ_q̇ = {:.0e} rad/s, σ_τ = {} N·m, σ_λ = {} N/m; the motion and force errors recomputed from the noisy θ₁, θ̇₁, λ.\n", NOISE.q, NOISE.v, NOISE.tau, NOISE.lambda);
    let _ = writeln!(
        s,
        "- Least squares (θ̈ by central differences of the noisy velocities): {}.",
        params(&o.identified_noisy)
    );
    let a = &o.anfis;
    let _ = writeln!(s, "- ANFIS (Jang 1993; three networks of 2 inputs, 3 Gaussian functions each, 9 rules, 100 epochs of the hybrid rule): inputs the motion error equation `ë + K_D ė + K_P e` and the force error equation `(1 + K_λ) e_λ + K_I ∫e_λ` (zero with exact parameters, H2.41–H2.42) projected over the run on the constant (networks â, ĉ: gravity terms) or on θ̈₁d (network b̂: b multiplies θ̈₁ only); trained on {} closed-loop runs of plants with a, b, c at the nominal values times every combination of {:?}, same duration and noise. Training RMS a {:.3e}, b {:.3e}, c {:.3e}. Identified: {}.", a.training_runs, FACTORS, a.training_rms[0], a.training_rms[1], a.training_rms[2], params(&a.identified));
    for (p, name) in ["â", "b̂", "ĉ"].iter().enumerate() {
        let r = a.feature_range[p];
        let _ = writeln!(s, "  - network {name}: training features {:.3e}…{:.3e} and {:.3e}…{:.3e}; the measured run's {:.4e}, {:.4e}.", r[0].0, r[0].1, r[1].0, r[1].1, a.features[p][0], a.features[p][1]);
    }
    let rel = |p: &ArmParameters| {
        let (t, e) = (o.truth.to_array(), p.to_array());
        (0..3)
            .map(|i| ((e[i] - t[i]) / t[i]).abs())
            .fold(0.0f64, f64::max)
    };
    let _ = writeln!(
        s,
        "- Largest relative parameter error: least squares {:.2e}, ANFIS {:.2e}.\n",
        rel(&o.identified_noisy),
        rel(&a.identified)
    );
    let _ = writeln!(s, "| controller model | RMS e (rad) | RMS e_λ (N/m) |");
    let _ = writeln!(s, "|---|---|---|");
    let _ = writeln!(
        s,
        "| nominal | {:.3e} | {:.3e} |",
        o.nominal.rms_motion, o.nominal.rms_force
    );
    let _ = writeln!(
        s,
        "| least squares, noisy | {:.3e} | {:.3e} |",
        o.identified_noisy_run.rms_motion, o.identified_noisy_run.rms_force
    );
    match &o.anfis_run {
        Ok(m) => {
            let _ = writeln!(
                s,
                "| ANFIS, noisy | {:.3e} | {:.3e} |",
                m.rms_motion, m.rms_force
            );
        }
        Err(e) => {
            let _ = writeln!(s, "| ANFIS, noisy | no run: {e} | |");
        }
    }
    let _ = writeln!(s, "\nEach network maps two projections to its parameter over the training set; the table shows what that gives at the measured run. Least squares uses the regressor of the dynamics, which ANFIS does not know.");
}
