//! A reduced-length `cargo xtask reproduce tahboub1991` (docs/reproductions/tahboub1991.md): the
//! first second of each task, one timed solve per row, a one-point tolerance sweep. The
//! reproduction logic is the `xtask` library (`xtask/src/lib.rs`), so this runs exactly what the
//! xtask runs.
//!
//! Checks: the torques of the reduced, descriptor and partitioned models agree to 1e-10 N·m;
//! the constraint residuals obey the bounds of each formulation; `table3.json` parses with the
//! documented keys; the CSV files have the documented header and one row per 0.01 s; the SVG figures
//! and `report.md` are written.

use std::path::{Path, PathBuf};

use xtask::reproduce_tahboub1991::{reproduce, Options};

const ROW_KEYS: [&str; 19] = [
    "task",
    "model",
    "method",
    "rtol",
    "atol",
    "wall_s",
    "steps",
    "rejected_steps",
    "f_evals",
    "jac_evals",
    "analytic_jacobian_evals",
    "fd_evals",
    "factorizations",
    "max_constraint_residual",
    "max_err_vt",
    "max_err_wt",
    "max_err_fn",
    "max_constraint_residual_steps",
    "max_err_q",
];

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("reading {name}: {e}"))
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

/// Rows of a CSV file with `cols` numeric columns each; panics on a malformed line.
fn csv_rows(text: &str, header: &str, cols: usize) -> usize {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(header));
    let mut n = 0;
    for line in lines {
        let fields: Vec<f64> = line
            .split(',')
            .map(|f| {
                f.parse()
                    .unwrap_or_else(|_| panic!("bad field `{f}` in `{line}`"))
            })
            .collect();
        assert_eq!(fields.len(), cols, "`{line}`");
        assert!(fields.iter().all(|x| x.is_finite()), "`{line}`");
        n += 1;
    }
    n
}

