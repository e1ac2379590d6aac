//! `cargo xtask reproduce shadpey2005` (docs/reproductions/shadpey2005.md) at full length: the
//! reproduction logic is the `xtask` library, so this runs exactly what the xtask runs (a few
//! seconds in the test profile).
//!
//! Checks: every file is written; `summary.json` has exactly the documented keys; the CSV logs
//! have one row per 1/200 s; and the physics the report states, with margins: the orientation
//! task holds the tool angle which wanders without it; the adaptive law's V never increases
//! beyond round-off with exact force and its errors vanish; with ±15 N noise the errors stay
//! bounded; the Panda passes a URDF joint limit without the joint-limit task and not with it,
//! while the tool does the task in both runs. Bad options are errors, not panics.

use std::path::PathBuf;

use xtask::reproduce_shadpey2005::{reproduce, Options};

const RUNS: [&str; 6] = [
    "planar3_ahic",
    "planar3_ahic_orientation",
    "planar3_adaptive",
    "planar3_adaptive_noise",
    "panda_ahic_joint_limits",
    "panda_ahic_no_joint_limit_task",
];

const KEYS: [&str; 6] = [
    "rms_position_error_m",
    "final_position_error_m",
    "rms_force_error_n",
    "final_force_error_n",
    "desired_force_n",
    "min_joint_limit_margin_rad",
];

const ADAPTIVE_KEYS: [&str; 3] = [
    "lyapunov_max_increase",
    "parameter_error_initial",
    "parameter_error_final",
];

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

