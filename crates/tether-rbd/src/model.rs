//! The kinematic tree: bodies, joints, inertias and named frames, built once and then immutable.
//!
//! The tree is stored as flat arrays in topological order (`parent(i) < i`, the regular
//! numbering of Featherstone 2008, RBDA ch. 4): body `i` (1..=nbodies) hangs from `parent(i)` by joint `i`, body 0 is the universe.
//! [`ModelBuilder::build`] checks the model once (unique names, valid mimics, physical inertias,
//! no massless moving leaf, free flyer only under the universe) and precomputes the per-joint
//! constants the recursive passes use (motion subspaces, placements as rotation matrices, inertias
//! about the body origin, index maps of `q` and `v`).

use std::collections::HashMap;

use nalgebra::{DVector, Isometry3, Unit, Vector3, Vector6};

use crate::joint::{check_quaternion, integrate_joint, JointModel};
use crate::spatial::{Inertia, OriginInertia, Se3};
use crate::RbdError;

/// Index of a body (and of the joint that carries it). `BodyId(0)` is the universe.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct BodyId(pub usize);

/// Index of a named frame.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct FrameId(pub usize);

/// Kind of the joint between a body and its parent; the axis is in the joint (= child body)
/// frame.
#[derive(Clone, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation about `axis` by `q` \[rad\].
    Revolute {
        /// Unit axis in the joint frame.
        axis: Unit<Vector3<f64>>,
    },
    /// Translation along `axis` by `q` \[m\].
    Prismatic {
        /// Unit axis in the joint frame.
        axis: Unit<Vector3<f64>>,
    },
    /// Six-DOF joint: `q = (x, y, z, qx, qy, qz, qw)`, `v` = spatial velocity (linear first) in the
    /// body frame, as Pinocchio. Only allowed directly under the universe. The quaternion is
    /// normalised before use (a norm below 1e-6 is an error).
    FreeFlyer,
}

/// Limits and actuator properties of a joint. Damping and friction are kept for the caller (they
/// are NOT part of RNEA/ABA, which are rigid-body dynamics only); armature (rotor inertia
/// `J_m G²`) is added to the diagonal of the mass matrix by CRBA, RNEA and ABA.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointProperties {
    /// Lower position limit.
    pub lower: f64,
    /// Upper position limit.
    pub upper: f64,
    /// Velocity limit (≥ 0).
    pub velocity_limit: f64,
    /// Effort limit (≥ 0).
    pub effort_limit: f64,
    /// Viscous damping coefficient (≥ 0) \[N m s/rad or N s/m\].
    pub damping: f64,
    /// Coulomb friction (≥ 0) \[N m or N\].
    pub friction: f64,
    /// Rotor inertia reflected to the joint (≥ 0) \[kg m² or kg\].
    pub armature: f64,
}

impl Default for JointProperties {
    fn default() -> Self {
        Self {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity_limit: f64::INFINITY,
            effort_limit: f64::INFINITY,
            damping: 0.0,
            friction: 0.0,
            armature: 0.0,
        }
    }
}

/// A mimic joint: `q_i = multiplier · q_mimicked + offset`, `v_i = multiplier · v_mimicked`. It has
/// no coordinates of its own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// The joint (= body id) whose motion is copied.
    pub mimicked: BodyId,
    /// Gear ratio.
    pub multiplier: f64,
    /// Offset \[rad or m\].
    pub offset: f64,
}

/// What a frame marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameKind {
    /// The frame of a body (one per body, same name).
    Body,
    /// The frame of a fixed joint / merged link.
    Fixed,
    /// A user frame (tool centre point, sensor, ...).
    Operational,
}

/// A named frame rigidly attached to a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Unique frame name.
    pub name: String,
    /// The body it is attached to.
    pub body: BodyId,
    /// Placement of the frame in the body frame.
    pub body_from_frame: Isometry3<f64>,
    /// Its kind.
    pub kind: FrameKind,
}

mod builder;

pub use builder::{InertiaCheck, ModelBuilder};

