//! Spatial algebra: rigid-body inertia, spatial cross products and transforms of spatial vectors.
//!
//! Conventions (Pinocchio's): a spatial motion vector `m = (v, ω)` and a spatial force
//! `f = (f, n)` are `Vector6<f64>` with the LINEAR part first (rows 0..3). Both are taken at the
//! origin of the frame they are expressed in. A placement `a_from_b = (R, p)` maps coordinates in
//! frame b to frame a: `x_a = R x_b + p`.
//!
//! Equations (Featherstone, *Rigid Body Dynamics Algorithms* (RBDA), 2008, ch. 2, reordered
//! linear-first; Featherstone writes angular first):
//! - motion transform (RBDA Table 2.2, eq. 2.28): `v_a = R v_b + p × (R ω_b)`, `ω_a = R ω_b`;
//! - force transform (RBDA Table 2.2, dual of eq. 2.28): `f_a = R f_b`, `n_a = R n_b + p × (R f_b)`;
//! - motion cross product (RBDA eq. 2.31, p. 25): `m₁ × m₂ = (ω₁ × v₂ + v₁ × ω₂, ω₁ × ω₂)`;
//! - force cross product (RBDA eq. 2.32, p. 25): `m ×* f = (ω × f, ω × n + v × f)`;
//! - spatial inertia at the body origin (RBDA eq. 2.63, p. 33):
//!   `I = [[m 1, −m [c]×], [m [c]×, I_c − m [c]×[c]×]]`.
//!
//! Nothing here allocates.

use nalgebra::{Isometry3, Matrix3, Matrix6, SymmetricEigen, Vector3, Vector6};

use crate::RbdError;

/// Relative tolerance of [`Inertia::check_physical`] (scaled by the trace of the inertia).
pub const INERTIA_TOLERANCE: f64 = 1e-12;

/// Rigid-body inertia: mass, centre of mass and rotational inertia about the centre of mass.
///
/// `com` is in the body frame; `inertia_com` is about the centre of mass with body-frame axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass in the body frame \[m\].
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, body-frame axes \[kg m²\].
    pub inertia_com: Matrix3<f64>,
}

/// `[x]×ᵀ [x]× = |x|² 1 − x xᵀ`: the inertia of a unit point mass at `x` about the origin.
fn point_inertia(x: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * x.norm_squared() - x * x.transpose()
}

