//! What the analytic derivative hooks of the descriptor model buy on the peg-in-hole task of
//! Tahboub et al. 1991 (Table 1; docs/theory/tahboub1991.md): the open-loop run driven by the
//! feed-forward torque τ_d(t), at Table 3's descriptor tolerances (rtol 1e-8, on q 1e-10,
//! atol 1e-7), with ODASSL on the overdetermined system, GGL with BDF and index 1 + Baumgarte
//! (α = β = 10/s) with BDF, each with the hooks and without them
//! (`tether_dae::problems::WithoutDerivatives`: finite differences). Prints function calls (of
//! them finite-difference columns), Jacobians, steps and the largest `‖Φ‖∞` over the accepted
//! steps and over the 0.01 s outputs.
//!
//! ```sh
//! cargo run --release -p tether-constrained --example tahboub1991_peg_derivatives
//! ```

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3, Vector6};
use tether_constrained::constraints::peg_in_hole;
use tether_constrained::{
    ConstrainedError, ConstraintData, ConstraintStack, DescriptorModel, DescriptorOptions,
    DesiredTrajectory, ReducedOptions, TaskFrame, TaskMotion, TorqueInput,
};
use tether_dae::mechanical::{Baumgarte, GglDae, Index1Ode, OverdeterminedMechanical};
use tether_dae::problems::WithoutDerivatives;
use tether_dae::{
    Bdf, BdfDae, BdfOptions, DaeError, DaeIntegrator, EvalError, MechanicalSystem, Odassl,
    OdasslOptions, OdeIntegrator, Solution, SolverStats, StepProjection,
};
use tether_rbd::{forward_kinematics, frame_placement, Data, Model};

const TOOL: &str = "tool";
/// Table 1: c_v (m/s³), c_ω (rad/s³), D (s).
const C_V: f64 = 0.0012;
const C_OMEGA: f64 = 0.003;
const DURATION: f64 = 10.0;

/// The desired motion of Table 1: along and about the hole axis `T₀` (tool z at t = 0) with
/// `v_t = −c_v (t² − D t)`, `ω_t = −c_ω (t² − D t)`, and the desired contact
/// `(f_t, f_n, f_b, τ_t, τ_n, τ_b) = (0, 0.1, 0.2, 0, 0.01, 0.01)`.
#[derive(Debug, Clone)]
struct PegMotion {
    world_from_tool0: Isometry3<f64>,
    q0: [f64; 6],
}

/// `(x, ẋ, ẍ)` of `x = −c (t³/3 − D t²/2)` on [0, D].
fn profile(c: f64, t: f64) -> (f64, f64, f64) {
    let (t, d) = (t.clamp(0.0, DURATION), DURATION);
    (
        -c * (t * t * t / 3.0 - d * t * t / 2.0),
        -c * (t * t - d * t),
        -c * (2.0 * t - d),
    )
}

impl TaskMotion for PegMotion {
    fn duration(&self) -> f64 {
        DURATION
    }
    fn tool_motion(&self, t: f64) -> (Isometry3<f64>, Vector6<f64>, Vector6<f64>) {
        let a = self.world_from_tool0.rotation * Vector3::z();
        let ((s, vt, dvt), (th, wt, dwt)) = (profile(C_V, t), profile(C_OMEGA, t));
        let p = self.world_from_tool0.translation.vector + a * s;
        let r = UnitQuaternion::from_axis_angle(&Unit::new_unchecked(a), th)
            * self.world_from_tool0.rotation;
        let twist =
            |l: f64, w: f64| Vector6::new(a.x * l, a.y * l, a.z * l, a.x * w, a.y * w, a.z * w);
        (
            Isometry3::from_parts(Translation3::from(p), r),
            twist(vt, wt),
            twist(dvt, dwt),
        )
    }
    fn desired_unknowns(&self, t: f64) -> Vector6<f64> {
        let mut z = self.wrench_in_task();
        (z[0], z[3]) = (profile(C_V, t).2, profile(C_OMEGA, t).2);
        z
    }
    fn wrench_in_task(&self) -> Vector6<f64> {
        Vector6::new(0.0, 0.1, 0.2, 0.0, 0.01, 0.01)
    }
    fn task_frame(&self) -> TaskFrame {
        TaskFrame::peg_in_hole()
    }
    fn start_guess(&self) -> [f64; 6] {
        self.q0
    }
}

/// Records the largest `‖Φ‖∞` at the accepted steps; changes nothing.
struct PhiMonitor {
    model: Arc<Model>,
    stack: Arc<ConstraintStack>,
    data: Data,
    out: ConstraintData,
    max: f64,
}

impl PhiMonitor {
    fn phi(&mut self, t: f64, q: &[f64]) -> Result<f64, ConstrainedError> {
        let zero = [0.0; 6];
        let c = self
            .stack
            .evaluate(&self.model, &mut self.data, &mut self.out, t, q, &zero)?;
        Ok(c.residual().amax())
    }
}

impl StepProjection for PhiMonitor {
    fn project(&mut self, t: f64, y: &mut [f64], _: &mut SolverStats) -> Result<(), DaeError> {
        let phi = self.phi(t, &y[..6]).map_err(|e| DaeError::Callback {
            callback: "PhiMonitor",
            t,
            source: EvalError::from_source(e),
        })?;
        self.max = self.max.max(phi);
        Ok(())
    }
}

