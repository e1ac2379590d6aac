//! The figures of the reproduction (the paper's figures 1–2 show the motion and force tracking
//! errors with and without identification, its figures 3–4 the motion before and after; here
//! figures 1–2 are the errors of the nominal run, 3–4 those of the identified run, plus the three
//! runs compared and the tracking of the nominal run; docs/reproductions/hassan.md), drawn with the
//! hand-written SVG writer of [`crate::reproduce_tahboub1991::svg`].

use tether_control::SimulationLog;

use crate::reproduce_tahboub1991::svg::{figure, Panel, Series};

fn series(log: &SimulationLog, column: &str, label: &str) -> Result<Series, String> {
    let y = log
        .column(column)
        .ok_or(format!("log has no column {column}"))?;
    Ok(Series {
        label: label.to_string(),
        points: log.t.iter().copied().zip(y).collect(),
        markers: false,
    })
}

fn panel(title: &str, y_label: &str, series: Vec<Series>) -> Panel {
    Panel {
        title: title.to_string(),
        x_label: "t (s)".to_string(),
        y_label: y_label.to_string(),
        series,
        ..Default::default()
    }
}

/// `(file name, SVG)` of every figure.
///
/// # Errors
/// A missing log column.
pub fn figures(
    nominal: &SimulationLog,
    exact: &SimulationLog,
    identified: &SimulationLog,
) -> Result<Vec<(String, String)>, String> {
    let motion = "motion_error_joint1";
    let force = "force_error0";
    let mut out = Vec::new();
    let pairs = [
        (
            "fig1_motion_error_nominal.svg",
            "Fig. 1: motion error θ₁d − θ₁, nominal parameters",
            nominal,
            motion,
            "e (rad)",
        ),
        (
            "fig2_force_error_nominal.svg",
            "Fig. 2: force error λ_d − λ, nominal parameters",
            nominal,
            force,
            "e_λ (N/m)",
        ),
        (
            "fig3_motion_error_identified.svg",
            "Fig. 3: motion error, identified parameters",
            identified,
            motion,
            "e (rad)",
        ),
        (
            "fig4_force_error_identified.svg",
            "Fig. 4: force error, identified parameters",
            identified,
            force,
            "e_λ (N/m)",
        ),
    ];
    for (file, title, log, column, unit) in pairs {
        let p = panel(title, unit, vec![series(log, column, column)?]);
        out.push((file.to_string(), figure(title, &[p])));
    }
    let compare = |column: &str, unit: &str| -> Result<Panel, String> {
        Ok(panel(
            column,
            unit,
            vec![
                series(nominal, column, "nominal")?,
                series(exact, column, "true")?,
                series(identified, column, "identified")?,
            ],
        ))
    };
    out.push((
        "errors_compared.svg".to_string(),
        figure(
            "Tracking errors: nominal, true and identified parameters",
            &[compare(motion, "e (rad)")?, compare(force, "e_λ (N/m)")?],
        ),
    ));
    let tracking = panel(
        "θ₁ and θ₁d (nominal parameters)",
        "rad",
        vec![
            series(nominal, "q_joint1", "θ₁")?,
            Series {
                label: "θ₁d".to_string(),
                points: nominal
                    .t
                    .iter()
                    .zip(nominal.column(motion).ok_or("no motion error")?)
                    .zip(nominal.column("q_joint1").ok_or("no q_joint1")?)
                    .map(|((t, e), q)| (*t, q + e))
                    .collect(),
                markers: false,
            },
        ],
    );
    let lambda = panel(
        "λ and λ_d (nominal parameters)",
        "N/m",
        vec![
            series(nominal, "lambda_circle", "λ")?,
            series(nominal, "lambda_desired0", "λ_d")?,
        ],
    );
    out.push((
        "tracking_nominal.svg".to_string(),
        figure(
            "Motion and force tracking, nominal parameters",
            &[tracking, lambda],
        ),
    ));
    Ok(out)
}

/// The figures of the identification from noisy measurements: the paper's Figs 1–2 (motion
/// and force errors without and with the identified parameters overlaid) and Figs 3–4 (θ₁d
/// against θ₁ before and after identification), least squares and ANFIS side by side.
/// `anfis` is `None` when the networks' parameters are not physical (no run).
///
/// # Errors
/// A missing log column.
pub fn identification_figures(
    nominal: &SimulationLog,
    least_squares: &SimulationLog,
    anfis: Option<&SimulationLog>,
) -> Result<Vec<(String, String)>, String> {
    let runs: Vec<(&SimulationLog, &str)> = [
        Some((nominal, "nominal (before)")),
        Some((least_squares, "least squares")),
        anfis.map(|l| (l, "ANFIS")),
    ]
    .into_iter()
    .flatten()
    .collect();
    let overlay = |column: &str, title: &str, unit: &str| -> Result<Panel, String> {
        let series = runs
            .iter()
            .map(|(log, label)| series(log, column, label))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(panel(title, unit, series))
    };
    let errors = figure(
        "Figs 1–2: tracking errors without and with the identified parameters (noisy measurements)",
        &[
            overlay("motion_error_joint1", "motion error θ₁d − θ₁", "rad")?,
            overlay("force_error0", "force error λ_d − λ", "N/m")?,
        ],
    );
    let desired = |log: &SimulationLog| -> Result<Series, String> {
        Ok(Series {
            label: "θ₁d".to_string(),
            points: log
                .t
                .iter()
                .zip(log.column("motion_error_joint1").ok_or("no motion error")?)
                .zip(log.column("q_joint1").ok_or("no q_joint1")?)
                .map(|((t, e), q)| (*t, q + e))
                .collect(),
            markers: false,
        })
    };
    let mut panels = Vec::new();
    for (log, label) in &runs {
        panels.push(panel(
            &format!("θ₁ and θ₁d, {label}"),
            "rad",
            vec![series(log, "q_joint1", "θ₁")?, desired(log)?],
        ));
    }
    let theta = figure(
        "Figs 3–4: desired and actual θ₁ before and after identification",
        &panels,
    );
    Ok(vec![
        ("fig1_2_errors_identification.svg".to_string(), errors),
        ("fig3_4_theta_identification.svg".to_string(), theta),
    ])
}