impl Inertia {
    /// Inertia from mass, centre of mass (body frame) and inertia about the centre of mass.
    pub fn new(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Self {
        Self {
            mass,
            com,
            inertia_com,
        }
    }

    /// No mass, no inertia.
    pub fn zero() -> Self {
        Self::new(0.0, Vector3::zeros(), Matrix3::zeros())
    }

    /// The same body with its inertia expressed in the parent frame, given `parent_from_body`.
    pub fn transformed(&self, parent_from_body: &Isometry3<f64>) -> Inertia {
        let r = parent_from_body.rotation.to_rotation_matrix().into_inner();
        Inertia {
            mass: self.mass,
            com: parent_from_body
                .transform_point(&nalgebra::Point3::from(self.com))
                .coords,
            inertia_com: r * self.inertia_com * r.transpose(),
        }
    }

    /// The inertia of the union of two bodies, both expressed in the same frame
    /// (parallel-axis theorem). With zero total mass the rotational inertias are summed.
    pub fn combined(&self, other: &Inertia) -> Inertia {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return Inertia::new(mass, self.com, self.inertia_com + other.inertia_com);
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let inertia_com = self.inertia_com
            + point_inertia(&(self.com - com)) * self.mass
            + other.inertia_com
            + point_inertia(&(other.com - com)) * other.mass;
        Inertia::new(mass, com, inertia_com)
    }

    /// Rotational inertia about the body origin (body axes).
    pub fn inertia_origin(&self) -> Matrix3<f64> {
        self.inertia_com + point_inertia(&self.com) * self.mass
    }

    /// The ten inertial parameters in Pinocchio's order:
    /// `m, m·cx, m·cy, m·cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz`, the rotational inertia taken about the
    /// BODY ORIGIN (not the centre of mass), body axes.
    pub fn to_parameters(&self) -> [f64; 10] {
        let h = self.com * self.mass;
        let i = self.inertia_origin();
        [
            self.mass,
            h.x,
            h.y,
            h.z,
            i[(0, 0)],
            i[(0, 1)],
            i[(1, 1)],
            i[(0, 2)],
            i[(1, 2)],
            i[(2, 2)],
        ]
    }

    /// Inverse of [`Inertia::to_parameters`]. With `m = 0` the first moment cannot be turned into a
    /// centre of mass: the centre of mass is then set to the origin and the first moment dropped.
    pub fn from_parameters(p: &[f64; 10]) -> Inertia {
        let mass = p[0];
        let i_origin = Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]);
        if mass == 0.0 {
            return Inertia::new(0.0, Vector3::zeros(), i_origin);
        }
        let com = Vector3::new(p[1], p[2], p[3]) / mass;
        Inertia::new(mass, com, i_origin - point_inertia(&com) * mass)
    }

    /// The 6×6 spatial inertia at the body origin, linear-first (RBDA eq. 2.63).
    pub fn matrix(&self) -> Matrix6<f64> {
        let m = self.mass;
        let c = self.com.cross_matrix();
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-c * m));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(c * m));
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(self.inertia_com - c * c * m));
        out
    }

    /// Checks that the inertia is physical: finite entries, `m ≥ 0`, `inertia_com` symmetric and
    /// positive semi-definite, and, when `m > 0`, the triangle inequality on its principal moments
    /// (`λ₁ + λ₂ ≥ λ₃`). Tolerance: [`INERTIA_TOLERANCE`] times the trace. A degenerate PSD inertia
    /// is accepted, and a massless inertia (a rotor-like pure rotational inertia, as the PUMA 560
    /// link 1 with `m = 0` and only `Iyy`) is not held to the triangle inequality.
    ///
    /// # Errors
    /// [`RbdError::NonPhysicalInertia`] naming `link` and the failed condition.
    pub fn check_physical(&self, link: &str) -> Result<(), RbdError> {
        self.check(link, true)
    }

    /// The checks of [`Inertia::check_physical`] without the triangle inequality: finite, `m ≥ 0`,
    /// symmetric positive semi-definite. For literature data that violate the triangle inequality
    /// (the PUMA 560 link 3 of Armstrong, Khatib & Burdick 1986: 0.066 + 0.0125 < 0.086 kg m²).
    ///
    /// # Errors
    /// [`RbdError::NonPhysicalInertia`] naming `link` and the failed condition.
    pub fn check_positive_semidefinite(&self, link: &str) -> Result<(), RbdError> {
        self.check(link, false)
    }

    fn check(&self, link: &str, triangle: bool) -> Result<(), RbdError> {
        let fail = |reason: String| {
            Err(RbdError::NonPhysicalInertia {
                link: link.to_string(),
                reason,
            })
        };
        if !self.mass.is_finite()
            || self.com.iter().any(|x| !x.is_finite())
            || self.inertia_com.iter().any(|x| !x.is_finite())
        {
            return fail("non-finite value".into());
        }
        if self.mass < 0.0 {
            return fail(format!("negative mass {}", self.mass));
        }
        let i = &self.inertia_com;
        let scale = i.trace().abs();
        let tol = INERTIA_TOLERANCE * scale.max(f64::MIN_POSITIVE);
        let asym = (i - i.transpose()).abs().max();
        if asym > tol {
            return fail(format!("inertia not symmetric (asymmetry {asym:e})"));
        }
        let sym = (i + i.transpose()) * 0.5;
        let mut eig = SymmetricEigen::new(sym).eigenvalues;
        eig.as_mut_slice().sort_by(f64::total_cmp);
        if eig[0] < -tol {
            return fail(format!(
                "inertia not positive semi-definite (eigenvalues {:?})",
                [eig[0], eig[1], eig[2]]
            ));
        }
        if triangle && self.mass > 0.0 && eig[0] + eig[1] < eig[2] - tol {
            return fail(format!(
                "triangle inequality violated: principal moments {:?} (to accept literature data \
                 that violate it, build with ModelBuilder::set_inertia_check(\
                 InertiaCheck::PositiveSemiDefinite))",
                [eig[0], eig[1], eig[2]]
            ));
        }
        Ok(())
    }
}

