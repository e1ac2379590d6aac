//! The holonomic-constraint interface: `Φ(q, t) = 0` written on the placement and twist of one
//! model frame (Tahboub et al. 1991, eqs. (12)–(18); docs/theory/tahboub1991.md).
//!
//! A constraint sees its frame only through the frame's world placement `(R, p)` and its
//! world-aligned twist `[V; Ω]` (linear velocity of the frame origin, angular velocity, both in
//! world coordinates; `tether_rbd::ReferenceFrame::LocalWorldAligned`). Each row `i` returns
//!
//! ```text
//! residual  Φ_i(R, p, t)
//! gradient  c_i ∈ ℝ⁶  with  Φ̇_i = c_iᵀ [V; Ω] + Φ_t,i
//! drift     d_i       with  Φ̈_i = c_iᵀ [p̈; Ω̇] + d_i
//! ```
//!
//! where `p̈` is the classical acceleration of the frame origin. With the frame Jacobian
//! `J` (6 × nv) and its classical bias `J̇q̇`, the joint-space quantities of the
//! [`crate::ConstraintStack`] follow as `G_i = c_iᵀ J` and
//! `γ_i = −c_iᵀ J̇q̇ − d_i` (so that `G q̈ = γ`), without finite differences. Because the
//! constraint force of row `i` is `G_iᵀ λ_i = Jᵀ (c_i λ_i)`, `c_i λ_i` is also the wrench
//! (force at the frame origin, moment; world axes) the row exerts on the frame.
//!
//! # Second-order geometry (optional)
//!
//! The derivatives of `G`, `γ` and `Φ_t` with respect to `q` and `q̇` (the derivative hooks of
//! `tether_dae::MechanicalSystem`) need the first derivatives of `c_i`, `d_i` and `Φ_t,i` in the
//! frame's pose and twist ([`RowDerivatives`], [`HolonomicConstraint::evaluate_derivatives`]).
//! A pose perturbation `δX = [δp; δθ]` moves the frame to `(exp([δθ]×) R, p + δp)`: `δθ` is a
//! small rotation in WORLD axes, so that along a motion `Ẋ = [V; Ω]` and the derivative of a
//! pose function `f` is `ḟ = (∂f/∂X) [V; Ω]`. Differentiating `c_i` (itself `∂Φ_i/∂X`) this way
//! gives `∂c_i/∂X`, which is not symmetric in its angular block in general (world-frame small
//! rotations do not commute); the joint-space Hessians of the stack are nevertheless symmetric
//! (docs/theory/constraint-derivatives.md).
//!
//! This split keeps the geometry of every constraint family independent of the robot model, so
//! each can be checked against finite differences along an analytic rigid motion; the stack
//! adds the robot.

use nalgebra::{Isometry3, Matrix6, Vector6};

use crate::ConstrainedError;

/// One evaluated constraint row (see the module documentation for the meaning of each field).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstraintRow {
    /// `Φ_i` (m or dimensionless, as the constraint defines it).
    pub residual: f64,
    /// `c_i = ∂Φ_i/∂[p; θ]` so that `Φ̇_i = c_iᵀ [V; Ω] + Φ_t,i` (linear part first).
    pub gradient: Vector6<f64>,
    /// `Φ_t,i`, the explicit time derivative (zero for scleronomic constraints).
    pub time_derivative: f64,
    /// `d_i`: every term of `Φ̈_i` except `c_iᵀ [p̈; Ω̇]` (velocity-quadratic and time terms).
    pub drift: f64,
}

impl ConstraintRow {
    /// A row with every entry zero.
    pub fn zero() -> Self {
        Self {
            residual: 0.0,
            gradient: Vector6::zeros(),
            time_derivative: 0.0,
            drift: 0.0,
        }
    }
}

