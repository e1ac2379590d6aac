//! The cost of one control cycle: [`Controller::torque`] (and, for the adaptive controller,
//! [`Controller::state_rate`] at the same input, which the controller serves from the same
//! evaluation) timed in batches at states taken from a run's log.
//!
//! Method: [`STATES`] states evenly spread over the log (t, q, q̇, contact wrench; the
//! adaptive controller's state with q̇_r = q̇ and â = â(0)); a warm-up of one batch, then
//! [`BATCHES`] batches of [`CALLS`] cycles, each cycle on the next state; the figure is the
//! median over the batches of the batch time divided by [`CALLS`].

use std::hint::black_box;
use std::time::Instant;

use nalgebra::Vector6;
use tether_control::{Controller, Measurement};

use super::metrics::column;
use super::runs::{joint_names, Run};

/// States the cycles run through.
pub const STATES: usize = 64;
/// Timed batches.
pub const BATCHES: usize = 11;
/// Cycles per batch.
pub const CALLS: usize = 2000;

/// One measured state.
struct State {
    t: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    wrench: Vector6<f64>,
    x: Vec<f64>,
}

fn states<C: Controller>(
    run: &Run,
    controller: &C,
    reference_velocity: Option<usize>,
) -> Result<Vec<State>, String> {
    let log = &run.log;
    let names = joint_names(&run.setup.model);
    let q: Vec<Vec<f64>> = names
        .iter()
        .map(|j| column(log, &format!("q_{j}")))
        .collect::<Result<_, _>>()?;
    let v: Vec<Vec<f64>> = names
        .iter()
        .map(|j| column(log, &format!("v_{j}")))
        .collect::<Result<_, _>>()?;
    let w: Vec<Vec<f64>> = ["fx", "fy", "fz", "mx", "my", "mz"]
        .iter()
        .map(|c| column(log, c))
        .collect::<Result<_, _>>()?;
    let mut x0 = vec![0.0; controller.state_dim()];
    controller.initial_state(&mut x0);
    let n = log.len();
    Ok((0..STATES)
        .map(|i| {
            let k = i * (n - 1) / (STATES - 1).max(1);
            let vk: Vec<f64> = v.iter().map(|c| c[k]).collect();
            let mut x = x0.clone();
            if let Some(qr) = reference_velocity {
                x[qr..qr + vk.len()].copy_from_slice(&vk);
            }
            State {
                t: log.t[k],
                q: q.iter().map(|c| c[k]).collect(),
                v: vk,
                wrench: Vector6::from_fn(|r, _| w[r][k]),
                x,
            }
        })
        .collect())
}

/// The median time of one cycle (µs) of `controller` at states of `run`. For an adaptive
/// controller `reference_velocity` is the offset of q̇_r in its state, and the cycle adds
/// `state_rate`.
///
/// # Errors
/// Missing columns; a controller error.
pub fn cycle_time_us<C: Controller>(
    run: &Run,
    mut controller: C,
    reference_velocity: Option<usize>,
) -> Result<f64, String> {
    let states = states(run, &controller, reference_velocity)?;
    let with_rate = reference_velocity.is_some();
    let nv = controller.nv();
    let mut tau = vec![0.0; nv];
    let mut dx = vec![0.0; controller.state_dim()];
    let mut k = 0;
    let mut batch = |c: &mut C| -> Result<f64, String> {
        let start = Instant::now();
        for _ in 0..CALLS {
            let s = &states[k % STATES];
            k += 1;
            let m = Measurement {
                q: &s.q,
                v: &s.v,
                lambda: None,
                wrench: Some(&s.wrench),
            };
            c.torque(s.t, black_box(&m), &s.x, &mut tau)
                .map_err(|e| e.to_string())?;
            if with_rate {
                c.state_rate(s.t, &m, &s.x, &mut dx)
                    .map_err(|e| e.to_string())?;
            }
            black_box(&tau);
            black_box(&dx);
        }
        Ok(start.elapsed().as_secs_f64() / CALLS as f64 * 1e6)
    };
    batch(&mut controller)?;
    let mut times = (0..BATCHES)
        .map(|_| batch(&mut controller))
        .collect::<Result<Vec<f64>, String>>()?;
    times.sort_by(f64::total_cmp);
    Ok(times[BATCHES / 2])
}
