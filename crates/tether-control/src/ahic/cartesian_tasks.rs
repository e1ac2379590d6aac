//! Cartesian additional tasks of the configuration control (Patel & Shadpey 2005, §4.2 and
//! §5.2.3): the tool orientation held by its own gains, and chosen points on the links kept
//! away from spheres. Each adds `J_cᵀ W_c J_c` and `J_cᵀ W_c (ẍ_c − J̇_c q̇)` to the damped
//! least-squares system.

use nalgebra::{DMatrix, DVector, Isometry3, UnitQuaternion, Vector3, Vector6};
use tether_constrained::orientation_error;
use tether_rbd::{
    frame_classical_acceleration, frame_jacobian, frame_placement, Data, FrameId, Model,
    ReferenceFrame,
};

use super::tasks::positive;
use crate::ControlError;

/// The tool orientation as an additional task: `α_c = K_p e_o(Q_d, Q) − K_v ω` on the angular
/// rows of the tool Jacobian, weight per world axis. With it the tool rows of the main task
/// may leave the rotation untasked (W_e = 0 there) and the orientation is held with gains of
/// its own; `e_o` is [`orientation_error`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolOrientationTask {
    /// Q_d: the desired world orientation of the tool frame.
    pub orientation: UnitQuaternion<f64>,
    /// K_p (1/s², > 0).
    pub kp: f64,
    /// K_v (1/s, > 0).
    pub kv: f64,
    /// W_c per world axis (≥ 0).
    pub weight: Vector3<f64>,
}

impl ToolOrientationTask {
    /// Checks the gains and weights.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] for K_p, K_v ≤ 0 or negative, non-finite weights;
    /// `NonFinite` for the orientation.
    pub fn validate(&self) -> Result<(), ControlError> {
        crate::error::check_finite("tool orientation", self.orientation.coords.as_slice())?;
        positive("orientation K_p", self.kp)?;
        positive("orientation K_v", self.kv)?;
        super::tasks::weights("orientation weight", self.weight.as_slice(), 3)
    }

    /// Adds the task for the tool at `pose` with twist `twist`, bias `bias` (J̇q̇) and
    /// Jacobian `jac` (6 × nv, world-aligned).
    pub(crate) fn accumulate(
        &self,
        (pose, twist, bias): (&Isometry3<f64>, &Vector6<f64>, &Vector6<f64>),
        jac: &DMatrix<f64>,
        a: &mut DMatrix<f64>,
        b: &mut DVector<f64>,
    ) {
        let e = orientation_error(&self.orientation, &pose.rotation);
        let nv = jac.ncols();
        for k in 0..3 {
            let w = self.weight[k];
            if w == 0.0 {
                continue;
            }
            let target = self.kp * e[k] - self.kv * twist[3 + k] - bias[3 + k];
            for i in 0..nv {
                let ji = jac[(3 + k, i)];
                b[i] += w * ji * target;
                for j in 0..nv {
                    a[(i, j)] += w * ji * jac[(3 + k, j)];
                }
            }
        }
    }
}

/// A point fixed on a link: `offset` in the axes of the model frame `frame`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkPoint {
    /// A frame of the model (a link or any frame attached to it).
    pub frame: String,
    /// The point in that frame (m).
    pub offset: Vector3<f64>,
}

/// A sphere of the workspace to keep away from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre (world, m).
    pub center: Vector3<f64>,
    /// Radius (m, > 0).
    pub radius: f64,
}

/// Keeps chosen link points away from spheres (the obstacle avoidance of §4.2 as an
/// inequality task): for a point p and a sphere (c, r) with clearance `d = |p − c| − r` below
/// the influence distance d_0, the task is the distance along `n = (p − c)/|p − c|` with the
/// target `d̈_c = K_p (d_0 − d) − K_v ḋ`, J_c = nᵀ J_p and
/// `J̇_c q̇ = nᵀ J̇_p q̇ + (|ṗ|² − ḋ²)/|p − c|`; outside the influence distance it is no task.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereAvoidance {
    /// The points on the links.
    pub points: Vec<LinkPoint>,
    /// The spheres.
    pub spheres: Vec<Sphere>,
    /// d_0 (m, > 0).
    pub influence: f64,
    /// K_p (1/s², > 0).
    pub kp: f64,
    /// K_v (1/s, > 0).
    pub kv: f64,
    /// W_c (≥ 0), the same for every pair.
    pub weight: f64,
}

