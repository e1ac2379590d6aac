//! `cargo xtask bench rbd [--json]`: median time per call of the tether-rbd algorithms on every
//! bundled model, as a table or as JSON `{"MODEL": {"ALGORITHM": ns_per_call}}`.
//!
//! Method (the same as `scripts/bench_pinocchio.cpp`, so the two can be read side by side):
//! - 64 states from splitmix64 seeded with `SEED`, drawn in the order q, v, a, τ per state,
//!   `nv` numbers each: angles `π u`, `v = 2u`, `a = 5u`, `τ = 10u`, `u` uniform in [−1, 1); a
//!   1-DOF joint takes its angle as `q`, a free flyer takes its six as the translation and the
//!   rotation vector `θ` of its quaternion `(sin(|θ|/2) θ/|θ|, cos(|θ|/2))` (see [`configuration`]);
//! - the calls cycle through the states; a warm-up of `WARMUP`; the batch length is the smallest
//!   power of two whose batch lasts at least `MIN_BATCH`; `BATCHES` batches;
//! - the result is the median over batches of (batch time / calls), results through
//!   `std::hint::black_box`.
//!
//! Models are read from `CARGO_MANIFEST_DIR/../models` (the workspace's `models/`);
//! `TETHER_BENCH_MODELS` and `TETHER_BENCH_ALGORITHMS` (names separated by spaces or commas)
//! restrict the run to some models and algorithms. Run it from a
//! release build (`cargo xtask` is aliased to one, or `cargo run --release -p xtask -- bench rbd`):
//! debug timings are meaningless.

use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use tether_control::SplitMix64;
use tether_rbd::{
    aba, aba_derivatives, coriolis_matrix, crba, forward_kinematics, frame_classical_acceleration,
    frame_jacobian, gravity_torques, joint_torque_regressor, nonlinear_effects, rnea,
    rnea_derivatives, BodyId, Data, FrameId, JointKind, Model, ReferenceFrame,
};

/// Bundled models, the end-effector frame used for the frame algorithms, and whether the model
/// is loaded with a free-flyer root ([`Model::from_urdf_file_with_free_flyer`]).
const MODELS: [(&str, &str, bool); 7] = [
    ("puma560", "flange", false),
    ("planar2", "tip", false),
    ("planar3", "tip", false),
    ("panda", "ee", false),
    ("humanoid", "l_palm", true),
    ("binary_tree384", "tip", false),
    ("chain384", "tip", false),
];
/// Algorithms in table order.
const ALGORITHMS: [&str; 12] = [
    "rnea",
    "crba",
    "aba",
    "nonlinear_effects",
    "gravity",
    "forward_kinematics",
    "frame_jacobian",
    "frame_classical_acceleration",
    "coriolis_matrix",
    "joint_torque_regressor",
    "rnea_derivatives",
    "aba_derivatives",
];
const STATES: usize = 64;
const SEED: u64 = 42;
const WARMUP: Duration = Duration::from_millis(200);
const MIN_BATCH: Duration = Duration::from_micros(200);
const BATCHES: usize = 201;

/// Uniform in [−1, 1) from splitmix64 (Steele, Lea & Flood 2014), the generator of the C++
/// side as well.
fn symmetric(rng: &mut SplitMix64) -> f64 {
    rng.uniform() * 2.0 - 1.0
}

/// One seeded state.
struct State {
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    tau: Vec<f64>,
}

/// The configuration of `model` from one number per degree of freedom (in `v` order): the angle
/// (or length) of a 1-DOF joint; for a free flyer its translation and the rotation vector of its
/// quaternion. Mimic joints have no coordinates of their own.
fn configuration(model: &Model, angles: &[f64]) -> Vec<f64> {
    let mut q = vec![0.0; model.nq()];
    for b in (1..=model.nbodies()).map(BodyId) {
        if model.mimic(b).is_some() {
            continue;
        }
        let (iq, iv) = (model.idx_q(b), model.idx_v(b));
        if *model.joint_kind(b) == JointKind::FreeFlyer {
            q[iq..iq + 3].copy_from_slice(&angles[iv..iv + 3]);
            let t = &angles[iv + 3..iv + 6];
            let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
            let s = if n > 0.0 { (0.5 * n).sin() / n } else { 0.5 };
            q[iq + 3..iq + 7].copy_from_slice(&[t[0] * s, t[1] * s, t[2] * s, (0.5 * n).cos()]);
        } else {
            q[iq] = angles[iv];
        }
    }
    q
}