#[test]
fn tahboub1991_reduced_length_reproduction() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reproduce_tahboub1991");
    let _ = std::fs::remove_dir_all(&out);
    let options = Options {
        out: out.clone(),
        quick: true,
        coriolis: true,
        runs: 1,
        sweep: vec![1e-5],
        command: "tests/tests/reproduce_tahboub1991.rs".to_string(),
    };
    let outcome = reproduce(&options).expect("reproduction runs");

    // Torques across models.
    let json: serde_json::Value =
        serde_json::from_str(&read(&out, "table3.json")).expect("table3.json parses");
    for task in ["peg_in_hole", "machining"] {
        let dtau = num(&json["torque_agreement"], task);
        println!("{task}: max |Δτ| = {dtau:e} N·m");
        assert!(dtau <= 1e-10, "{task}: torques disagree by {dtau:e} N·m");
    }
    let by_model = json["torque_by_model"].as_array().expect("torque_by_model");
    assert_eq!(by_model.len(), 2);
    for p in by_model {
        // Every model was computed: descriptor and McClamroch partition against the reduced one.
        assert!(
            num(p, "descriptor") <= 1e-10 && num(p, "partition") <= 1e-10,
            "{p}"
        );
    }
    assert!((num(&json, "insertion_depth_m") - 0.2).abs() < 1e-12);

    // Rows: every task × method at Table 3's tolerances and at rtol 1e-5, and the four
    // finite-difference variants at Table 3's tolerances; none missing.
    let rows = json["rows"].as_array().expect("rows is an array");
    assert_eq!(rows.len(), 2 * (6 * 2 + 4));
    assert_eq!(rows.len(), outcome.table.rows.len());
    for r in rows {
        for key in ROW_KEYS {
            assert!(r.get(key).is_some(), "row lacks `{key}`: {r}");
        }
        let label = format!(
            "{} {}/{} rtol {}",
            r["task"], r["model"], r["method"], r["rtol"]
        );
        assert!(r["error"].is_null(), "{label} failed: {}", r["error"]);
        assert!(num(r, "f_evals") > 0.0 && num(r, "steps") > 0.0, "{label}");
        let phi = num(r, "max_constraint_residual");
        let phi_steps = num(r, "max_constraint_residual_steps");
        let paper = r["paper_tolerance"].as_bool() == Some(true);
        println!(
            "{label}: ‖Φ‖ samples {phi:e}, steps {phi_steps:e}, err q {:e}, err f_n {:e}",
            num(r, "max_err_q"),
            num(r, "max_err_fn")
        );
        let method = r["method"].as_str().unwrap();
        // The descriptor model has derivative hooks and the reduced model a Jacobian: the
        // matrices are analytic (no difference columns), unless the `_fd` variants hide them.
        match method {
            "odassl" | "ggl" | "baumgarte" | "bdf" => assert!(
                num(r, "fd_evals") == 0.0 && num(r, "analytic_jacobian_evals") > 0.0,
                "{label}: {r}"
            ),
            "odassl_fd" | "ggl_fd" | "baumgarte_fd" | "bdf_fd" => assert!(
                num(r, "fd_evals") > 0.0 && num(r, "analytic_jacobian_evals") == 0.0,
                "{label}: {r}"
            ),
            _ => {}
        }
        match method {
            // ODASSL puts every accepted step on Φ = 0 (constraint_tol 1e-12), and its
            // projected outputs too (`OdasslOptions::project_output`).
            "odassl" | "odassl_fd" => assert!(
                phi_steps <= 1e-12 && phi <= 1e-12 && num(r, "max_velocity_residual") <= 1e-12,
                "{label}: steps {phi_steps:e}, samples {phi:e}"
            ),
            // GGL imposes Φ = 0 in every corrector: below the absolute tolerance on q.
            "ggl" | "ggl_fd" => assert!(phi_steps <= num(r, "atol"), "{label}: {phi_steps:e}"),
            // Baumgarte and the reduced model only damp / do not see the drift.
            _ if paper => assert!(phi <= 1e-6, "{label}: {phi:e}"),
            _ => assert!(phi <= 1e-4, "{label}: {phi:e}"),
        }
        // Table 3's descriptor rows: rtol 1e-8, on q 1e-10 (`rtol_q`), only there.
        let descriptor = r["model"].as_str() == Some("descriptor");
        if paper && descriptor {
            assert_eq!(num(r, "rtol_q"), 1e-10, "{label}");
        } else {
            assert!(r.get("rtol_q").is_none(), "{label}");
        }
        if paper {
            // Open loop at Table 3's tolerances follows the desired motion over 1 s.
            assert!(num(r, "max_err_q") < 1e-4, "{label}");
        }
    }

    // CSV: the documented header, one row per 0.01 s on [0, 1 s].
    let header = "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,\
                  tau1,tau2,tau3,tau4,tau5,tau6";
    for task in ["peg_in_hole", "machining"] {
        let text = read(&out, &format!("desired_{task}.csv"));
        assert_eq!(csv_rows(&text, header, 25), 101, "desired_{task}.csv");
        for (model, method) in [("descriptor", "odassl"), ("reduced", "bdf")] {
            let text = read(&out, &format!("errors_{task}_{model}_{method}.csv"));
            let h = "t,err_vt,err_wt,err_fn,err_wrench,err_q,constraint_residual,velocity_residual";
            assert_eq!(csv_rows(&text, h, 8), 101);
        }
        for fig in [
            "fig3_desired",
            "fig4_error_wt",
            "fig5_error_vt",
            "fig6_error_fn",
            "work_precision",
        ] {
            let svg = read(&out, &format!("{fig}_{task}.svg"));
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "{fig}"
            );
            assert!(svg.contains("<polyline"), "{fig}_{task}.svg has no data");
        }
    }
    let md = read(&out, "table3.md");
    assert!(md.contains("| peg_in_hole | descriptor | odassl |"));
    let report = read(&out, "report.md");
    assert!(report.contains(&options.command));
}
