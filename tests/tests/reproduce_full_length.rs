//! The full-length reproductions, as `cargo xtask reproduce tahboub1991` and
//! `cargo xtask reproduce hassan` run them (the `xtask` library), checked against the figures
//! that `docs/reproductions/` reports for them.
//!
//! - Tahboub et al. 1991, the 10 s peg-in-hole task at Table 3's tolerances: the work counts of
//!   the descriptor model with ODASSL and GGL (analytic iteration matrices, and ODASSL with
//!   finite-difference ones) and of the reduced model with BDF (analytic Jacobian) are
//!   deterministic and asserted exactly; the constraint residual of ODASSL at its accepted steps is at most
//!   1e-12 (its `constraint_tol`), at the 0.01 s outputs too (output projection).
//! - Hassan, Wali & Abdalla, the 20 s run with the nominal controller model: the RMS motion and
//!   force errors are those of the report to 1e-3 relative (they are sums over 2000 samples of a
//!   solve at rtol 1e-10, so they move only in their last digits with the platform's libm).
//!
//! Each test takes a few seconds in the test profile.

use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

/// The Table 3 row of the peg task for `model`/`method` at the paper's tolerances.
fn peg_row<'a>(rows: &'a [serde_json::Value], model: &str, method: &str) -> &'a serde_json::Value {
    rows.iter()
        .find(|r| {
            r["task"] == "peg_in_hole"
                && r["model"] == model
                && r["method"] == method
                && r["paper_tolerance"].as_bool() == Some(true)
        })
        .unwrap_or_else(|| panic!("no peg_in_hole {model}/{method} row at Table 3's tolerances"))
}

#[test]
fn tahboub1991_full_peg_in_hole_counts_at_table3_tolerances() {
    use xtask::reproduce_tahboub1991::{reproduce, Options};
    let out = out_dir("reproduce_tahboub1991_full");
    let options = Options {
        out: out.clone(),
        quick: false,
        coriolis: true,
        runs: 1,
        sweep: vec![1e-6],
        command: "tests/tests/reproduce_full_length.rs".to_string(),
    };
    reproduce(&options).expect("reproduction runs");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("table3.json")).expect("table3.json"),
    )
    .expect("table3.json parses");
    let rows = json["rows"].as_array().expect("rows");

    // Analytic iteration matrices (the descriptor model's derivative hooks): ODASSL at most
    // 300 function calls, GGL at most 250; the finite-difference variants make the same steps
    // with the difference columns on top.
    let odassl = peg_row(rows, "descriptor", "odassl");
    println!("odassl: {odassl}");
    assert!(odassl["error"].is_null(), "{}", odassl["error"]);
    assert_eq!(num(odassl, "steps"), 64.0);
    assert_eq!(num(odassl, "f_evals"), 115.0);
    assert!(num(odassl, "f_evals") <= 300.0);
    assert_eq!(num(odassl, "fd_evals"), 0.0);
    assert_eq!(num(odassl, "jac_evals"), 16.0);
    let odassl_fd = peg_row(rows, "descriptor", "odassl_fd");
    println!("odassl_fd: {odassl_fd}");
    assert_eq!(num(odassl_fd, "steps"), 64.0);
    assert_eq!(num(odassl_fd, "f_evals"), 1075.0);
    assert_eq!(num(odassl_fd, "fd_evals"), 960.0);
    let ggl = peg_row(rows, "descriptor", "ggl");
    println!("ggl: {ggl}");
    assert!(ggl["error"].is_null(), "{}", ggl["error"]);
    assert_eq!(num(ggl, "steps"), 94.0);
    assert_eq!(num(ggl, "f_evals"), 124.0);
    assert!(num(ggl, "f_evals") <= 250.0);
    assert_eq!(num(ggl, "jac_evals"), 5.0);
    assert!(num(ggl, "max_constraint_residual_steps") <= 1e-7);
    assert!(num(odassl, "max_constraint_residual_steps") <= 1e-12);
    assert!(num(odassl, "max_constraint_residual") <= 1e-12);
    assert!(num(odassl, "max_velocity_residual") <= 1e-12);
    assert!(
        num(odassl, "max_err_q") < 1e-6,
        "{}",
        num(odassl, "max_err_q")
    );

    let bdf = peg_row(rows, "reduced", "bdf");
    println!("reduced bdf: {bdf}");
    assert!(bdf["error"].is_null(), "{}", bdf["error"]);
    // The analytic Jacobian of the reduced model (the feed-forward input is state-independent):
    // at most 100 calls.
    assert_eq!(num(bdf, "steps"), 73.0);
    assert_eq!(num(bdf, "f_evals"), 91.0);
    assert!(num(bdf, "f_evals") <= 100.0);
    assert_eq!(num(bdf, "fd_evals"), 0.0);
    assert_eq!(num(bdf, "jac_evals"), 4.0);
    let bdf_fd = peg_row(rows, "reduced", "bdf_fd");
    println!("reduced bdf_fd: {bdf_fd}");
    assert_eq!(num(bdf_fd, "steps"), 73.0);
    assert_eq!(num(bdf_fd, "f_evals"), 139.0);
    assert_eq!(num(bdf_fd, "fd_evals"), 48.0);
    // Same accuracy with the analytic Jacobian.
    assert!(num(bdf, "max_err_q") <= 1.1 * num(bdf_fd, "max_err_q"));
    // The reduced model does not see the constraints: its drift is the integration error.
    let drift = num(bdf, "max_constraint_residual");
    assert!((3.0e-7..4.5e-7).contains(&drift), "drift {drift:e}");
}