/// The first derivatives of one row's `c_i`, `d_i` and `Φ_t,i` in the frame's pose
/// `X = [p; θ]` (world-frame small rotation, see the module documentation) and twist
/// `[V; Ω]`, at the pose, twist and time of [`HolonomicConstraint::evaluate_derivatives`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowDerivatives {
    /// `∂c_i/∂X` (6 × 6): column k is the derivative of `c_i` along the pose direction `e_k`.
    pub gradient_jacobian: Matrix6<f64>,
    /// `∂d_i/∂X` at fixed twist.
    pub drift_pose_gradient: Vector6<f64>,
    /// `∂d_i/∂[V; Ω]` at fixed pose.
    pub drift_twist_gradient: Vector6<f64>,
    /// `∂Φ_t,i/∂X` (zero for scleronomic constraints).
    pub time_derivative_gradient: Vector6<f64>,
}

impl RowDerivatives {
    /// Every derivative zero (the derivatives of a row with constant gradient and no drift).
    pub fn zero() -> Self {
        Self {
            gradient_jacobian: Matrix6::zeros(),
            drift_pose_gradient: Vector6::zeros(),
            drift_twist_gradient: Vector6::zeros(),
            time_derivative_gradient: Vector6::zeros(),
        }
    }
}

/// A holonomic constraint on one model frame, `Φ(R, p, t) = 0` with [`Self::dim`] rows.
///
/// Implementations are pure geometry: they allocate nothing in [`Self::evaluate`].
pub trait HolonomicConstraint: std::fmt::Debug + Send + Sync {
    /// Name of the model frame the constraint acts on.
    fn frame_name(&self) -> &str;

    /// Number of scalar equations.
    fn dim(&self) -> usize;

    /// Human-readable name of row `row` (used in errors: dependent rows, off-manifold states).
    fn row_name(&self, row: usize) -> String;

    /// Evaluates every row at time `t` for the frame at `world_from_frame` moving with the
    /// world-aligned twist `twist = [V; Ω]`. `rows` has length [`Self::dim`].
    ///
    /// # Errors
    /// [`ConstrainedError::DegenerateGeometry`] where the constraint's gradient is undefined
    /// (e.g. a point on the axis of a cylinder).
    fn evaluate(
        &self,
        t: f64,
        world_from_frame: &Isometry3<f64>,
        twist: &Vector6<f64>,
        rows: &mut [ConstraintRow],
    ) -> Result<(), ConstrainedError>;

    /// Whether [`Self::evaluate_derivatives`] is implemented (default `false`: a stack holding
    /// this constraint has no analytic derivatives, and integrators fall back to finite
    /// differences).
    fn has_derivatives(&self) -> bool {
        false
    }

    /// Writes the [`RowDerivatives`] of every row at time `t` for the frame at
    /// `world_from_frame` moving with `twist` (the arguments of [`Self::evaluate`]). `rows` has
    /// length [`Self::dim`]. Allocates nothing.
    ///
    /// # Errors
    /// [`ConstrainedError::DerivativesNotProvided`] (the default), or the errors of
    /// [`Self::evaluate`].
    fn evaluate_derivatives(
        &self,
        _t: f64,
        _world_from_frame: &Isometry3<f64>,
        _twist: &Vector6<f64>,
        _rows: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        Err(missing_derivatives(self.frame_name()))
    }
}

/// [`ConstrainedError::DerivativesNotProvided`] for a constraint on frame `frame`.
pub(crate) fn missing_derivatives(frame: &str) -> ConstrainedError {
    ConstrainedError::DerivativesNotProvided {
        what: format!("the constraint on frame `{frame}`"),
    }
}

/// Validates a direction (finite, non-zero) and returns it normalised.
pub(crate) fn unit_direction(
    name: &str,
    what: &str,
    d: &nalgebra::Vector3<f64>,
) -> Result<nalgebra::Vector3<f64>, ConstrainedError> {
    let norm = d.norm();
    if !norm.is_finite() || norm <= f64::EPSILON {
        return Err(ConstrainedError::InvalidConstraint {
            name: name.to_string(),
            reason: format!("{what} {d:?} is zero or not finite"),
        });
    }
    Ok(d / norm)
}