/// Inertia about the frame origin in the form the recursive passes use: mass `m`, first moment
/// `h = m c` and rotational inertia `i` about the origin. Sums and frame changes need no division.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct OriginInertia {
    pub m: f64,
    pub h: Vector3<f64>,
    pub i: Matrix3<f64>,
}

impl OriginInertia {
    pub fn zero() -> Self {
        Self {
            m: 0.0,
            h: Vector3::zeros(),
            i: Matrix3::zeros(),
        }
    }

    pub fn from_inertia(inertia: &Inertia) -> Self {
        Self {
            m: inertia.mass,
            h: inertia.com * inertia.mass,
            i: inertia.inertia_origin(),
        }
    }

    /// Momentum `I m` of a motion `m = (v, ω)`: `(m v − h × ω, I_o ω + h × v)`.
    #[inline(always)]
    pub fn apply(&self, motion: &Vector6<f64>) -> Vector6<f64> {
        let v = motion.fixed_rows::<3>(0).into_owned();
        let w = motion.fixed_rows::<3>(3).into_owned();
        let lin = v * self.m - self.h.cross(&w);
        let ang = self.i * w + self.h.cross(&v);
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    }

    /// Adds `other`, given in this body's frame, to `self`.
    #[inline(always)]
    pub fn add(&mut self, other: &OriginInertia) {
        self.m += other.m;
        self.h += other.h;
        self.i += other.i;
    }

    /// The same inertia expressed in frame a, given `a_from_b = (R, p)`:
    /// `h' = R h + m p`, `I' = R I Rᵀ + (2 (R h)·p + m |p|²) 1 − ((R h) pᵀ + p (R h)ᵀ + m p pᵀ)`.
    #[inline(always)]
    pub fn transformed(&self, a_from_b: &Se3) -> OriginInertia {
        let r = &a_from_b.rot;
        let p = &a_from_b.trans;
        let hr = r * self.h;
        let rir = r * self.i * r.transpose();
        let outer = hr * p.transpose();
        let i = rir + Matrix3::identity() * (2.0 * hr.dot(p) + self.m * p.norm_squared())
            - outer
            - outer.transpose()
            - p * p.transpose() * self.m;
        OriginInertia {
            m: self.m,
            h: hr + p * self.m,
            i,
        }
    }

    /// The 6×6 spatial inertia, linear-first.
    pub fn matrix(&self) -> Matrix6<f64> {
        let hx = self.h.cross_matrix();
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.m));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.i);
        out
    }
}

/// A placement `a_from_b` stored as rotation matrix and translation (faster to apply than a
/// quaternion inside the passes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Se3 {
    pub rot: Matrix3<f64>,
    pub trans: Vector3<f64>,
}

