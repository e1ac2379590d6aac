//! The task frame of Tahboub & Müller (Tahboub et al. 1991, eqs. (19)–(24)): the world rotation of
//! the axes (T, N, B) at the tool point, its angular velocity, and which of its six axes carry
//! motion and which carry force.
//!
//! Generic geometry, kept here: [`TaskFrame::new`] takes any axes and roles;
//! [`TaskFrame::peg_in_hole`] (a peg along the tool z axis, free along and about it) and
//! [`TaskFrame::helix_machining`] (a tool at a given tilt in the Frenet frame of a curve, free
//! along T and about T, B) are the two classes of contact the paper studies, with no task values
//! beyond the tilt argument; [`Helix`] is the curve of its eq. (8) for any radius and pitch. The
//! paper's task values (Tables 1–2) are scenarios (`xtask::scenarios::tahboub1991`).
//!
//! The task frame is rigidly attached to the tool's orientation, `R_t = R_tool · R_ft` with a
//! constant `R_ft` (`frame_from_task`: columns T, N, B in tool coordinates). For the peg
//! (T = tool z, N = tool x, B = tool y; "N and B rotate with the tool about T") and for the
//! machining task (tool orientation constant in the Frenet frame) this is exactly the paper's
//! frame. The six axes are ordered `(lin T, lin N, lin B, ang T, ang N, ang B)`, `R6 =
//! blockdiag(R_t, R_t)`, `S_free`/`S_force` select the motion and force axes.
//!
//! Frame motion (the general form of docs/theory/tahboub1991.md). The frame turns with the free
//! part of the tool's angular velocity, `ω_f = Ω_free = R_t S S ᵀR_tᵀ Ω` over the free angular axes
//! (the locked rotations are zero on the constraint manifold). With the free velocity
//! `z_vel = S_freeᵀ R6ᵀ [V; Ω]` the tool acceleration is
//!
//! ```text
//! Ẍ = R6 S_free ż_vel + a_frame,   a_frame = [ω_f × V_free; ω_f × Ω_free] = [Ω_free × V_free; 0]
//! ```
//!
//! which for the machining task is `v_t ω_b N` (T22–T24: `V̇ = v̇_t T + v_t ω_b N`) and for the
//! peg vanishes (`Ω_free ∥ V_free ∥ T`). `a_frame` belongs with the CLASSICAL bias J̇q̇.

use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

use crate::ConstrainedError;

/// What a task-frame axis carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxisRole {
    /// The tool moves freely along/about the axis; its acceleration is an unknown (or desired).
    Motion,
    /// The environment locks the axis; the contact force/moment along it is an unknown.
    Force,
}

/// A task frame attached to the tool: `R_t = R_tool · frame_from_task`, with a role per axis.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskFrame {
    frame_from_task: Rotation3<f64>,
    roles: [AxisRole; 6],
}