fn seeded_states(model: &Model) -> Vec<State> {
    let nv = model.nv();
    let mut rng = SplitMix64(SEED);
    let mut draw =
        |scale: f64| -> Vec<f64> { (0..nv).map(|_| scale * symmetric(&mut rng)).collect() };
    (0..STATES)
        .map(|_| State {
            q: configuration(model, &draw(std::f64::consts::PI)),
            v: draw(2.0),
            a: draw(5.0),
            tau: draw(10.0),
        })
        .collect()
}

/// Median ns per call of `call(state index)`.
fn median_ns(mut call: impl FnMut(usize)) -> f64 {
    let mut k = 0usize;
    let mut next = || {
        k += 1;
        k % STATES
    };
    let warm = Instant::now();
    while warm.elapsed() < WARMUP {
        for _ in 0..64 {
            call(next());
        }
    }
    let mut batch = 1usize;
    loop {
        let t0 = Instant::now();
        for _ in 0..batch {
            call(next());
        }
        if t0.elapsed() >= MIN_BATCH {
            break;
        }
        batch *= 2;
    }
    let mut per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..batch {
                call(next());
            }
            t0.elapsed().as_secs_f64() * 1e9 / batch as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    per_call[BATCHES / 2]
}

/// The workspace's `models/` directory.
fn models_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("models")
}

/// Times every algorithm on one model.
fn bench_model(model: &Model, frame: FrameId) -> Result<BTreeMap<&'static str, f64>, String> {
    let states = seeded_states(model);
    let mut data = Data::new(model);
    let mut jac = nalgebra::DMatrix::zeros(6, model.nv());
    let lwa = ReferenceFrame::LocalWorldAligned;
    // One checked call of each algorithm, so the timed closures may unwrap without hiding errors.
    let s = &states[0];
    let err = |e: tether_rbd::RbdError| format!("model {}: {e}", model.name());
    rnea(model, &mut data, &s.q, &s.v, &s.a).map_err(err)?;
    aba(model, &mut data, &s.q, &s.v, &s.tau).map_err(err)?;
    frame_jacobian(model, &mut data, &s.q, frame, lwa, &mut jac).map_err(err)?;
    frame_classical_acceleration(model, &mut data, &s.q, &s.v, &s.a, frame, lwa).map_err(err)?;
    rnea_derivatives(model, &mut data, &s.q, &s.v, &s.a).map_err(err)?;
    aba_derivatives(model, &mut data, &s.q, &s.v, &s.tau).map_err(err)?;
    // The same line as the C++ side prints: equal values mean equal models and states.
    let tau0 = rnea(model, &mut data, &s.q, &s.v, &s.a).map_err(err)?[0];
    eprintln!(
        "{}: nq {} nv {}, rnea(state 0)[0] = {tau0:.12e}",
        model.name(),
        model.nq(),
        model.nv()
    );
    let mut out = BTreeMap::new();
    // `TETHER_BENCH_ALGORITHMS="crba aba"` times a subset.
    let only = std::env::var("TETHER_BENCH_ALGORITHMS").ok();
    for name in ALGORITHMS
        .into_iter()
        .filter(|a| listed(only.as_deref(), a))
    {
        let d = &mut data;
        let st = &states;
        let ns = match name {
            "rnea" => median_ns(|i| {
                black_box(rnea(model, d, &st[i].q, &st[i].v, &st[i].a).unwrap()[0]);
            }),
            "crba" => median_ns(|i| {
                black_box(crba(model, d, &st[i].q).unwrap()[(0, 0)]);
            }),
            "aba" => median_ns(|i| {
                black_box(aba(model, d, &st[i].q, &st[i].v, &st[i].tau).unwrap()[0]);
            }),
            "nonlinear_effects" => median_ns(|i| {
                black_box(nonlinear_effects(model, d, &st[i].q, &st[i].v).unwrap()[0]);
            }),
            "gravity" => median_ns(|i| {
                black_box(gravity_torques(model, d, &st[i].q).unwrap()[0]);
            }),
            "forward_kinematics" => median_ns(|i| {
                forward_kinematics(model, d, &st[i].q, Some(&st[i].v), Some(&st[i].a)).unwrap();
                black_box(&*d);
            }),
            "frame_jacobian" => median_ns(|i| {
                frame_jacobian(model, d, &st[i].q, frame, lwa, &mut jac).unwrap();
                black_box(&jac);
            }),
            "frame_classical_acceleration" => median_ns(|i| {
                let s = &st[i];
                black_box(
                    frame_classical_acceleration(model, d, &s.q, &s.v, &s.a, frame, lwa).unwrap(),
                );
            }),
            "coriolis_matrix" => median_ns(|i| {
                black_box(coriolis_matrix(model, d, &st[i].q, &st[i].v).unwrap()[(0, 0)]);
            }),
            "joint_torque_regressor" => median_ns(|i| {
                let s = &st[i];
                black_box(joint_torque_regressor(model, d, &s.q, &s.v, &s.a).unwrap()[(0, 0)]);
            }),
            "rnea_derivatives" => median_ns(|i| {
                let s = &st[i];
                let (dq, dv) = rnea_derivatives(model, d, &s.q, &s.v, &s.a).unwrap();
                black_box((dq[(0, 0)], dv[(0, 0)]));
            }),
            "aba_derivatives" => median_ns(|i| {
                let s = &st[i];
                let (dq, dv, minv) = aba_derivatives(model, d, &s.q, &s.v, &s.tau).unwrap();
                black_box((dq[(0, 0)], dv[(0, 0)], minv[(0, 0)]));
            }),
            other => return Err(format!("unknown algorithm {other}")),
        };
        out.insert(name, ns);
    }
    Ok(out)
}