/// Validates that a point is finite.
pub(crate) fn finite_point(
    name: &str,
    what: &str,
    p: &nalgebra::Vector3<f64>,
) -> Result<(), ConstrainedError> {
    if p.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(ConstrainedError::InvalidConstraint {
            name: name.to_string(),
            reason: format!("{what} {p:?} is not finite"),
        })
    }
}

#[cfg(test)]
pub(crate) mod testing {
    //! An analytic rigid motion to check constraint rows against finite differences.
    use super::*;
    use nalgebra::{Rotation3, Translation3, UnitQuaternion, Vector3};

    /// Placement, twist and classical acceleration of a frame moving along
    /// `p(t) = p0 + t·u + t²·w`, `R(t) = Rx(a(t))·Ry(b(t))·R0`.
    pub(crate) struct Motion {
        pub p0: Vector3<f64>,
        pub u: Vector3<f64>,
        pub w: Vector3<f64>,
        pub r0: Rotation3<f64>,
        /// a(t) = a0 + a1 t + a2 t², b(t) likewise.
        pub a: [f64; 3],
        pub b: [f64; 3],
    }

    impl Motion {
        fn angles(&self, t: f64) -> ([f64; 3], [f64; 3]) {
            let q = |c: &[f64; 3]| {
                [
                    c[0] + c[1] * t + c[2] * t * t,
                    c[1] + 2.0 * c[2] * t,
                    2.0 * c[2],
                ]
            };
            (q(&self.a), q(&self.b))
        }

        pub(crate) fn placement(&self, t: f64) -> Isometry3<f64> {
            let (a, b) = self.angles(t);
            let r = Rotation3::from_axis_angle(&Vector3::x_axis(), a[0])
                * Rotation3::from_axis_angle(&Vector3::y_axis(), b[0])
                * self.r0;
            let p = self.p0 + self.u * t + self.w * t * t;
            Isometry3::from_parts(
                Translation3::from(p),
                UnitQuaternion::from_rotation_matrix(&r),
            )
        }