/// The immutable rigid-body model. Create one [`crate::Data`] per thread to evaluate it.
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) nq: usize,
    pub(crate) nv: usize,
    /// Per body (index 0 = universe): parent index.
    pub(crate) parents: Vec<usize>,
    pub(crate) kinds: Vec<JointKind>,
    /// The passes' form of `kinds` (axis-aligned revolutes recognised).
    pub(crate) joint_models: Vec<JointModel>,
    pub(crate) joint_names: Vec<String>,
    pub(crate) body_names: Vec<String>,
    pub(crate) placements: Vec<Isometry3<f64>>,
    pub(crate) placements_se3: Vec<Se3>,
    pub(crate) inertias: Vec<Inertia>,
    pub(crate) origin_inertias: Vec<OriginInertia>,
    pub(crate) props: Vec<JointProperties>,
    pub(crate) mimics: Vec<Option<Mimic>>,
    /// Motion subspace of 1-DOF joints (zero for the free flyer and the universe).
    pub(crate) subspaces: Vec<Vector6<f64>>,
    /// First index in `q` / `v` (those of the mimicked joint for a mimic joint).
    pub(crate) idx_q: Vec<usize>,
    pub(crate) idx_v: Vec<usize>,
    /// Joint nv (1 or 6; 0 for the universe).
    pub(crate) joint_nv: Vec<usize>,
    /// `q_joint = multiplier q[idx_q] + offset`, `v_joint = multiplier v[idx_v]` (1, 0 if no mimic).
    pub(crate) multipliers: Vec<f64>,
    pub(crate) offsets: Vec<f64>,
    pub(crate) has_mimic: bool,
    /// `idx_q` of every free-flyer joint that is not a mimic joint (their quaternions are
    /// checked in `check_configuration`).
    pub(crate) free_flyer_q: Vec<usize>,
    /// Identifies the tree structure: unique per [`ModelBuilder::build`], shared by clones (which
    /// keep the structure). See `branch_zeros.rs`.
    pub(crate) structure_id: u64,
    pub(crate) frames: Vec<Frame>,
    /// `body_from_frame` of each frame as rotation matrix + translation.
    pub(crate) frame_placements_se3: Vec<Se3>,
    pub(crate) frame_index: HashMap<String, usize>,
    pub(crate) body_index: HashMap<String, usize>,
}

pub(crate) fn invalid_value(what: impl Into<String>, reason: impl Into<String>) -> RbdError {
    RbdError::InvalidValue {
        what: what.into(),
        reason: reason.into(),
    }
}