#[test]
fn hassan_full_twenty_seconds_nominal_rms_errors() {
    use xtask::reproduce_hassan::{reproduce, Options};
    let options = Options {
        out: out_dir("reproduce_hassan_full"),
        command: "tests/tests/reproduce_full_length.rs".to_string(),
        ..Default::default()
    };
    assert_eq!(options.duration, 20.0);
    let o = reproduce(&options).expect("reproduction runs");
    println!(
        "nominal RMS motion {:.6e} rad, force {:.6e} N/m",
        o.nominal.rms_motion, o.nominal.rms_force
    );
    // docs/reproductions/hassan.md: 5.640e-2 rad and 1.192 N/m.
    let close = |x: f64, reference: f64| ((x - reference) / reference).abs() < 1e-3;
    assert!(
        close(o.nominal.rms_motion, 5.640e-2),
        "{}",
        o.nominal.rms_motion
    );
    assert!(close(o.nominal.rms_force, 1.192), "{}", o.nominal.rms_force);
    assert!(o.exact.rms_motion < 1e-8 && o.exact.rms_force < 1e-8);
    // Identification from noisy measurements (docs/reproductions/hassan.md): least squares
    // within 1.3 % (measured), ANFIS a and c within 1.1 %, b 12.5 % off; the ANFIS-corrected run
    // cuts the nominal errors to 2.5 % (motion) and 3.7 % (force).
    let rel = |x: f64, t: f64| ((x - t) / t).abs();
    let (ls, an, t) = (o.identified_noisy, o.anfis.identified, o.truth);
    println!("noisy: least squares {ls:?}, ANFIS {an:?}");
    assert!(rel(ls.a, t.a) < 0.02 && rel(ls.b, t.b) < 0.02 && rel(ls.c, t.c) < 0.02);
    assert!(
        rel(an.a, t.a) < 0.02 && rel(an.c, t.c) < 0.02 && rel(an.b, t.b) < 0.2,
        "{an:?}"
    );
    let anfis = o.anfis_run.as_ref().expect("ANFIS parameters are physical");
    println!(
        "ANFIS run: RMS motion {:.3e}, force {:.3e}",
        anfis.rms_motion, anfis.rms_force
    );
    assert!(anfis.rms_motion < 0.05 * o.nominal.rms_motion);
    assert!(anfis.rms_force < 0.05 * o.nominal.rms_force);
    assert!(o.identified_noisy_run.rms_motion < anfis.rms_motion);
}