/// A sphere-avoidance task with its frames resolved in the model and its buffers.
#[derive(Debug, Clone)]
pub(crate) struct ResolvedSpheres {
    task: SphereAvoidance,
    frames: Vec<FrameId>,
    jac: DMatrix<f64>,
    row: Vec<f64>,
}

impl ResolvedSpheres {
    /// Checks the task and finds its frames in `model`.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] for a radius, d_0, K_p, K_v ≤ 0 or a negative weight;
    /// `NonFinite` for centres and offsets; model errors for an unknown frame.
    pub(crate) fn new(model: &Model, task: SphereAvoidance) -> Result<Self, ControlError> {
        positive("sphere influence distance", task.influence)?;
        positive("sphere K_p", task.kp)?;
        positive("sphere K_v", task.kv)?;
        super::tasks::weights("sphere weight", &[task.weight], 1)?;
        for s in &task.spheres {
            crate::error::check_finite("sphere centre", s.center.as_slice())?;
            positive("sphere radius", s.radius)?;
        }
        let mut frames = Vec::with_capacity(task.points.len());
        for p in &task.points {
            crate::error::check_finite("link point offset", p.offset.as_slice())?;
            frames.push(model.frame_id(&p.frame)?);
        }
        Ok(Self {
            task,
            frames,
            jac: DMatrix::zeros(6, model.nv()),
            row: vec![0.0; model.nv()],
        })
    }

    /// The smallest clearance `|p − c| − r` over the points and spheres at the forward
    /// kinematics in `data` (infinite without pairs).
    pub(crate) fn clearance(&self, model: &Model, data: &Data) -> f64 {
        let mut d = f64::INFINITY;
        for (point, &frame) in self.task.points.iter().zip(&self.frames) {
            let p = frame_placement(model, data, frame) * nalgebra::Point3::from(point.offset);
            for s in &self.task.spheres {
                d = d.min((p.coords - s.center).norm() - s.radius);
            }
        }
        d
    }

    /// Adds the active pairs at `(q, v)`; `data` holds the forward kinematics at q.
    pub(crate) fn accumulate(
        &mut self,
        model: &Model,
        data: &mut Data,
        (q, v, zero): (&[f64], &[f64], &[f64]),
        a: &mut DMatrix<f64>,
        b: &mut DVector<f64>,
    ) -> Result<(), ControlError> {
        let nv = model.nv();
        for (k, &frame) in self.frames.iter().enumerate() {
            let offset = self.task.points[k].offset;
            let p = frame_placement(model, data, frame) * nalgebra::Point3::from(offset);
            let near = self
                .task
                .spheres
                .iter()
                .any(|s| (p.coords - s.center).norm() - s.radius < self.task.influence);
            if !near {
                continue;
            }
            let point = point_kinematics(model, data, (q, v, zero), frame, &offset, &mut self.jac)?;
            for s in &self.task.spheres {
                let Some(pair) = distance_terms(&point, s) else {
                    continue;
                };
                if pair.clearance >= self.task.influence {
                    continue;
                }
                let target = self.task.kp * (self.task.influence - pair.clearance)
                    - self.task.kv * pair.rate;
                let n = pair.normal;
                for j in 0..nv {
                    self.row[j] =
                        n.x * self.jac[(0, j)] + n.y * self.jac[(1, j)] + n.z * self.jac[(2, j)];
                }
                let w = self.task.weight;
                for i in 0..nv {
                    b[i] += w * self.row[i] * (target - pair.bias);
                    for j in 0..nv {
                        a[(i, j)] += w * self.row[i] * self.row[j];
                    }
                }
            }
        }
        Ok(())
    }
}

/// A link point at `(q, v)`: position, velocity and classical bias acceleration (world); its
/// linear Jacobian `J_p = J_lin − [r]× J_ang` in the first three rows of `jac`.
#[derive(Debug, Clone, Copy)]
struct PointKinematics {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    bias: Vector3<f64>,
}

