//! `cargo xtask reproduce identification`: dynamic identification of the PUMA 560 end to end
//! (docs/reproductions/identification.md; theory: docs/theory/identification.md).
//!
//! The plant (`models/puma560.urdf` with viscous and Coulomb joint friction) follows an
//! optimised exciting Fourier trajectory (Swevers et al. 1997) under computed torque sampled at
//! 1 kHz; the measurement model adds torque noise, encoder quantisation, zero-phase filtering
//! and differentiation; OLS, WLS and the physically consistent estimator (Wensing et al. 2018)
//! identify the base parameters (Gautier & Khalil 1990) with friction, validated by torque
//! prediction on a second optimised trajectory ([`experiment`]).
//!
//! Writes under `--out DIR` (default `target/reproduce/identification/`): `report.md`
//! ([`report`]), the SVG figures and CSV data ([`plots`]) and `summary.json`
//! ([`summary`]). `--quick` shortens the trajectory optimisation and the timing repeats.
//!
//! # Errors
//! Unknown options, a missing `--out` value, a model that fails to load, a failed
//! optimisation, simulation or estimation, unwritable output: the message.

pub mod experiment;
pub mod plots;
pub mod report;

use std::path::PathBuf;

use experiment::{Experiment, Settings, ESTIMATORS};

/// Default output folder (relative to the current directory).
pub const DEFAULT_OUT: &str = "target/reproduce/identification";

/// Options of the reproduction.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Output folder.
    pub out: PathBuf,
    /// Fewer optimiser iterations and timing repeats.
    pub quick: bool,
    /// The command line, for the report.
    pub command: String,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            out: PathBuf::from(DEFAULT_OUT),
            quick: false,
            command: "cargo xtask reproduce identification".to_string(),
        }
    }
}

impl Options {
    /// Parses the arguments after `cargo xtask` (the words `reproduce identification` are
    /// skipped).
    ///
    /// # Errors
    /// Unknown options, a missing or empty `--out` value.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut o = Options {
            command: format!("cargo xtask {}", args.join(" ")),
            ..Default::default()
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "reproduce" | "identification" => {}
                "--quick" => o.quick = true,
                "--out" => o.out = crate::out_folder(it.next())?,
                other => {
                    return Err(format!(
                        "unknown option `{other}` for reproduce identification (options: --out DIR, --quick)"
                    ))
                }
            }
        }
        Ok(o)
    }
}

/// What the reproduction produced.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The experiment.
    pub experiment: Experiment,
    /// The `summary.json` written.
    pub summary: serde_json::Value,
    /// Files written.
    pub files: Vec<PathBuf>,
}

use crate::write_output as write;

fn list(x: impl IntoIterator<Item = f64>) -> serde_json::Value {
    serde_json::Value::Array(x.into_iter().map(serde_json::Value::from).collect())
}

/// `summary.json`: `model`, `base_parameter_count`, `condition_number`, `noise_sigma_nm` and
/// per estimator `estimated`, `true`, `std`, `validation_torque_rms_nm`,
/// `physically_consistent`.
pub fn summary(e: &Experiment) -> serde_json::Value {
    let mut estimators = serde_json::Map::new();
    for (name, r) in ESTIMATORS.iter().zip(&e.estimators) {
        estimators.insert(
            name.to_string(),
            serde_json::json!({
                "estimated": list(r.estimated.iter().copied()),
                "true": list(e.true_base.iter().copied()),
                "std": list(r.std.iter().copied()),
                "validation_torque_rms_nm": list(r.validation_rms.iter().copied()),
                "physically_consistent": r.physically_consistent(),
            }),
        );
    }
    serde_json::json!({
        "model": "puma560",
        "base_parameter_count": e.base.count(),
        "condition_number": e.condition_number,
        "noise_sigma_nm": list(e.settings.noise_sigma),
        "estimators": estimators,
    })
}

/// Runs the reproduction and writes its files.
///
/// # Errors
/// See the module documentation.
pub fn reproduce(options: &Options) -> Result<Outcome, String> {
    let out = &options.out;
    if out.is_file() {
        return Err(format!("--out {}: is a file, not a folder", out.display()));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("creating {}: {e}", out.display()))?;
    let experiment = experiment::run(&Settings::new(options.quick))?;
    let summary = summary(&experiment);
    let mut files = Vec::new();
    for (name, text) in plots::files(&experiment) {
        write(out, &name, &text, &mut files)?;
    }
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    write(out, "summary.json", &json, &mut files)?;
    write(
        out,
        "report.md",
        &report::markdown(options, &experiment),
        &mut files,
    )?;
    Ok(Outcome {
        experiment,
        summary,
        files,
    })
}

/// Entry point of `cargo xtask reproduce identification`.
///
/// # Errors
/// See the module documentation.
pub fn run(args: &[String]) -> Result<(), String> {
    let options = Options::parse(args)?;
    let outcome = reproduce(&options)?;
    crate::print_written(outcome.files.len(), &options.out);
    Ok(())
}
