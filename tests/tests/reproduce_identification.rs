//! `cargo xtask reproduce identification --quick` (docs/reproductions/identification.md): the
//! reproduction logic is the `xtask` library, so this runs exactly what the xtask runs, with
//! fewer optimiser iterations (a few seconds in the test profile).
//!
//! Checks: every file is written; `summary.json` has exactly the documented keys and lengths;
//! and what the report states, with margins: 48 base parameters with viscous and Coulomb
//! friction (36 inertial + 12), a well-conditioned optimised experiment, WLS predicting the
//! validation torques below each joint's noise σ and at least as well as OLS overall, the
//! consistent estimator physical on every body and predicting as well as WLS, the timed
//! regression finite. Bad options are errors, not panics.

use std::path::PathBuf;

use xtask::reproduce_identification::{reproduce, Options};

const FILES: [&str; 9] = [
    "report.md",
    "summary.json",
    "validation_torques.svg",
    "validation_torques.csv",
    "estimates.csv",
    "trajectories.csv",
    "estimates_ols.svg",
    "estimates_wls.svg",
    "estimates_physically_consistent.svg",
];

const ESTIMATORS: [&str; 3] = ["ols", "wls", "physically_consistent"];

fn numbers(v: &serde_json::Value, key: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("`{key}` is not an array in {v}"))
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

#[test]
fn identification_reproduction_writes_its_files_and_shows_the_claimed_figures() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reproduce_identification");
    let _ = std::fs::remove_dir_all(&out);
    let options = Options {
        out: out.clone(),
        quick: true,
        command: "tests/tests/reproduce_identification.rs".to_string(),
    };
    let outcome = reproduce(&options).expect("reproduction runs");

    // Files.
    for f in FILES {
        let path = out.join(f);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!text.is_empty(), "{f} is empty");
        if f.ends_with(".svg") {
            assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
            assert!(!text.contains("NaN"), "{f}");
        }
    }
    assert_eq!(outcome.files.len(), FILES.len());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("rtol 1e-10") && report.contains("median of 3 repeats"));
    let estimates = std::fs::read_to_string(out.join("estimates.csv")).unwrap();
    assert_eq!(estimates.lines().count(), 1 + 48);

    // summary.json: exactly the documented keys.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let top: Vec<&String> = summary.as_object().unwrap().keys().collect();
    assert_eq!(
        top,
        [
            "base_parameter_count",
            "condition_number",
            "estimators",
            "model",
            "noise_sigma_nm"
        ]
    );
    assert_eq!(summary["model"], "puma560");
    // 36 inertial base parameters of the PUMA 560 and a viscous and a Coulomb coefficient per
    // joint.
    assert_eq!(summary["base_parameter_count"], 48);
    let cond = summary["condition_number"].as_f64().unwrap();
    // (measured about 67 with --quick, the optimised criterion on 100 samples about 65)
    assert!(cond > 1.0 && cond < 500.0, "condition number {cond}");
    let sigma = numbers(&summary, "noise_sigma_nm");
    assert_eq!(sigma.len(), 6);
    let est = summary["estimators"].as_object().unwrap();
    let names: Vec<&String> = est.keys().collect();
    let mut sorted = ESTIMATORS.to_vec();
    sorted.sort_unstable();
    assert_eq!(names, sorted);
    let mut rms = Vec::new();
    for name in ESTIMATORS {
        let e = &est[name];
        let keys: Vec<&String> = e.as_object().unwrap().keys().collect();
        assert_eq!(
            keys,
            [
                "estimated",
                "physically_consistent",
                "std",
                "true",
                "validation_torque_rms_nm"
            ],
            "{name}"
        );
        for k in ["estimated", "std", "true"] {
            let v = numbers(e, k);
            assert_eq!(v.len(), 48, "{name}.{k}");
            assert!(v.iter().all(|x| x.is_finite()), "{name}.{k}");
        }
        assert!(numbers(e, "std").iter().all(|&s| s > 0.0), "{name}");
        let r = numbers(e, "validation_torque_rms_nm");
        assert_eq!(r.len(), 6);
        rms.push(r);
        // The estimate is close to the truth: relative error of the base vector.
        let (b, t) = (numbers(e, "estimated"), numbers(e, "true"));
        let d: f64 = b.iter().zip(&t).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
        let n: f64 = t.iter().map(|y| y * y).sum::<f64>();
        // (measured 0.04–0.07)
        assert!(
            (d / n).sqrt() < 0.2,
            "{name}: relative error {}",
            (d / n).sqrt()
        );
    }
    // WLS predicts the measured validation torques below each joint's noise σ (the measured
    // torques are filtered: their noise is about a fifth of σ); measured 0.2–0.4 σ.
    for j in 0..6 {
        assert!(
            rms[1][j] < sigma[j],
            "WLS joint {}: {} vs σ {}",
            j + 1,
            rms[1][j],
            sigma[j]
        );
    }
    // WLS at least as good as OLS on the sum of RMS/σ (OLS weighs the heavy joints).
    let score = |r: &[f64]| r.iter().zip(&sigma).map(|(a, s)| a / s).sum::<f64>();
    assert!(score(&rms[1]) <= score(&rms[0]) * 1.001);
    // The consistent estimator: physical on every body, and predicting within 5 % of WLS.
    assert_eq!(est["physically_consistent"]["physically_consistent"], true);
    assert!(score(&rms[2]) < 1.05 * score(&rms[1]));
    let margins = &outcome.experiment.estimators[2].body_margins;
    assert!(margins.iter().all(|&m| m > 0.99e-6), "{margins:?}");

    // Timing is measured (its value depends on the machine: not asserted beyond finiteness).
    let t = &outcome.experiment.timing;
    assert!(t.total_ms.is_finite() && t.total_ms > 0.0 && t.samples == 10_000);
}

#[test]
fn bad_options_are_errors_not_panics() {
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    for bad in [
        &["reproduce", "identification", "--out"][..],
        &["reproduce", "identification", "--out", "--quick"],
        &["reproduce", "identification", "--runs", "3"],
        &["reproduce", "identification", "extra"],
    ] {
        let e = Options::parse(&args(bad)).expect_err(&format!("{bad:?}"));
        assert!(!e.is_empty());
    }
    let ok = Options::parse(&args(&[
        "reproduce",
        "identification",
        "--quick",
        "--out",
        "x/y",
    ]))
    .unwrap();
    assert!(ok.quick && ok.out == std::path::Path::new("x/y"));
    // An output path that is a file is an error.
    let file = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("identification_out_is_a_file");
    std::fs::write(&file, "x").unwrap();
    let e = reproduce(&Options {
        out: file,
        quick: true,
        command: String::new(),
    })
    .expect_err("a file as --out");
    assert!(e.contains("is a file"));
}