impl Se3 {
    pub fn identity() -> Self {
        Self {
            rot: Matrix3::identity(),
            trans: Vector3::zeros(),
        }
    }

    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        Self {
            rot: iso.rotation.to_rotation_matrix().into_inner(),
            trans: iso.translation.vector,
        }
    }

    pub fn to_isometry(self) -> Isometry3<f64> {
        let rot = nalgebra::Rotation3::from_matrix_unchecked(self.rot);
        Isometry3::from_parts(
            nalgebra::Translation3::from(self.trans),
            nalgebra::UnitQuaternion::from_rotation_matrix(&rot),
        )
    }

    /// `self * other`.
    #[inline(always)]
    pub fn compose(&self, other: &Se3) -> Se3 {
        Se3 {
            rot: self.rot * other.rot,
            trans: self.trans + self.rot * other.trans,
        }
    }

    #[inline(always)]
    pub fn act_motion(&self, m: &Vector6<f64>) -> Vector6<f64> {
        let w = self.rot * m.fixed_rows::<3>(3);
        let v = self.rot * m.fixed_rows::<3>(0) + self.trans.cross(&w);
        Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
    }

    #[inline(always)]
    pub fn act_inv_motion(&self, m: &Vector6<f64>) -> Vector6<f64> {
        let w0 = m.fixed_rows::<3>(3).into_owned();
        let v0 = m.fixed_rows::<3>(0) - self.trans.cross(&w0);
        let rt = self.rot.transpose();
        let v = rt * v0;
        let w = rt * w0;
        Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
    }

    #[inline(always)]
    pub fn act_force(&self, f: &Vector6<f64>) -> Vector6<f64> {
        let lin = self.rot * f.fixed_rows::<3>(0);
        let ang = self.rot * f.fixed_rows::<3>(3) + self.trans.cross(&lin);
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    }

    #[inline(always)]
    pub fn act_inv_force(&self, f: &Vector6<f64>) -> Vector6<f64> {
        let lin0 = f.fixed_rows::<3>(0).into_owned();
        let ang0 = f.fixed_rows::<3>(3) - self.trans.cross(&lin0);
        let rt = self.rot.transpose();
        let lin = rt * lin0;
        let ang = rt * ang0;
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    }

    /// 6×6 force transform `a_from_b` (linear-first): `[[R, 0], [[p]× R, R]]`.
    #[cfg(test)]
    pub fn force_matrix(&self) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rot);
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rot);
        x.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(self.trans.cross_matrix() * self.rot));
        x
    }
}