#[test]
fn shadpey2005_reproduction_writes_its_files_and_shows_the_claimed_physics() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reproduce_shadpey2005");
    let _ = std::fs::remove_dir_all(&out);
    let options = Options {
        out: out.clone(),
        command: "tests/tests/reproduce_shadpey2005.rs".to_string(),
    };
    let outcome = reproduce(&options).expect("reproduction runs");

    // Files.
    let mut expected: Vec<String> = RUNS.iter().map(|r| format!("{r}.csv")).collect();
    expected.push("planar3_ahic_undamped.csv".to_string());
    for f in [
        "report.md",
        "summary.json",
        "fig4_17_planar3_joint_angles.svg",
        "fig4_17_planar3_tool.svg",
        "fig4_18_planar3_adaptive.svg",
        "fig4_19_planar3_adaptive_noise.svg",
        "panda_joint_limits.svg",
    ] {
        expected.push(f.to_string());
    }
    for f in &expected {
        let path = out.join(f);
        let len = std::fs::metadata(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .len();
        assert!(len > 0, "{f} is empty");
        if f.ends_with(".svg") {
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
        }
    }
    assert_eq!(outcome.files.len(), expected.len());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("rtol 1e-10") && report.contains("rhs evals"));

    // The CSV logs: a header and one row per 1/200 s (and t_end).
    for run in &outcome.runs {
        let text = std::fs::read_to_string(out.join(format!("{}.csv", run.name))).unwrap();
        let rows = text.lines().count() - 1;
        let expected_rows = (run.setup.t_end * 200.0).round() as usize + 1;
        assert_eq!(rows, expected_rows, "{}", run.name);
        assert!(text.lines().next().unwrap().contains("ahic_pose_error_x"));
    }

    // summary.json: exactly the documented keys.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let top: Vec<&String> = summary.as_object().unwrap().keys().collect();
    assert_eq!(top, ["cycle_time_us", "runs"]);
    let runs = summary["runs"].as_object().unwrap();
    assert_eq!(runs.len(), RUNS.len());
    for name in RUNS {
        let r = &runs[name];
        let adaptive = name.contains("adaptive");
        let n = KEYS.len() + if adaptive { ADAPTIVE_KEYS.len() } else { 0 };
        assert_eq!(r.as_object().unwrap().len(), n, "{name}: {r}");
        for k in KEYS {
            assert!(num(r, k).is_finite(), "{name}.{k}");
        }
        if adaptive {
            for k in ADAPTIVE_KEYS {
                assert!(num(r, k).is_finite(), "{name}.{k}");
            }
        }
    }
    let cycle = &summary["cycle_time_us"];
    assert_eq!(cycle.as_object().unwrap().len(), 3);
    for k in ["planar3_ahic", "panda_ahic", "panda_adaptive"] {
        let t = num(cycle, k);
        // Far inside a 1 kHz cycle even unoptimised-ish (measured 1.5–5.7 µs here).
        assert!(t > 0.0 && t < 500.0, "{k}: {t} µs");
    }

    // Figs. 4.17: the orientation task holds the tool angle; without it the angle is free.
    let m = |name: &str| outcome.metrics_of(name).expect(name);
    let (without, with) = (m("planar3_ahic"), m("planar3_ahic_orientation"));
    // (measured 2.0e-9 rad against 0.29 rad)
    assert!(with.max_orientation_error_rad < 1e-6, "{with:?}");
    assert!(without.max_orientation_error_rad > 0.05, "{without:?}");
    for r in [without, with] {
        // (measured 1e-11 N and 2e-16 m at the end)
        assert!(r.final_force_error_n < 1e-6 && r.final_position_error_m < 1e-9);
        assert!((r.desired_force_n - 20.0).abs() < 1e-12);
    }
    // The self-motion damping brings the arm to rest; without it the arm still drifts.
    let undamped = m("planar3_ahic_undamped");
    // (measured 1.2e-6 against 0.14 rad/s)
    assert!(without.final_joint_speed_rad_s < 1e-4, "{without:?}");
    assert!(undamped.final_joint_speed_rad_s > 1e-2, "{undamped:?}");

    // Fig. 4.18: V never increases beyond round-off; the errors vanish; â moves towards a.
    let r = &runs["planar3_adaptive"];
    // (measured 1.3e-16)
    assert!(num(r, "lyapunov_max_increase") < 1e-9, "{r}");
    // (measured 1.0e-10 N, 1.3e-12 m)
    assert!(num(r, "final_force_error_n") < 1e-6, "{r}");
    assert!(num(r, "final_position_error_m") < 1e-8, "{r}");
    assert!(num(r, "parameter_error_final") < num(r, "parameter_error_initial"));
    // Fig. 4.19: with ±15 N noise V may rise, the errors stay bounded.
    let n = &runs["planar3_adaptive_noise"];
    // (measured 3.3e-2 of V(0); RMS 2.85 N, 1.5e-3 m)
    assert!(num(n, "lyapunov_max_increase") > 1e-6, "{n}");
    assert!(num(n, "rms_force_error_n") < 10.0, "{n}");
    assert!(num(n, "rms_position_error_m") < 1e-2, "{n}");
    assert!(num(n, "rms_force_error_n") > 2.0 * num(r, "rms_force_error_n"));

    // Panda: a URDF limit is passed without the joint-limit task and not with it.
    let (lim, nolim) = (
        &runs["panda_ahic_joint_limits"],
        &runs["panda_ahic_no_joint_limit_task"],
    );
    // (measured −0.99 rad against +0.124 rad)
    assert!(num(nolim, "min_joint_limit_margin_rad") < -0.1, "{nolim}");
    assert!(num(lim, "min_joint_limit_margin_rad") > 0.05, "{lim}");
    for r in [lim, nolim] {
        // The tool does the task in both (measured RMS 4.0e-5 and 3.7e-5 m, final force
        // errors 2.3e-2 and 3.2e-7 N of 15 N).
        assert!(num(r, "rms_position_error_m") < 1e-3, "{r}");
        assert!(num(r, "final_force_error_n") < 0.1, "{r}");
        assert!((num(r, "desired_force_n") - 15.0).abs() < 1e-12);
    }
}

#[test]
fn bad_options_are_errors_not_panics() {
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    for bad in [
        &["reproduce", "shadpey2005", "--quick"][..],
        &["reproduce", "shadpey2005", "--out"],
        &["reproduce", "shadpey2005", "--out", ""],
        &["reproduce", "shadpey2005", "--out", "--runs"],
        &["reproduce", "shadpey2005", "extra"],
    ] {
        let e = Options::parse(&args(bad)).expect_err(&format!("{bad:?}"));
        assert!(!e.is_empty());
    }
    let ok = Options::parse(&args(&["reproduce", "shadpey2005", "--out", "x/y"])).unwrap();
    assert_eq!(ok.out, PathBuf::from("x/y"));
    // An --out that is a file.
    let file = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("shadpey2005_out_is_a_file");
    std::fs::write(&file, "x").unwrap();
    let options = Options {
        out: file,
        command: String::new(),
    };
    let e = reproduce(&options).expect_err("a file as --out");
    assert!(e.contains("not a folder"), "{e}");
}