impl Model {
    /// Model name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Length of `q`.
    pub fn nq(&self) -> usize {
        self.nq
    }
    /// Length of `v`, `a`, `tau`.
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// Number of moving bodies (the universe excluded).
    pub fn nbodies(&self) -> usize {
        self.parents.len() - 1
    }
    /// Parent of body `b` (the universe is its own parent). Panics if `b` is out of range.
    pub fn parent(&self, b: BodyId) -> BodyId {
        BodyId(self.parents[b.0])
    }
    /// Kind of the joint carrying `b`.
    pub fn joint_kind(&self, b: BodyId) -> &JointKind {
        &self.kinds[b.0]
    }
    /// Name of the joint carrying `b`.
    pub fn joint_name(&self, b: BodyId) -> &str {
        &self.joint_names[b.0]
    }
    /// Name of body `b`.
    pub fn body_name(&self, b: BodyId) -> &str {
        &self.body_names[b.0]
    }
    /// Names of the joints that own coordinates (mimic joints excluded), in `q` order.
    pub fn joint_names(&self) -> Vec<&str> {
        (1..=self.nbodies())
            .filter(|&i| self.mimics[i].is_none())
            .map(|i| self.joint_names[i].as_str())
            .collect()
    }
    /// Limits and actuator properties of the joint carrying `b`.
    pub fn joint_properties(&self, b: BodyId) -> &JointProperties {
        &self.props[b.0]
    }
    /// The mimic relation of the joint carrying `b`, if any.
    pub fn mimic(&self, b: BodyId) -> Option<&Mimic> {
        self.mimics[b.0].as_ref()
    }
    /// First index of the joint in `q` (that of the mimicked joint for a mimic joint).
    pub fn idx_q(&self, b: BodyId) -> usize {
        self.idx_q[b.0]
    }
    /// First index of the joint in `v` (that of the mimicked joint for a mimic joint).
    pub fn idx_v(&self, b: BodyId) -> usize {
        self.idx_v[b.0]
    }
    /// Placement of joint `b`'s frame at `q = 0` in its parent body's frame.
    pub fn parent_from_joint(&self, b: BodyId) -> &Isometry3<f64> {
        &self.placements[b.0]
    }
    /// Inertia of body `b` (merged fixed children included), body frame. Zero for the universe.
    pub fn inertia(&self, b: BodyId) -> &Inertia {
        &self.inertias[b.0]
    }
    /// Gravity in world coordinates.
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }
    /// Looks a frame up by name.
    ///
    /// # Errors
    /// [`RbdError::UnknownName`].
    pub fn frame_id(&self, name: &str) -> Result<FrameId, RbdError> {
        lookup(&self.frame_index, "frame", name).map(FrameId)
    }
    /// Looks a body up by name.
    ///
    /// # Errors
    /// [`RbdError::UnknownName`].
    pub fn body_id(&self, name: &str) -> Result<BodyId, RbdError> {
        lookup(&self.body_index, "link", name).map(BodyId)
    }
    /// Frame `f`. Panics if out of range.
    pub fn frame(&self, f: FrameId) -> &Frame {
        &self.frames[f.0]
    }
    /// All frames (frame 0 is the universe).
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }
    /// `q = 0` with identity quaternions for free flyers.
    pub fn neutral_configuration(&self) -> DVector<f64> {
        let mut q = DVector::zeros(self.nq);
        for i in 1..=self.nbodies() {
            if self.mimics[i].is_none() && matches!(self.kinds[i], JointKind::FreeFlyer) {
                q[self.idx_q[i] + 6] = 1.0;
            }
        }
        q
    }
    /// `q ⊕ v dt`: additive for 1-DOF joints, SE(3) exponential for a free flyer (allocates the
    /// result).
    ///
    /// # Errors
    /// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a
    /// zero free-flyer quaternion or non-finite `dt`.
    pub fn integrate(&self, q: &[f64], v: &[f64], dt: f64) -> Result<DVector<f64>, RbdError> {
        let mut out = DVector::zeros(self.nq);
        self.integrate_to(q, v, dt, out.as_mut_slice())?;
        Ok(out)
    }

    /// [`Model::integrate`] into the caller's buffer `q_out` (nq); allocates nothing.
    ///
    /// # Errors
    /// As [`Model::integrate`]; [`RbdError::DimensionMismatch`] if `q_out.len() != nq`.
    pub fn integrate_to(
        &self,
        q: &[f64],
        v: &[f64],
        dt: f64,
        q_out: &mut [f64],
    ) -> Result<(), RbdError> {
        check_configuration(self, q)?;
        check_vector("v", v, self.nv)?;
        if !dt.is_finite() {
            return Err(invalid_value("dt", "non-finite"));
        }
        if q_out.len() != self.nq {
            return Err(RbdError::DimensionMismatch {
                what: "q_out",
                expected: self.nq,
                got: q_out.len(),
            });
        }
        for i in 1..=self.nbodies() {
            if self.mimics[i].is_some() {
                continue;
            }
            let (iq, iv) = (self.idx_q[i], self.idx_v[i]);
            let kind = &self.kinds[i];
            integrate_joint(
                kind,
                &q[iq..iq + kind.nq()],
                &v[iv..iv + kind.nv()],
                dt,
                &mut q_out[iq..iq + kind.nq()],
            );
        }
        Ok(())
    }
    /// A copy of the model with each body's inertia replaced by `f(body, inertia)` (e.g. a
    /// perturbed estimated model). The new inertias are not checked for physical consistency.
    pub fn with_modified_inertias(&self, f: impl Fn(BodyId, &Inertia) -> Inertia) -> Model {
        let mut m = self.clone();
        for i in 1..=self.nbodies() {
            m.inertias[i] = f(BodyId(i), &self.inertias[i]);
            m.origin_inertias[i] = OriginInertia::from_inertia(&m.inertias[i]);
        }
        m
    }
}

