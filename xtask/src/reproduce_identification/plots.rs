//! Figures (SVG, with the line-plot writer of `reproduce_tahboub1991::svg`) and CSV data:
//!
//! - `validation_torques.svg` / `.csv`: per joint, the measured (filtered, noisy) torques of
//!   the validation run and those predicted by each estimate (CSV every 10th sample, 100 Hz);
//! - `estimates_<estimator>.svg`: per base parameter, estimate − true with the ±2 std band,
//!   and the same divided by the std with the ±2 lines;
//! - `estimates.csv`: every base parameter (description, true value, estimate and std per
//!   estimator);
//! - `trajectories.csv`: the Fourier coefficients of both optimised trajectories.

use std::fmt::Write as _;

use crate::reproduce_tahboub1991::svg::{figure, Panel, Series};

use super::experiment::{Experiment, ESTIMATORS};

/// Every 10th valid sample goes to the validation CSV and plot.
pub const DECIMATION: usize = 10;

fn line(label: &str, points: Vec<(f64, f64)>) -> Series {
    Series {
        label: label.to_string(),
        points,
        markers: false,
    }
}

/// Times (s) of the valid samples of the validation record.
fn validation_times(e: &Experiment) -> Vec<f64> {
    let dt = 1.0 / e.settings.rate_hz;
    e.validation
        .measured
        .valid
        .clone()
        .map(|k| k as f64 * dt)
        .collect()
}

fn validation_svg(e: &Experiment) -> String {
    let t = validation_times(e);
    let m = &e.validation.measured;
    let valid: Vec<usize> = m.valid.clone().collect();
    let mut panels = Vec::new();
    for j in 0..6 {
        let pick = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
            (0..valid.len())
                .step_by(DECIMATION)
                .map(|i| (t[i], f(i)))
                .collect()
        };
        let mut series = vec![line("measured", pick(&|i| m.tau[j][valid[i]]))];
        for (name, r) in ESTIMATORS.iter().zip(&e.estimators) {
            series.push(line(
                &format!("{name} (RMS {:.3} N·m)", r.validation_rms[j]),
                pick(&|i| r.prediction[j][i]),
            ));
        }
        panels.push(Panel {
            title: format!("joint {}", j + 1),
            x_label: "t (s)".into(),
            y_label: "τ (N·m)".into(),
            series,
            ..Default::default()
        });
    }
    figure(
        "PUMA 560, validation trajectory: measured and predicted torques",
        &panels,
    )
}

fn estimates_svg(e: &Experiment, k: usize) -> String {
    let r = &e.estimators[k];
    let n = e.true_base.len();
    let x = |i: usize| i as f64;
    let diff: Vec<(f64, f64)> = (0..n)
        .map(|i| (x(i), r.estimated[i] - e.true_base[i]))
        .collect();
    let band = |s: f64| -> Vec<(f64, f64)> { (0..n).map(|i| (x(i), s * r.std[i])).collect() };
    let z: Vec<(f64, f64)> = (0..n)
        .map(|i| (x(i), (r.estimated[i] - e.true_base[i]) / r.std[i]))
        .collect();
    let flat = |v: f64| vec![(0.0, v), (x(n - 1), v)];
    let std_note = if k == 2 { " (std: WLS)" } else { "" };
    let panels = [
        Panel {
            title: format!("{}: estimate − true, ±2 std{std_note}", ESTIMATORS[k]),
            x_label: "base parameter index (estimates.csv)".into(),
            y_label: "SI units of the parameter".into(),
            series: vec![
                Series {
                    label: "estimate − true".into(),
                    points: diff,
                    markers: true,
                },
                line("+2 std", band(2.0)),
                line("−2 std", band(-2.0)),
            ],
            ..Default::default()
        },
        Panel {
            title: format!("{}: (estimate − true) / std", ESTIMATORS[k]),
            x_label: "base parameter index (estimates.csv)".into(),
            y_label: "normalised error".into(),
            series: vec![
                Series {
                    label: "(estimate − true) / std".into(),
                    points: z,
                    markers: true,
                },
                line("+2", flat(2.0)),
                line("−2", flat(-2.0)),
            ],
            ..Default::default()
        },
    ];
    figure(
        &format!(
            "PUMA 560 base parameters ({} with friction): {}",
            n, ESTIMATORS[k]
        ),
        &panels,
    )
}

fn estimates_csv(e: &Experiment) -> String {
    let mut s = String::from("index,base_parameter,true");
    for name in ESTIMATORS {
        let _ = write!(s, ",{name},{name}_std");
    }
    s.push('\n');
    for i in 0..e.true_base.len() {
        let _ = write!(
            s,
            "{i},\"{}\",{:e}",
            e.descriptions[i].replace('"', "'"),
            e.true_base[i]
        );
        for r in &e.estimators {
            let _ = write!(s, ",{:e},{:e}", r.estimated[i], r.std[i]);
        }
        s.push('\n');
    }
    s
}

fn validation_csv(e: &Experiment) -> String {
    let mut s = String::from("t");
    for j in 1..=6 {
        let _ = write!(s, ",tau{j}_measured");
        for name in ESTIMATORS {
            let _ = write!(s, ",tau{j}_{name}");
        }
    }
    s.push('\n');
    let t = validation_times(e);
    let m = &e.validation.measured;
    let valid: Vec<usize> = m.valid.clone().collect();
    for i in (0..valid.len()).step_by(DECIMATION) {
        let _ = write!(s, "{:e}", t[i]);
        for j in 0..6 {
            let _ = write!(s, ",{:e}", m.tau[j][valid[i]]);
            for r in &e.estimators {
                let _ = write!(s, ",{:e}", r.prediction[j][i]);
            }
        }
        s.push('\n');
    }
    s
}

fn trajectories_csv(e: &Experiment) -> String {
    let mut s = String::from("trajectory,joint,pulsation_rad_s,offset_rad,harmonic,a,b\n");
    for (name, run) in [
        ("identification", &e.identification),
        ("validation", &e.validation),
    ] {
        let t = &run.excitation.trajectory;
        for j in 0..t.offset.len() {
            for l in 0..t.sine[j].len() {
                let _ = writeln!(
                    s,
                    "{name},{},{:e},{:e},{},{:e},{:e}",
                    j + 1,
                    t.pulsation,
                    t.offset[j],
                    l + 1,
                    t.sine[j][l],
                    t.cosine[j][l]
                );
            }
        }
    }
    s
}

/// Every figure and CSV file: (file name, contents).
pub fn files(e: &Experiment) -> Vec<(String, String)> {
    let mut f = vec![
        ("validation_torques.svg".to_string(), validation_svg(e)),
        ("validation_torques.csv".to_string(), validation_csv(e)),
        ("estimates.csv".to_string(), estimates_csv(e)),
        ("trajectories.csv".to_string(), trajectories_csv(e)),
    ];
    for (k, name) in ESTIMATORS.iter().enumerate() {
        f.push((format!("estimates_{name}.svg"), estimates_svg(e, k)));
    }
    f
}