fn point_kinematics(
    model: &Model,
    data: &mut Data,
    (q, v, zero): (&[f64], &[f64], &[f64]),
    frame: FrameId,
    offset: &Vector3<f64>,
    jac: &mut DMatrix<f64>,
) -> Result<PointKinematics, ControlError> {
    let world = ReferenceFrame::LocalWorldAligned;
    let placement = frame_placement(model, data, frame);
    let r = placement.rotation * offset;
    frame_jacobian(model, data, q, frame, world, jac)?;
    let acc = frame_classical_acceleration(model, data, q, v, zero, frame, world)?;
    let mut omega = Vector3::zeros();
    let mut velocity = Vector3::zeros();
    for j in 0..model.nv() {
        let w = Vector3::new(jac[(3, j)], jac[(4, j)], jac[(5, j)]);
        let lin = Vector3::new(jac[(0, j)], jac[(1, j)], jac[(2, j)]) - r.cross(&w);
        jac[(0, j)] = lin.x;
        jac[(1, j)] = lin.y;
        jac[(2, j)] = lin.z;
        omega += w * v[j];
        velocity += lin * v[j];
    }
    let alpha = Vector3::new(acc[3], acc[4], acc[5]);
    let bias =
        Vector3::new(acc[0], acc[1], acc[2]) + alpha.cross(&r) + omega.cross(&omega.cross(&r));
    Ok(PointKinematics {
        position: placement.translation.vector + r,
        velocity,
        bias,
    })
}

/// The clearance d of a point from a sphere, ḋ, the normal n and the bias of d̈
/// (`d̈ = nᵀ J_p q̈ + bias`); `None` at the centre.
#[derive(Debug, Clone, Copy)]
struct DistanceTerms {
    clearance: f64,
    rate: f64,
    normal: Vector3<f64>,
    bias: f64,
}

fn distance_terms(point: &PointKinematics, sphere: &Sphere) -> Option<DistanceTerms> {
    let rel = point.position - sphere.center;
    let rho = rel.norm();
    if rho == 0.0 {
        return None;
    }
    let n = rel / rho;
    let rate = n.dot(&point.velocity);
    Some(DistanceTerms {
        clearance: rho - sphere.radius,
        rate,
        normal: n,
        bias: n.dot(&point.bias) + (point.velocity.norm_squared() - rate * rate) / rho,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// d̈ = nᵀ J_p q̈ + bias against the second difference of d along q(t) = q + v t + ½ a t².
    #[test]
    fn the_distance_acceleration_matches_second_differences() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/panda.urdf");
        let model = Model::from_urdf_file(path).unwrap();
        let mut data = Data::new(&model);
        let frame = model.frame_id("panda_link5").unwrap();
        let offset = Vector3::new(0.05, -0.02, 0.1);
        let sphere = Sphere {
            center: Vector3::new(0.4, 0.3, 0.5),
            radius: 0.1,
        };
        let q = [0.1, -0.6, 0.2, -2.0, 0.3, 1.4, 0.5];
        let v = [0.4, -0.3, 0.5, 0.2, -0.6, 0.3, 0.7];
        let acc = [1.0, -0.5, 0.8, -1.2, 0.4, 0.9, -0.7];
        let zero = [0.0; 7];
        let mut jac = DMatrix::zeros(6, 7);
        let distance = |data: &mut Data, t: f64| {
            let qt: Vec<f64> = (0..7)
                .map(|i| q[i] + v[i] * t + 0.5 * acc[i] * t * t)
                .collect();
            tether_rbd::forward_kinematics(&model, data, &qt, None, None).unwrap();
            let p = frame_placement(&model, data, frame) * nalgebra::Point3::from(offset);
            (p.coords - sphere.center).norm() - sphere.radius
        };
        let h = 1e-4;
        let (dm, d0, dp) = (
            distance(&mut data, -h),
            distance(&mut data, 0.0),
            distance(&mut data, h),
        );
        let numeric = (dp - 2.0 * d0 + dm) / (h * h);
        // point_kinematics reads the placements of the forward kinematics at q.
        distance(&mut data, 0.0);
        let point =
            point_kinematics(&model, &mut data, (&q, &v, &zero), frame, &offset, &mut jac).unwrap();
        let terms = distance_terms(&point, &sphere).unwrap();
        let analytic = terms.bias
            + (0..7)
                .map(|j| {
                    let col = Vector3::new(jac[(0, j)], jac[(1, j)], jac[(2, j)]);
                    terms.normal.dot(&col) * acc[j]
                })
                .sum::<f64>();
        let rate = (dp - dm) / (2.0 * h);
        assert!((terms.clearance - d0).abs() < 1e-14);
        assert!((terms.rate - rate).abs() < 1e-7, "{} {rate}", terms.rate);
        assert!(
            (analytic - numeric).abs() < 1e-5 * (1.0 + numeric.abs()),
            "{analytic} {numeric}"
        );
    }
}