impl TaskFrame {
    /// A task frame whose axes T, N, B are the columns of `frame_from_task` (tool coordinates).
    /// `roles` in the order `(lin T, lin N, lin B, ang T, ang N, ang B)`.
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] if `frame_from_task` is not a proper rotation
    /// (orthonormality error above 1e-9 or determinant −1).
    pub fn new(
        frame_from_task: Matrix3<f64>,
        roles: [AxisRole; 6],
    ) -> Result<Self, ConstrainedError> {
        let err = (frame_from_task.transpose() * frame_from_task - Matrix3::identity()).norm();
        if !(err < 1e-9 && frame_from_task.determinant() > 0.0) {
            return Err(ConstrainedError::InvalidConstraint {
                name: "task frame".to_string(),
                reason: format!(
                    "axes are not a proper rotation (‖RᵀR − I‖ = {err:e}, det = {})",
                    frame_from_task.determinant()
                ),
            });
        }
        Ok(Self {
            frame_from_task: Rotation3::from_matrix_unchecked(frame_from_task),
            roles,
        })
    }

    /// Tahboub et al. 1991, benchmark task 1: T = tool z, N = tool x, B = tool y; free v_t, ω_t;
    /// force f_n, f_b, τ_n, τ_b.
    pub fn peg_in_hole() -> Self {
        use AxisRole::{Force, Motion};
        Self {
            frame_from_task: Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
                Vector3::z(),
                Vector3::x(),
                Vector3::y(),
            ])),
            roles: [Motion, Force, Force, Motion, Force, Force],
        }
    }

    /// Tahboub et al. 1991, benchmark task 2 (eqs. (22)–(24)): tool x = T, tool y = −cos β N + sin
    /// β B, tool z = −sin β N − cos β B; free v_t, ω_t, ω_b; force f_n, f_b, τ_n.
    pub fn helix_machining(tilt: f64) -> Self {
        use AxisRole::{Force, Motion};
        let (s, c) = tilt.sin_cos();
        // Rows of frame_from_task are the tool axes in task coordinates (T, N, B).
        let task_from_frame_cols = [
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, -c, s),
            Vector3::new(0.0, -s, -c),
        ];
        let task_from_frame = Matrix3::from_columns(&task_from_frame_cols);
        Self {
            frame_from_task: Rotation3::from_matrix_unchecked(task_from_frame.transpose()),
            roles: [Motion, Force, Force, Motion, Force, Motion],
        }
    }

    /// `R_ft`: the task axes T, N, B (columns) in tool-frame coordinates.
    pub fn frame_from_task(&self) -> &Rotation3<f64> {
        &self.frame_from_task
    }

    /// The role of each axis, `(lin T, lin N, lin B, ang T, ang N, ang B)`.
    pub fn roles(&self) -> &[AxisRole; 6] {
        &self.roles
    }

    /// `R_t = R_tool · R_ft`: columns T, N, B in world coordinates.
    pub fn world_rotation(&self, world_from_tool: &Rotation3<f64>) -> Rotation3<f64> {
        world_from_tool * self.frame_from_task
    }

    /// The free part of a world-aligned twist, `R6 S_free S_freeᵀ R6ᵀ [V; Ω]`.
    pub fn free_part(
        &self,
        world_from_task: &Rotation3<f64>,
        twist: &Vector6<f64>,
    ) -> Vector6<f64> {
        let mut out = Vector6::zeros();
        for block in 0..2 {
            let v: Vector3<f64> = twist.fixed_rows::<3>(3 * block).into_owned();
            let local = world_from_task.inverse_transform_vector(&v);
            let mut kept = Vector3::zeros();
            for k in 0..3 {
                if self.roles[3 * block + k] == AxisRole::Motion {
                    kept[k] = local[k];
                }
            }
            out.fixed_rows_mut::<3>(3 * block)
                .copy_from(&(world_from_task * kept));
        }
        out
    }

    /// The frame's angular velocity `ω_f = Ω_free` (world coordinates).
    pub fn angular_velocity(
        &self,
        world_from_task: &Rotation3<f64>,
        twist: &Vector6<f64>,
    ) -> Vector3<f64> {
        self.free_part(world_from_task, twist)
            .fixed_rows::<3>(3)
            .into_owned()
    }

    /// The moving-frame acceleration `a_frame = [Ω_free × V_free; 0]` (world-aligned, classical).
    pub fn frame_acceleration(
        &self,
        world_from_task: &Rotation3<f64>,
        twist: &Vector6<f64>,
    ) -> Vector6<f64> {
        let free = self.free_part(world_from_task, twist);
        let v: Vector3<f64> = free.fixed_rows::<3>(0).into_owned();
        let w: Vector3<f64> = free.fixed_rows::<3>(3).into_owned();
        let a = w.cross(&v);
        Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0)
    }

    /// The derivative of [`Self::free_part`] when the frame turns with the angular velocity
    /// `omega` (world; `∂R_t = [ω]× R_t`) and the twist changes by `d_twist`:
    /// `ω ⊗ P x + P (dx − ω ⊗ x)` with `P = R6 S_free S_freeᵀ R6ᵀ` and `ω ⊗` the rotation of
    /// both 3-blocks (from `∂P = [ω]× P − P [ω]×` per block).
    pub fn free_part_derivative(
        &self,
        world_from_task: &Rotation3<f64>,
        twist: &Vector6<f64>,
        d_twist: &Vector6<f64>,
        omega: &Vector3<f64>,
    ) -> Vector6<f64> {
        let turned = self.free_part(world_from_task, twist);
        let moved = self.free_part(world_from_task, &(d_twist - rotate_blocks(omega, twist)));
        rotate_blocks(omega, &turned) + moved
    }

    /// The derivative of [`Self::frame_acceleration`] from the free part `free` of the twist
    /// and its derivative `d_free` ([`Self::free_part_derivative`]):
    /// `[∂Ω_free × V_free + Ω_free × ∂V_free; 0]`.
    pub fn frame_acceleration_derivative(
        free: &Vector6<f64>,
        d_free: &Vector6<f64>,
    ) -> Vector6<f64> {
        let (v, w) = (free.fixed_rows::<3>(0), free.fixed_rows::<3>(3));
        let (dv, dw) = (d_free.fixed_rows::<3>(0), d_free.fixed_rows::<3>(3));
        let a = dw.cross(&v) + w.cross(&dv);
        Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0)
    }

    /// The world-aligned 6-vector of task-frame axis `k` (`R6 e_k`).
    pub fn world_axis(&self, world_from_task: &Rotation3<f64>, k: usize) -> Vector6<f64> {
        let col: Vector3<f64> = world_from_task.matrix().column(k % 3).into_owned();
        if k < 3 {
            Vector6::new(col.x, col.y, col.z, 0.0, 0.0, 0.0)
        } else {
            Vector6::new(0.0, 0.0, 0.0, col.x, col.y, col.z)
        }
    }

    /// A world-aligned twist or wrench `[a; b]` in task coordinates `R6ᵀ [a; b]`.
    pub fn to_task(&self, world_from_task: &Rotation3<f64>, x: &Vector6<f64>) -> Vector6<f64> {
        let a = world_from_task.inverse_transform_vector(&x.fixed_rows::<3>(0).into_owned());
        let b = world_from_task.inverse_transform_vector(&x.fixed_rows::<3>(3).into_owned());
        Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
    }

    /// Task coordinates to world-aligned, `R6 x`.
    pub fn to_world(&self, world_from_task: &Rotation3<f64>, x: &Vector6<f64>) -> Vector6<f64> {
        let a = world_from_task * x.fixed_rows::<3>(0).into_owned();
        let b = world_from_task * x.fixed_rows::<3>(3).into_owned();
        Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
    }
}