/// Loads one bundled model (with a free-flyer root if `free_flyer`) and its end-effector frame.
fn load(name: &str, frame_name: &str, free_flyer: bool) -> Result<(Model, FrameId), String> {
    let path = models_dir().join(format!("{name}.urdf"));
    let model = if free_flyer {
        Model::from_urdf_file_with_free_flyer(&path)
    } else {
        Model::from_urdf_file(&path)
    }
    .map_err(|e| format!("{}: {e}", path.display()))?;
    let frame = model
        .frame_id(frame_name)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((model, frame))
}

/// Entry point of `cargo xtask bench rbd [--json]`. A model that fails to load or to run is
/// reported on stderr, the others are still timed, and the command then fails.
pub fn run(json: bool) -> Result<(), String> {
    let mut results: BTreeMap<&str, BTreeMap<&str, f64>> = BTreeMap::new();
    let mut failures = Vec::new();
    // `TETHER_BENCH_MODELS="humanoid chain384"` times a subset.
    let only = std::env::var("TETHER_BENCH_MODELS").ok();
    for (name, frame_name, free_flyer) in
        MODELS.into_iter().filter(|m| listed(only.as_deref(), m.0))
    {
        let timed = load(name, frame_name, free_flyer)
            .and_then(|(model, frame)| bench_model(&model, frame));
        match timed {
            Ok(r) => {
                results.insert(name, r);
            }
            Err(e) => {
                eprintln!("error: {e}");
                failures.push(name);
            }
        }
    }
    print_results(&results, json)?;
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("models not timed: {failures:?}"))
    }
}

/// Whether `name` is in `list` (names separated by spaces or commas); no list: every name.
fn listed(list: Option<&str>, name: &str) -> bool {
    list.is_none_or(|list| list.split([' ', ',']).any(|n| n == name))
}

fn print_results(results: &BTreeMap<&str, BTreeMap<&str, f64>>, json: bool) -> Result<(), String> {
    if json {
        let text = serde_json::to_string_pretty(results).map_err(|e| e.to_string())?;
        println!("{text}");
        return Ok(());
    }
    print!("{:<30}", "median ns per call");
    for name in results.keys() {
        print!("{name:>12}");
    }
    println!();
    for algorithm in ALGORITHMS {
        if results.values().all(|r| !r.contains_key(algorithm)) {
            continue;
        }
        print!("{algorithm:<30}");
        for r in results.values() {
            match r.get(algorithm) {
                Some(ns) => print!("{ns:>12.1}"),
                None => print!("{:>12}", "-"),
            }
        }
        println!();
    }
    Ok(())
}