        /// `[V; Ω]` at t.
        pub(crate) fn twist(&self, t: f64) -> Vector6<f64> {
            let (a, b) = self.angles(t);
            let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), a[0]);
            let ey = rx * Vector3::y();
            let omega = Vector3::x() * a[1] + ey * b[1];
            let v = self.u + self.w * 2.0 * t;
            Vector6::new(v.x, v.y, v.z, omega.x, omega.y, omega.z)
        }

        /// `[p̈; Ω̇]` at t.
        pub(crate) fn acceleration(&self, t: f64) -> Vector6<f64> {
            let (a, b) = self.angles(t);
            let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), a[0]);
            let ey = rx * Vector3::y();
            let dey = Vector3::x().cross(&ey) * a[1];
            let domega = Vector3::x() * a[2] + ey * b[2] + dey * b[1];
            let acc = self.w * 2.0;
            Vector6::new(acc.x, acc.y, acc.z, domega.x, domega.y, domega.z)
        }
    }

    /// A generic test motion.
    pub(crate) fn generic_motion(p0: Vector3<f64>) -> Motion {
        Motion {
            p0,
            u: Vector3::new(0.13, -0.07, 0.05),
            w: Vector3::new(-0.04, 0.09, 0.02),
            r0: Rotation3::from_euler_angles(0.3, -0.5, 0.8),
            a: [0.2, 0.7, -0.3],
            b: [-0.1, 0.4, 0.5],
        }
    }

    /// Checks `Φ̇ = cᵀ[V;Ω] + Φ_t` and `Φ̈ = cᵀ[p̈;Ω̇] + d` by central differences of Φ along
    /// the motion at time `t`; returns the largest errors (first, second derivative).
    pub(crate) fn check_rows(c: &dyn HolonomicConstraint, m: &Motion, t: f64) -> (f64, f64) {
        let n = c.dim();
        let eval = |s: f64| {
            let mut rows = vec![ConstraintRow::zero(); n];
            c.evaluate(s, &m.placement(s), &m.twist(s), &mut rows)
                .expect("evaluate");
            rows
        };
        let h = 1e-4;
        let (rm, r0, rp) = (eval(t - h), eval(t), eval(t + h));
        let twist = m.twist(t);
        let acc = m.acceleration(t);
        let mut e1: f64 = 0.0;
        let mut e2: f64 = 0.0;
        for i in 0..n {
            let d1 = (rp[i].residual - rm[i].residual) / (2.0 * h);
            let d2 = (rp[i].residual - 2.0 * r0[i].residual + rm[i].residual) / (h * h);
            let a1 = r0[i].gradient.dot(&twist) + r0[i].time_derivative;
            let a2 = r0[i].gradient.dot(&acc) + r0[i].drift;
            e1 = e1.max((d1 - a1).abs());
            e2 = e2.max((d2 - a2).abs());
        }
        (e1, e2)
    }

    /// Checks the [`RowDerivatives`] of `c` at time `t` by central differences: along the
    /// motion with the constraint's own time held at `t` (`d/ds c_i = (∂c_i/∂X) [V; Ω]`,
    /// `d/ds d_i = (∂d_i/∂X) [V; Ω] + (∂d_i/∂[V; Ω]) [p̈; Ω̇]`), and at the pose and twist of the motion in each of the six pose directions
    /// (`X ⊕ ±h e_k`, rotations `exp(±h [e_k]×) R` in world axes) and twist directions, which
    /// determines every entry of `∂c_i/∂X`, `∂d_i/∂X`, `∂d_i/∂[V; Ω]` and `∂Φ_t,i/∂X`. Returns
    /// the largest error.
    pub(crate) fn check_row_derivatives(c: &dyn HolonomicConstraint, m: &Motion, t: f64) -> f64 {
        assert!(c.has_derivatives());
        let n = c.dim();
        let eval = |s: f64, pose: &Isometry3<f64>, twist: &Vector6<f64>| {
            let mut rows = vec![ConstraintRow::zero(); n];
            c.evaluate(s, pose, twist, &mut rows).expect("evaluate");
            rows
        };
        let (pose, twist, acc) = (m.placement(t), m.twist(t), m.acceleration(t));
        let mut derivs = vec![RowDerivatives::zero(); n];
        c.evaluate_derivatives(t, &pose, &twist, &mut derivs)
            .expect("evaluate_derivatives");
        let h = 1e-5;
        let mut err: f64 = 0.0;
        let mut compare = |plus: &[ConstraintRow], minus: &[ConstraintRow], dir: Dir| {
            for i in 0..n {
                let d = &derivs[i];
                let dc = (plus[i].gradient - minus[i].gradient) / (2.0 * h);
                let dd = (plus[i].drift - minus[i].drift) / (2.0 * h);
                let dt = (plus[i].time_derivative - minus[i].time_derivative) / (2.0 * h);
                let (ec, ed, et) = match dir {
                    Dir::Motion => (
                        (dc - d.gradient_jacobian * twist).amax(),
                        dd - d.drift_pose_gradient.dot(&twist) - d.drift_twist_gradient.dot(&acc),
                        0.0,
                    ),
                    Dir::Pose(k) => (
                        (dc - d.gradient_jacobian.column(k)).amax(),
                        dd - d.drift_pose_gradient[k],
                        dt - d.time_derivative_gradient[k],
                    ),
                    Dir::Twist(k) => (dc.amax(), dd - d.drift_twist_gradient[k], dt),
                };
                err = err.max(ec).max(ed.abs()).max(et.abs());
            }
        };
        // Along the motion at the constraint's time t held fixed: no explicit time terms.
        let along = |s: f64| eval(t, &m.placement(s), &m.twist(s));
        compare(&along(t + h), &along(t - h), Dir::Motion);
        for k in 0..6 {
            let moved = |sign: f64| {
                let mut e = Vector3::zeros();
                e[k % 3] = sign * h;
                let mut p = pose;
                if k < 3 {
                    p.translation.vector += e;
                } else {
                    p.rotation = UnitQuaternion::from_scaled_axis(e) * p.rotation;
                }
                eval(t, &p, &twist)
            };
            compare(&moved(1.0), &moved(-1.0), Dir::Pose(k));
            let turned = |sign: f64| {
                let mut tw = twist;
                tw[k] += sign * h;
                eval(t, &pose, &tw)
            };
            compare(&turned(1.0), &turned(-1.0), Dir::Twist(k));
        }
        err
    }

    /// A rheonomic test constraint: the frame origin on the plane through `o` whose unit normal
    /// `n(t) = Rz(w t) n₀` turns about the world z axis,
    ///
    /// ```text
    /// Φ = nᵀ (p − o),  c = [n; 0],  Φ_t = ṅᵀ (p − o),  d = 2 ṅᵀ V + n̈ᵀ (p − o)
    /// ∂c/∂X = 0,  ∂Φ_t/∂p = ṅ,  ∂d/∂p = n̈,  ∂d/∂V = 2 ṅ
    /// ```
    #[derive(Debug)]
    pub(crate) struct TurningPlane {
        pub o: Vector3<f64>,
        pub n0: Vector3<f64>,
        pub w: f64,
    }

    impl TurningPlane {
        /// `(n, ṅ, n̈)` at t.
        fn normal(&self, t: f64) -> [Vector3<f64>; 3] {
            let r = Rotation3::from_axis_angle(&Vector3::z_axis(), self.w * t);
            let n = r * self.n0;
            let dn = Vector3::z().cross(&n) * self.w;
            let ddn = Vector3::z().cross(&dn) * self.w;
            [n, dn, ddn]
        }
    }

    impl HolonomicConstraint for TurningPlane {
        fn frame_name(&self) -> &str {
            "tool"
        }
        fn dim(&self) -> usize {
            1
        }
        fn row_name(&self, _row: usize) -> String {
            "turning plane".to_string()
        }
        fn evaluate(
            &self,
            t: f64,
            pose: &Isometry3<f64>,
            twist: &Vector6<f64>,
            rows: &mut [ConstraintRow],
        ) -> Result<(), ConstrainedError> {
            let [n, dn, ddn] = self.normal(t);
            let r = pose.translation.vector - self.o;
            let v = twist.fixed_rows::<3>(0);
            rows[0] = ConstraintRow {
                residual: n.dot(&r),
                gradient: Vector6::new(n.x, n.y, n.z, 0.0, 0.0, 0.0),
                time_derivative: dn.dot(&r),
                drift: 2.0 * dn.dot(&v) + ddn.dot(&r),
            };
            Ok(())
        }
        fn has_derivatives(&self) -> bool {
            true
        }
        fn evaluate_derivatives(
            &self,
            t: f64,
            _pose: &Isometry3<f64>,
            _twist: &Vector6<f64>,
            rows: &mut [RowDerivatives],
        ) -> Result<(), ConstrainedError> {
            let [_, dn, ddn] = self.normal(t);
            let mut d = RowDerivatives::zero();
            d.time_derivative_gradient
                .fixed_rows_mut::<3>(0)
                .copy_from(&dn);
            d.drift_pose_gradient.fixed_rows_mut::<3>(0).copy_from(&ddn);
            d.drift_twist_gradient
                .fixed_rows_mut::<3>(0)
                .copy_from(&(dn * 2.0));
            rows[0] = d;
            Ok(())
        }
    }

    #[test]
    fn turning_plane_rows_and_derivatives_match_finite_differences() {
        let c = TurningPlane {
            o: Vector3::new(0.1, -0.2, 0.3),
            n0: Vector3::new(0.6, 0.0, 0.8),
            w: 0.7,
        };
        let m = generic_motion(Vector3::new(0.4, 0.1, -0.2));
        for t in [-0.3, 0.0, 0.5] {
            let (e1, e2) = check_rows(&c, &m, t);
            assert!(e1 < 1e-8 && e2 < 1e-6, "t = {t}: {e1} {e2}");
            let ed = check_row_derivatives(&c, &m, t);
            assert!(ed < 1e-7, "t = {t}: derivatives {ed}");
        }
    }

    /// A direction of [`check_row_derivatives`].
    #[derive(Clone, Copy)]
    enum Dir {
        Motion,
        Pose(usize),
        Twist(usize),
    }
}