impl Model {
    /// Every moving body, parents before children (`1..=nbodies`).
    pub(crate) fn bodies(&self) -> std::ops::Range<usize> {
        1..self.parents.len()
    }

    /// Writes the support of body `b` (the bodies whose joints move it: `b`, `parent(b)`, … up to
    /// a child of the universe) into `path` and returns their number; `path` has room for every
    /// body.
    pub(crate) fn support(&self, b: usize, path: &mut [usize]) -> usize {
        let mut n = 0;
        let mut j = b;
        while j != 0 {
            path[n] = j;
            n += 1;
            j = self.parents[j];
        }
        n
    }
}

/// Checks the length and finiteness of a state vector.
pub(crate) fn check_vector(what: &'static str, x: &[f64], expected: usize) -> Result<(), RbdError> {
    if x.len() != expected {
        return Err(RbdError::DimensionMismatch {
            what,
            expected,
            got: x.len(),
        });
    }
    if let Some(index) = x.iter().position(|v| !v.is_finite()) {
        return Err(RbdError::NonFinite { what, index });
    }
    Ok(())
}

/// Checks `q`: length, finiteness and the free-flyer quaternions.
pub(crate) fn check_configuration(model: &Model, q: &[f64]) -> Result<(), RbdError> {
    check_vector("q", q, model.nq)?;
    for &iq in &model.free_flyer_q {
        check_quaternion(q, iq)?;
    }
    Ok(())
}

