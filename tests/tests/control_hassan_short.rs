//! A 2 s `cargo xtask reproduce hassan` (docs/reproductions/hassan.md): the reproduction logic is
//! the `xtask` library, so this runs exactly what the xtask runs, on a shorter horizon.
//!
//! Checks: `summary.json` has exactly the documented keys; with the true parameters both RMS
//! errors vanish (≤ 1e-8) while the nominal ones do not; the identified parameters are the
//! true ones to 1e-3; the CSV files have the documented header and one row per log sample;
//! the figures and `report.md` are written.

use std::path::PathBuf;

use xtask::reproduce_hassan::{reproduce, Options};

fn out_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tether-hassan-short-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn hassan_reproduction_two_seconds() {
    let out = out_dir();
    let options = Options {
        out: out.clone(),
        duration: 2.0,
        log_rate_hz: 200.0,
        ..Default::default()
    };
    let o = reproduce(&options).unwrap();
    println!(
        "2 s: nominal RMS e {:.4e} rad, e_λ {:.4e}; true {:.1e}, {:.1e}; identified {:?}",
        o.nominal.rms_motion,
        o.nominal.rms_force,
        o.exact.rms_motion,
        o.exact.rms_force,
        o.identified
    );
    assert!(o.nominal.rms_motion > 1e-3 && o.nominal.rms_force > 0.1);
    assert!(o.exact.rms_motion < 1e-8 && o.exact.rms_force < 1e-8);
    assert!(o.identified_run.rms_motion < 1e-3 * o.nominal.rms_motion);
    for (x, y) in o.identified.to_array().iter().zip(o.truth.to_array()) {
        assert!((x - y).abs() < 1e-3, "{:?}", o.identified);
    }
    assert!(
        o.regressor_check.0 < 1e-10 && o.regressor_check.1 < 1e-10,
        "{:?}",
        o.regressor_check
    );

    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let keys = |v: &serde_json::Value| {
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(
        keys(&json),
        [
            "identified_parameters",
            "identified_parameters_anfis",
            "identified_parameters_least_squares_noisy",
            "rms_force_error",
            "rms_motion_error",
            "true_parameters"
        ]
    );
    for k in ["rms_motion_error", "rms_force_error"] {
        assert_eq!(
            keys(&json[k]),
            [
                "anfis",
                "identified",
                "least_squares_noisy",
                "nominal",
                "true"
            ]
        );
    }
    for k in [
        "true_parameters",
        "identified_parameters",
        "identified_parameters_anfis",
        "identified_parameters_least_squares_noisy",
    ] {
        assert_eq!(keys(&json[k]), ["a", "b", "c"]);
    }
    assert!((json["true_parameters"]["a"].as_f64().unwrap() - 5.5).abs() < 1e-12);
    assert!(
        (json["rms_motion_error"]["nominal"].as_f64().unwrap() - o.nominal.rms_motion).abs()
            < 1e-15
    );

    for name in ["nominal.csv", "true.csv", "identified.csv"] {
        let text = std::fs::read_to_string(out.join(name)).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines[0].starts_with("t,q_joint1,q_joint2,"), "{}", lines[0]);
        assert!(lines[0].contains("motion_error_joint1") && lines[0].contains("force_error0"));
        assert_eq!(lines.len(), 1 + 401, "{name}");
    }
    for name in [
        "fig1_motion_error_nominal.svg",
        "fig2_force_error_nominal.svg",
        "fig3_motion_error_identified.svg",
        "fig4_force_error_identified.svg",
        "errors_compared.svg",
        "tracking_nominal.svg",
        "fig1_2_errors_identification.svg",
        "fig3_4_theta_identification.svg",
    ] {
        let svg = std::fs::read_to_string(out.join(name)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("<polyline"),
            "{name}"
        );
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    // The report states the measured figures, not only its fixed text.
    let measured = format!("Here: {:.4} rad", o.nominal.rms_motion);
    assert!(report.contains(&measured), "report lacks `{measured}`");
    assert!(report.contains(&format!("{:.3e}", o.identified_run.rms_motion)));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_options_are_rejected() {
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(Options::parse(&args(&["reproduce", "hassan", "--duration", "-1"])).is_err());
    assert!(Options::parse(&args(&["reproduce", "hassan", "--frobnicate"])).is_err());
    let o = Options::parse(&args(&[
        "reproduce",
        "hassan",
        "--sampled",
        "500",
        "--duration",
        "3",
    ]))
    .unwrap();
    assert_eq!(o.duration, 3.0);
}