/// `ω ⊗ x = [ω × x_lin; ω × x_ang]`: the change of a world-aligned 6-vector fixed in a frame
/// that turns with `ω`.
pub(crate) fn rotate_blocks(omega: &Vector3<f64>, x: &Vector6<f64>) -> Vector6<f64> {
    let a = omega.cross(&x.fixed_rows::<3>(0));
    let b = omega.cross(&x.fixed_rows::<3>(3));
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// The helix `r(l) = (a cos l, a sin l, c l)` of Tahboub et al. 1991, eq. (8), and its Frenet
/// frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helix {
    /// Radius `a` (m).
    pub radius: f64,
    /// Pitch `c` (m/rad).
    pub pitch: f64,
}

impl Helix {
    /// `L = √(a² + c²)`, the arc length per radian of l.
    pub fn speed_factor(&self) -> f64 {
        self.radius.hypot(self.pitch)
    }
    /// Curvature `κ = a / L²`.
    pub fn curvature(&self) -> f64 {
        self.radius / self.speed_factor().powi(2)
    }
    /// Torsion `c / L²`.
    pub fn torsion(&self) -> f64 {
        self.pitch / self.speed_factor().powi(2)
    }
    /// The point `r(l)`.
    pub fn point(&self, l: f64) -> Vector3<f64> {
        Vector3::new(self.radius * l.cos(), self.radius * l.sin(), self.pitch * l)
    }
    /// The Frenet frame `[T N B]` (columns) at `l`: `T = (−a sin l, a cos l, c)/L`,
    /// `N = −(cos l, sin l, 0)`, `B = T × N`.
    pub fn frenet(&self, l: f64) -> Rotation3<f64> {
        let len = self.speed_factor();
        let t = Vector3::new(-self.radius * l.sin(), self.radius * l.cos(), self.pitch) / len;
        let n = -Vector3::new(l.cos(), l.sin(), 0.0);
        let b = t.cross(&n);
        Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[t, n, b]))
    }
    /// The Darboux vector per unit `l̇` (world): the Frenet frame turns with
    /// `ω = l̇ L (torsion·T + κ·B)`.
    pub fn darboux(&self, l: f64) -> Vector3<f64> {
        let f = self.frenet(l);
        let len = self.speed_factor();
        (f.matrix().column(0) * self.torsion() + f.matrix().column(2) * self.curvature()) * len
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The helix of Tahboub et al. 1991, eq. (8) (docs/theory/tahboub1991.md).
    const SPEC: Helix = Helix {
        radius: 0.4,
        pitch: 0.03,
    };

    #[test]
    fn tahboub1991_helix_frenet_numbers() {
        assert!((SPEC.speed_factor() - 0.401123).abs() < 5e-7);
        assert!((SPEC.curvature() - 2.48602).abs() < 5e-6);
        assert!((SPEC.torsion() - 0.186451).abs() < 5e-7);
        // Table 2 at l̇ = 1: v_t = L, ω_t = v_t·torsion, ω_b = v_t·κ.
        let vt = SPEC.speed_factor();
        assert!((vt * SPEC.torsion() - 0.0748).abs() < 5e-5);
        assert!((vt * SPEC.curvature() - 0.9972).abs() < 5e-5);
    }

    #[test]
    fn frenet_frame_satisfies_the_frenet_serret_equations() {
        let h = 1e-5;
        for l in [0.0, 0.7, 2.0] {
            let f = SPEC.frenet(l);
            assert!((f.matrix().transpose() * f.matrix() - Matrix3::identity()).norm() < 1e-14);
            assert!((f.matrix().determinant() - 1.0).abs() < 1e-14);
            let dr = (SPEC.point(l + h) - SPEC.point(l - h)) / (2.0 * h);
            assert!((dr / SPEC.speed_factor() - f.matrix().column(0)).norm() < 1e-9);
            // dF/dl = [ω]× F with ω the Darboux vector.
            let df = (SPEC.frenet(l + h).matrix() - SPEC.frenet(l - h).matrix()) / (2.0 * h);
            let w = SPEC.darboux(l);
            assert!((df - w.cross_matrix() * f.matrix()).norm() < 1e-9);
        }
    }

    #[test]
    fn machining_frame_acceleration_is_the_normal_term() {
        let tf = TaskFrame::helix_machining(0.5);
        let l = 0.3;
        let r_t = SPEC.frenet(l);
        // Tool orientation from the task frame: R_tool = R_t R_ftᵀ.
        let r_tool = r_t * tf.frame_from_task().inverse();
        assert!((tf.world_rotation(&r_tool).matrix() - r_t.matrix()).norm() < 1e-14);
        let x = r_tool.matrix();
        assert!((x.column(0) - r_t.matrix().column(0)).norm() < 1e-14);
        let (vt, wt, wb) = (0.4011, 0.0748, 0.9972);
        let twist_task = Vector6::new(vt, 0.0, 0.0, wt, 0.0, wb);
        let twist = tf.to_world(&r_t, &twist_task);
        let a = tf.frame_acceleration(&r_t, &twist);
        let expect = tf.to_world(&r_t, &Vector6::new(0.0, vt * wb, 0.0, 0.0, 0.0, 0.0));
        assert!((a - expect).norm() < 1e-14);
        // A locked component (ω_n) does not enter the frame velocity.
        let drift = tf.to_world(&r_t, &Vector6::new(vt, 0.0, 0.0, wt, 0.3, wb));
        assert!(
            (tf.angular_velocity(&r_t, &drift) - tf.angular_velocity(&r_t, &twist)).norm() < 1e-14
        );
    }

    #[test]
    fn peg_frame_has_no_frame_acceleration_and_right_handed_axes() {
        let tf = TaskFrame::peg_in_hole();
        let r = Rotation3::from_euler_angles(0.2, 0.5, -1.0);
        let rt = tf.world_rotation(&r);
        assert!((rt.matrix().determinant() - 1.0).abs() < 1e-14);
        let twist = tf.to_world(&rt, &Vector6::new(0.03, 0.0, 0.0, 0.07, 0.0, 0.0));
        assert!(tf.frame_acceleration(&rt, &twist).norm() < 1e-16);
        assert!(TaskFrame::new(Matrix3::identity() * 2.0, *tf.roles()).is_err());
    }
}
