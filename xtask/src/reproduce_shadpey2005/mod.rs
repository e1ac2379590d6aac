//! `cargo xtask reproduce shadpey2005`: Patel & Shadpey 2005 (*Control of Redundant Robot
//! Manipulators*, Springer LNCIS 316), §4.3.4.3 and ch. 5, end to end
//! (docs/reproductions/shadpey2005.md; theory: docs/theory/patel-shadpey2005.md).
//!
//! Runs ([`runs`]):
//! 1. `planar3_ahic`, `planar3_ahic_orientation`: the 3-DOF planar arm from (1, 1) on the wall
//!    of `models/tasks/planar3_surface.toml`, AHIC with W_e on the translation only, without
//!    (self-motion damped) and with the tool-orientation task (Figs. 4.17a–d);
//! 2. `planar3_adaptive`, `planar3_adaptive_noise`: the adaptive AHIC with the orientation task
//!    on a plant with heavier links, exact force (Fig. 4.18) and ±15 N uniform force noise at
//!    1 kHz (Fig. 4.19);
//! 3. `panda_ahic_joint_limits`, `panda_ahic_no_joint_limit_task`: the 7-DOF Panda wiping the
//!    table of `models/tasks/panda_wiping.toml`, a posture task on joint 3 driving the
//!    self-motion, with and without joint-limit avoidance;
//! 4. supplementary (report only): `planar3_ahic_undamped`, run 1 without the self-motion
//!    damping.
//!
//! Writes under `--out DIR` (default `target/reproduce/shadpey2005/`): one CSV log per run,
//! the SVG figures ([`plots`]), `report.md` ([`report`]) and `summary.json` (`runs` with the
//! metrics of [`metrics`] per run, `cycle_time_us` from [`timing`]).
//!
//! # Errors
//! Unknown options, a missing `--out` value, a model or task file that fails to load, a failed
//! simulation, unwritable output: the message.

pub mod metrics;
pub mod plots;
pub mod report;
pub mod runs;
pub mod timing;

use std::path::PathBuf;

use metrics::RunMetrics;
use runs::{Run, Setup, RUN_NAMES, UNDAMPED_RUN};

/// Default output folder (relative to the current directory).
pub const DEFAULT_OUT: &str = "target/reproduce/shadpey2005";

/// Options of the reproduction.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Output folder.
    pub out: PathBuf,
    /// The command line, for the report.
    pub command: String,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            out: PathBuf::from(DEFAULT_OUT),
            command: "cargo xtask reproduce shadpey2005".to_string(),
        }
    }
}

impl Options {
    /// Parses the arguments after `cargo xtask` (the words `reproduce shadpey2005` are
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
                "reproduce" | "shadpey2005" => {}
                "--out" => o.out = crate::out_folder(it.next())?,
                other => {
                    return Err(format!(
                        "unknown option `{other}` for reproduce shadpey2005 (options: --out DIR)"
                    ))
                }
            }
        }
        Ok(o)
    }
}

/// Median cycle times (µs) of [`timing::cycle_time_us`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleTimes {
    /// The AHIC of `planar3_ahic_orientation`.
    pub planar3_ahic: f64,
    /// The AHIC of `panda_ahic_joint_limits` (posture and joint-limit tasks).
    pub panda_ahic: f64,
    /// The adaptive AHIC on the Panda's wiping task (torque + state rate).
    pub panda_adaptive: f64,
}

/// What the reproduction produced.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The runs of [`RUN_NAMES`], then [`UNDAMPED_RUN`].
    pub runs: Vec<Run>,
    /// Their metrics, in the same order.
    pub metrics: Vec<RunMetrics>,
    /// Cycle times.
    pub cycle_times: CycleTimes,
    /// The `summary.json` written.
    pub summary: serde_json::Value,
    /// Files written.
    pub files: Vec<PathBuf>,
}

impl Outcome {
    /// The metrics of the run `name`.
    pub fn metrics_of(&self, name: &str) -> Option<&RunMetrics> {
        self.runs
            .iter()
            .position(|r| r.name == name)
            .map(|k| &self.metrics[k])
    }
}

use crate::write_output as write;

fn cycle_times(runs: &[Run]) -> Result<CycleTimes, String> {
    let get = |name: &str| {
        runs.iter()
            .find(|r| r.name == name)
            .ok_or(format!("no run {name}"))
    };
    let planar = get("planar3_ahic_orientation")?;
    let c = planar
        .setup
        .ahic(runs::W_E_TRANSLATION)?
        .with_tool_orientation(runs::hold_start_orientation(&planar.setup)?)
        .map_err(|e| e.to_string())?;
    let planar3_ahic = timing::cycle_time_us(planar, c, None)?;
    let panda = get("panda_ahic_joint_limits")?;
    let c = runs::panda_ahic(&panda.setup, true)?;
    let panda_ahic = timing::cycle_time_us(panda, c, None)?;
    let c = runs::panda_ahic(&panda.setup, true)?
        .adaptive(runs::adaptation_gains(&panda.setup.model))
        .map_err(|e| e.to_string())?;
    let qr = c.reference_velocity_offset();
    let panda_adaptive = timing::cycle_time_us(panda, c, Some(qr))?;
    Ok(CycleTimes {
        planar3_ahic,
        panda_ahic,
        panda_adaptive,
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
    // Fail on a model or task file before the first simulation.
    Setup::planar3(false)?;
    Setup::panda()?;
    let mut runs = Vec::new();
    for name in RUN_NAMES.iter().copied().chain([UNDAMPED_RUN]) {
        runs.push(runs::run(name)?);
    }
    let metrics = runs
        .iter()
        .map(metrics::of)
        .collect::<Result<Vec<_>, _>>()?;
    let cycle_times = cycle_times(&runs)?;
    let mut summary_runs = serde_json::Map::new();
    for (run, m) in runs.iter().zip(&metrics) {
        if RUN_NAMES.contains(&run.name) {
            summary_runs.insert(run.name.to_string(), m.json());
        }
    }
    let summary = serde_json::json!({
        "runs": summary_runs,
        "cycle_time_us": {
            "planar3_ahic": cycle_times.planar3_ahic,
            "panda_ahic": cycle_times.panda_ahic,
            "panda_adaptive": cycle_times.panda_adaptive,
        },
    });
    let mut files = Vec::new();
    for run in &runs {
        let mut buf = Vec::new();
        run.log.write_csv(&mut buf).map_err(|e| e.to_string())?;
        write(
            out,
            &format!("{}.csv", run.name),
            &String::from_utf8_lossy(&buf),
            &mut files,
        )?;
    }
    for (name, svg) in plots::figures(&runs)? {
        write(out, &name, &svg, &mut files)?;
    }
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    write(out, "summary.json", &json, &mut files)?;
    let outcome = Outcome {
        runs,
        metrics,
        cycle_times,
        summary,
        files: Vec::new(),
    };
    write(
        out,
        "report.md",
        &report::markdown(options, &outcome),
        &mut files,
    )?;
    Ok(Outcome { files, ..outcome })
}

/// Entry point of `cargo xtask reproduce shadpey2005`.
///
/// # Errors
/// See the module documentation.
pub fn run(args: &[String]) -> Result<(), String> {
    let options = Options::parse(args)?;
    let outcome = reproduce(&options)?;
    crate::print_written(outcome.files.len(), &options.out);
    Ok(())
}