/// Checks `q` ([`check_configuration`]), then each named velocity-sized vector of `vectors`
/// ([`check_vector`], length nv), in that order: the error is that of the first bad input.
pub(crate) fn check_state(
    model: &Model,
    q: &[f64],
    vectors: &[(&'static str, &[f64])],
) -> Result<(), RbdError> {
    check_configuration(model, q)?;
    for &(what, x) in vectors {
        check_vector(what, x, model.nv)?;
    }
    Ok(())
}

/// Checks that a frame id exists.
pub(crate) fn check_frame(model: &Model, frame: FrameId) -> Result<(), RbdError> {
    if frame.0 >= model.frames.len() {
        return Err(RbdError::InvalidId {
            what: "frame",
            id: frame.0,
            count: model.frames.len(),
        });
    }
    Ok(())
}

/// The index of `name` in a name table, or [`RbdError::UnknownName`] naming `what`.
fn lookup(
    index: &HashMap<String, usize>,
    what: &'static str,
    name: &str,
) -> Result<usize, RbdError> {
    index
        .get(name)
        .copied()
        .ok_or_else(|| RbdError::UnknownName {
            what,
            name: name.to_string(),
        })
}

/// Small models shared by the unit tests of this crate.
#[cfg(test)]
pub(crate) mod test_models {
    use super::{BodyId, FrameKind, JointKind, Model, ModelBuilder};
    use crate::spatial::Inertia;
    use nalgebra::{Isometry3, Matrix3, Vector3};

    /// A 1 kg link, centre of mass 0.2 along z, inertia 0.01·I.
    pub(crate) fn link() -> Inertia {
        Inertia::new(1.0, Vector3::new(0.0, 0.0, 0.2), Matrix3::identity() * 0.01)
    }

    /// A revolute joint about z.
    pub(crate) fn z() -> JointKind {
        JointKind::Revolute {
            axis: Vector3::z_axis(),
        }
    }

    /// Planar two-link arm `"planar2"` (not built): revolute z joints `j1` (at the base) and `j2`
    /// (`l1` along x of link 1), point masses `m1`, `m2` at `l1`, `l2` along x of each link (no
    /// rotational inertia), frame `"tip"` `l2` along x of link 2.
    pub(crate) fn two_link(m1: f64, m2: f64, l1: f64, l2: f64) -> ModelBuilder {
        let mut b = ModelBuilder::new("planar2");
        let p1 = Inertia::new(m1, Vector3::new(l1, 0.0, 0.0), Matrix3::zeros());
        let p2 = Inertia::new(m2, Vector3::new(l2, 0.0, 0.0), Matrix3::zeros());
        let b1 = b
            .add_body(BodyId(0), "j1", z(), Isometry3::identity(), p1, "l1")
            .unwrap();
        let x = Isometry3::translation(l1, 0.0, 0.0);
        let b2 = b.add_body(b1, "j2", z(), x, p2, "l2").unwrap();
        let tip = Isometry3::translation(l2, 0.0, 0.0);
        b.add_frame("tip", b2, tip, FrameKind::Operational).unwrap();
        b
    }

    /// [`two_link`] with unit masses and lengths.
    pub(crate) fn planar_two_link() -> Model {
        two_link(1.0, 1.0, 1.0, 1.0).build().unwrap()
    }
}

#[cfg(test)]
mod tests {
    use super::test_models::{link, z};
    use super::*;
    use nalgebra::Translation3;

    #[test]
    fn builds_indices_and_names() {
        let mut b = ModelBuilder::new("arm");
        let l1 = b
            .add_body(BodyId(0), "j1", z(), Isometry3::identity(), link(), "l1")
            .unwrap();
        let l2 = b
            .add_body(
                l1,
                "j2",
                z(),
                Isometry3::translation(0.0, 0.0, 0.5),
                link(),
                "l2",
            )
            .unwrap();
        let l3 = b
            .add_body(
                l1,
                "j3",
                z(),
                Isometry3::translation(0.0, 0.3, 0.0),
                link(),
                "l3",
            )
            .unwrap();
        b.set_mimic(
            l3,
            Mimic {
                mimicked: l2,
                multiplier: -2.0,
                offset: 0.1,
            },
        )
        .unwrap();
        b.add_frame(
            "tcp",
            l2,
            Isometry3::translation(0.0, 0.0, 0.1),
            FrameKind::Operational,
        )
        .unwrap();
        let m = b.build().unwrap();
        assert_eq!((m.nq(), m.nv(), m.nbodies()), (2, 2, 3));
        assert_eq!(m.joint_names(), vec!["j1", "j2"]);
        assert_eq!(m.idx_v(l3), 1);
        assert_eq!(m.frame(m.frame_id("tcp").unwrap()).body, l2);
        assert_eq!(m.body_id("l3").unwrap(), l3);
        assert!(matches!(
            m.frame_id("nope"),
            Err(RbdError::UnknownName { .. })
        ));
        let _ = Translation3::new(0.0, 0.0, 0.0);
    }

    #[test]
    fn integrate_free_flyer_and_revolute() {
        let mut b = ModelBuilder::new("ff");
        let base = b
            .add_body(
                BodyId(0),
                "root",
                JointKind::FreeFlyer,
                Isometry3::identity(),
                link(),
                "base",
            )
            .unwrap();
        b.add_body(base, "j1", z(), Isometry3::identity(), link(), "l1")
            .unwrap();
        let m = b.build().unwrap();
        assert_eq!((m.nq(), m.nv()), (8, 7));
        let q0 = m.neutral_configuration();
        assert_eq!(q0[6], 1.0);
        let v = [1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 2.0];
        let q1 = m.integrate(q0.as_slice(), &v, 0.1).unwrap();
        assert!((q1[7] - 0.2).abs() < 1e-15);
        let quat_norm: f64 = (3..7).map(|k| q1[k] * q1[k]).sum::<f64>().sqrt();
        assert!((quat_norm - 1.0).abs() < 1e-14);
        assert!(matches!(
            m.integrate(&[0.0; 3], &v, 0.1),
            Err(RbdError::DimensionMismatch { .. })
        ));
    }
}