/// Spatial motion cross product `m₁ × m₂` (RBDA eq. 2.31, linear-first).
#[inline(always)]
pub fn motion_cross(m1: &Vector6<f64>, m2: &Vector6<f64>) -> Vector6<f64> {
    let v1 = m1.fixed_rows::<3>(0);
    let w1 = m1.fixed_rows::<3>(3);
    let v2 = m2.fixed_rows::<3>(0);
    let w2 = m2.fixed_rows::<3>(3);
    let lin = w1.cross(&v2) + v1.cross(&w2);
    let ang = w1.cross(&w2);
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

/// `m ×` as a 6×6 matrix, column `k` being `m × e_k` (the dense form the tests compare with).
#[cfg(test)]
pub(crate) fn motion_cross_matrix(m: &Vector6<f64>) -> Matrix6<f64> {
    let mut out = Matrix6::zeros();
    for k in 0..6 {
        let mut e = Vector6::zeros();
        e[k] = 1.0;
        out.set_column(k, &motion_cross(m, &e));
    }
    out
}

/// Spatial force cross product `m ×* f` (RBDA eq. 2.32, linear-first).
#[inline(always)]
pub fn force_cross(m: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let v = m.fixed_rows::<3>(0);
    let w = m.fixed_rows::<3>(3);
    let fl = f.fixed_rows::<3>(0);
    let fa = f.fixed_rows::<3>(3);
    let lin = w.cross(&fl);
    let ang = w.cross(&fa) + v.cross(&fl);
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

/// Motion vector given in frame b, expressed in frame a (RBDA Table 2.2, eq. 2.28).
pub fn transform_motion(a_from_b: &Isometry3<f64>, m_b: &Vector6<f64>) -> Vector6<f64> {
    Se3::from_isometry(a_from_b).act_motion(m_b)
}

/// Motion vector given in frame a, expressed in frame b (inverse of [`transform_motion`]).
pub fn inverse_transform_motion(a_from_b: &Isometry3<f64>, m_a: &Vector6<f64>) -> Vector6<f64> {
    Se3::from_isometry(a_from_b).act_inv_motion(m_a)
}

/// Force vector given in frame b, expressed in frame a (RBDA Table 2.2, dual of eq. 2.28).
pub fn transform_force(a_from_b: &Isometry3<f64>, f_b: &Vector6<f64>) -> Vector6<f64> {
    Se3::from_isometry(a_from_b).act_force(f_b)
}

/// Force vector given in frame a, expressed in frame b (inverse of [`transform_force`]).
pub fn inverse_transform_force(a_from_b: &Isometry3<f64>, f_a: &Vector6<f64>) -> Vector6<f64> {
    Se3::from_isometry(a_from_b).act_inv_force(f_a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    fn sample_inertia() -> Inertia {
        Inertia::new(
            2.5,
            Vector3::new(0.1, -0.2, 0.3),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.25, -0.03, 0.02, -0.03, 0.2),
        )
    }

    fn sample_iso() -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(0.4, -0.1, 0.7),
            UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1),
        )
    }

    #[test]
    fn parameters_round_trip() {
        let i = sample_inertia();
        let back = Inertia::from_parameters(&i.to_parameters());
        assert!((back.mass - i.mass).abs() < 1e-14);
        assert!((back.com - i.com).norm() < 1e-14);
        assert!((back.inertia_com - i.inertia_com).norm() < 1e-14);
    }

    #[test]
    fn transformed_matches_force_motion_transform_of_matrix() {
        let i = sample_inertia();
        let x = sample_iso();
        let se3 = Se3::from_isometry(&x);
        let xf = se3.force_matrix();
        let expected = xf * i.matrix() * xf.transpose();
        assert!((i.transformed(&x).matrix() - expected).norm() < 1e-12);
        let oi = OriginInertia::from_inertia(&i).transformed(&se3);
        assert!((oi.matrix() - expected).norm() < 1e-12);
    }

    #[test]
    fn combined_sums_spatial_matrices() {
        let a = sample_inertia();
        let b = Inertia::new(
            0.7,
            Vector3::new(-0.3, 0.5, 0.0),
            Matrix3::identity() * 0.01,
        );
        let c = a.combined(&b);
        assert!((c.matrix() - a.matrix() - b.matrix()).norm() < 1e-12);
    }

    #[test]
    fn apply_equals_matrix_product() {
        let i = sample_inertia();
        let m = Vector6::new(0.1, 0.2, -0.3, 0.7, -0.5, 0.4);
        let oi = OriginInertia::from_inertia(&i);
        assert!((oi.apply(&m) - i.matrix() * m).norm() < 1e-13);
    }

    #[test]
    fn force_motion_duality_and_inverses() {
        let x = Se3::from_isometry(&sample_iso());
        let m = Vector6::new(0.1, 0.2, -0.3, 0.7, -0.5, 0.4);
        let f = Vector6::new(-1.0, 0.5, 2.0, 0.3, 0.1, -0.2);
        // power is frame-invariant
        let p_b = m.dot(&f);
        let p_a = x.act_motion(&m).dot(&x.act_force(&f));
        assert!((p_a - p_b).abs() < 1e-13);
        assert!((x.act_inv_motion(&x.act_motion(&m)) - m).norm() < 1e-14);
        assert!((x.act_inv_force(&x.act_force(&f)) - f).norm() < 1e-14);
        // cross products: (m × m2)·f = −m2·(m ×* f)
        let m2 = Vector6::new(0.3, -0.1, 0.2, -0.4, 0.6, 0.5);
        let lhs = motion_cross(&m, &m2).dot(&f);
        let rhs = -m2.dot(&force_cross(&m, &f));
        assert!((lhs - rhs).abs() < 1e-13);
        let iso = x.to_isometry();
        assert!((transform_motion(&iso, &m) - x.act_motion(&m)).norm() < 1e-14);
    }

    #[test]
    fn check_physical_accepts_and_rejects() {
        assert!(sample_inertia().check_physical("l").is_ok());
        // PUMA link 1: massless, only Iyy
        let puma1 = Inertia::new(
            0.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.0, 0.35, 0.0)),
        );
        assert!(puma1.check_physical("link1").is_ok());
        let neg = Inertia::new(-1.0, Vector3::zeros(), Matrix3::identity());
        assert!(matches!(
            neg.check_physical("x"),
            Err(RbdError::NonPhysicalInertia { .. })
        ));
        let tri = Inertia::new(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.5)),
        );
        assert!(matches!(
            tri.check_physical("x"),
            Err(RbdError::NonPhysicalInertia { .. })
        ));
        assert!(tri.check_positive_semidefinite("x").is_ok());
        let not_psd = Inertia::new(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.1, -0.1, 0.1)),
        );
        assert!(not_psd.check_physical("x").is_err());
        // thin rod: degenerate but physical
        let rod = Inertia::new(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.0)),
        );
        assert!(rod.check_physical("rod").is_ok());
    }
}