fn options(n: usize, suppress_algebraic: bool) -> BdfOptions {
    let mut rtol = vec![1e-8; n];
    rtol[..6].fill(1e-10);
    BdfOptions {
        rtol: 1e-8,
        atol: 1e-7,
        atol_vec: Some(vec![1e-7; n]),
        rtol_vec: Some(rtol),
        suppress_algebraic,
        max_steps: 20_000,
        ..Default::default()
    }
}

/// Runs the three formulations on `system` (fresh copies), returns one line per formulation.
fn runs<S: MechanicalSystem + Clone>(
    system: &S,
    y0: &[f64],
    monitor: &mut PhiMonitor,
) -> Result<Vec<(&'static str, Solution, f64)>, DaeError> {
    let t_out: Vec<f64> = (1..=1000).map(|k| k as f64 * 0.01).collect();
    let (q0, v0) = (&y0[..6], &y0[6..12]);
    let mut lines = Vec::new();

    let mut problem = OverdeterminedMechanical::new(system.clone());
    let (mut y, mut yp) = (vec![0.0; 12], vec![0.0; 12]);
    problem.consistent_derivative(0.0, q0, v0, &mut y, &mut yp)?;
    let odassl_options = OdasslOptions {
        bdf: options(12, false),
        project_output: true,
        ..Default::default()
    };
    monitor.max = 0.0;
    let sol = Odassl::new(odassl_options)?
        .solve_with_projection(&mut problem, 0.0, &y, &yp, &t_out, monitor)
        .map_err(|f| f.error)?;
    lines.push(("odassl", sol, monitor.max));

    let m = system.m();
    let mut problem = GglDae::new(system.clone());
    let dim = 12 + 2 * m;
    let (mut y, mut yp) = (vec![0.0; dim], vec![0.0; dim]);
    problem.consistent_derivative(0.0, q0, v0, &mut y, &mut yp)?;
    let ggl_options = BdfOptions {
        variable_index: Some(problem.variable_index()),
        ..options(dim, true)
    };
    monitor.max = 0.0;
    let sol = BdfDae::new(ggl_options)?
        .solve_with_projection(&mut problem, 0.0, &y, &yp, &t_out, monitor)
        .map_err(|f| f.error)?;
    lines.push(("ggl", sol, monitor.max));

    let baumgarte = Baumgarte {
        alpha: 10.0,
        beta: 10.0,
    };
    let mut problem = Index1Ode::with_baumgarte(system.clone(), baumgarte)?;
    monitor.max = 0.0;
    let sol = Bdf::new(options(12, false))?
        .solve_with_projection(&mut problem, 0.0, y0, &t_out, monitor)
        .map_err(|f| f.error)?;
    lines.push(("index-1 + Baumgarte", sol, monitor.max));
    Ok(lines)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/puma560.urdf");
    let model = Arc::new(Model::from_urdf_file(path)?);
    let q0 = [0.0, 0.5, -3.3, 0.0, 2.8 - std::f64::consts::FRAC_PI_2, 0.0];
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &q0, None, None)?;
    let world_from_tool0 = frame_placement(&model, &data, model.frame_id(TOOL)?);
    let r =
        world_from_tool0.rotation.to_rotation_matrix() * TaskFrame::peg_in_hole().frame_from_task();
    let hole = Isometry3::from_parts(
        world_from_tool0.translation,
        UnitQuaternion::from_rotation_matrix(&r),
    );
    let mut stack = ConstraintStack::new(&model);
    stack.extend(
        &model,
        peg_in_hole(TOOL, &hole, Vector3::x(), Vector3::y())?,
    )?;
    let stack = Arc::new(stack);
    let motion = PegMotion {
        world_from_tool0,
        q0,
    };
    let mut input = DesiredTrajectory::with_options(
        Arc::clone(&model),
        TOOL,
        motion,
        ReducedOptions::default(),
    )?;
    let start = input.state(0.0)?;
    let y0: Vec<f64> = start.q.iter().chain(start.v.iter()).copied().collect();
    assert!(input.has_derivatives());
    let descriptor = DescriptorModel::new(
        Arc::clone(&model),
        Arc::clone(&stack),
        DescriptorOptions::default(),
    )?;
    let system = descriptor.system(input);
    let mut monitor = PhiMonitor {
        model: Arc::clone(&model),
        data: Data::new(&model),
        out: stack.data(),
        stack,
        max: 0.0,
    };
    println!("| formulation | hooks | function calls (fd) | Jacobians | steps | ‖Φ‖∞ steps | ‖Φ‖∞ outputs |");
    println!("|---|---|---|---|---|---|---|");
    let with = runs(&system, &y0, &mut monitor)?;
    let without = runs(&WithoutDerivatives(system), &y0, &mut monitor)?;
    for (hooks, lines) in [("analytic", with), ("finite differences", without)] {
        for (name, sol, phi_steps) in lines {
            let mut phi_out: f64 = 0.0;
            for k in 0..sol.len() {
                phi_out = phi_out.max(monitor.phi(sol.t[k], &sol.state(k)[..6])?);
            }
            let s = &sol.stats;
            println!(
                "| {name} | {hooks} | {} ({}) | {} | {} | {phi_steps:.2e} | {phi_out:.2e} |",
                s.f_evals, s.fd_evals, s.jac_evals, s.steps
            );
        }
    }
    Ok(())
}
