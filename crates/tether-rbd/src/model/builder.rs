//! [`ModelBuilder`]: adds bodies, joints, inertias and frames one by one, then checks the whole
//! tree once in [`ModelBuilder::build`] and precomputes the per-joint constants of the passes.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::{Isometry3, Vector3, Vector6};

use super::{
    invalid_value, BodyId, Frame, FrameId, FrameKind, JointKind, JointProperties, Mimic, Model,
};
use crate::joint::JointModel;
use crate::spatial::{Inertia, OriginInertia, Se3};
use crate::RbdError;

/// The next `Model::structure_id` (0 is never handed out: it means "no model").
static NEXT_STRUCTURE_ID: AtomicU64 = AtomicU64::new(1);

/// How strictly [`ModelBuilder::build`] checks body inertias.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InertiaCheck {
    /// [`Inertia::check_physical`]: PSD and, for `m > 0`, the triangle inequality (default).
    #[default]
    Physical,
    /// [`Inertia::check_positive_semidefinite`]: PSD only, for published parameter sets that
    /// violate the triangle inequality (e.g. PUMA 560 link 3, Armstrong et al. 1986).
    PositiveSemiDefinite,
}

/// Builds a [`Model`] body by body; see [`ModelBuilder::build`] for the checks.
#[derive(Clone, Debug)]
pub struct ModelBuilder {
    name: String,
    gravity: Vector3<f64>,
    root_name: String,
    parents: Vec<usize>,
    kinds: Vec<JointKind>,
    joint_names: Vec<String>,
    body_names: Vec<String>,
    placements: Vec<Isometry3<f64>>,
    inertias: Vec<Inertia>,
    props: Vec<JointProperties>,
    mimics: Vec<Option<Mimic>>,
    frames: Vec<Frame>,
    inertia_check: InertiaCheck,
}

fn is_finite_isometry(x: &Isometry3<f64>) -> bool {
    x.translation.vector.iter().all(|v| v.is_finite())
        && x.rotation.coords.iter().all(|v| v.is_finite())
}

impl ModelBuilder {
    /// An empty model (universe only), gravity `(0, 0, −9.81)` m/s².
    pub fn new(name: impl Into<String>) -> Self {
        let root_name = "universe".to_string();
        Self {
            name: name.into(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            root_name: root_name.clone(),
            parents: vec![0],
            kinds: vec![JointKind::FreeFlyer],
            joint_names: vec![root_name.clone()],
            body_names: vec![root_name.clone()],
            placements: vec![Isometry3::identity()],
            inertias: vec![Inertia::zero()],
            props: vec![JointProperties::default()],
            mimics: vec![None],
            frames: vec![Frame {
                name: root_name,
                body: BodyId(0),
                body_from_frame: Isometry3::identity(),
                kind: FrameKind::Body,
            }],
            inertia_check: InertiaCheck::Physical,
        }
    }

    /// Sets how [`Self::build`] checks inertias (default [`InertiaCheck::Physical`]).
    pub fn set_inertia_check(&mut self, check: InertiaCheck) -> &mut Self {
        self.inertia_check = check;
        self
    }

    /// Sets gravity in world coordinates \[m/s²\].
    pub fn gravity(&mut self, g: Vector3<f64>) -> &mut Self {
        self.gravity = g;
        self
    }

    /// Renames body 0's frame (default `"universe"`), e.g. to the URDF root link's name.
    pub fn set_root_name(&mut self, name: &str) -> &mut Self {
        self.root_name = name.to_string();
        self.body_names[0] = name.to_string();
        self.joint_names[0] = name.to_string();
        self.frames[0].name = name.to_string();
        self
    }

    fn nbodies(&self) -> usize {
        self.parents.len() - 1
    }

    fn check_body(&self, body: BodyId, allow_universe: bool) -> Result<(), RbdError> {
        if body.0 > self.nbodies() || (!allow_universe && body.0 == 0) {
            return Err(RbdError::InvalidId {
                what: "body",
                id: body.0,
                count: self.nbodies(),
            });
        }
        Ok(())
    }

    /// Adds body `body_name` attached to `parent` by joint `joint_name`; the body frame is the
    /// joint frame, placed at `parent_from_joint` (at q = 0) in the parent body's frame. Also
    /// creates a [`FrameKind::Body`] frame named `body_name`.
    ///
    /// # Errors
    /// [`RbdError::InvalidId`] for an unknown parent, [`RbdError::DuplicateName`],
    /// [`RbdError::InvalidAxis`] for a non-finite axis, [`RbdError::InvalidValue`] for a
    /// non-finite placement.
    pub fn add_body(
        &mut self,
        parent: BodyId,
        joint_name: &str,
        kind: JointKind,
        parent_from_joint: Isometry3<f64>,
        inertia: Inertia,
        body_name: &str,
    ) -> Result<BodyId, RbdError> {
        self.check_body(parent, true)?;
        if self.joint_names[1..].iter().any(|n| n == joint_name) {
            return Err(RbdError::DuplicateName {
                what: "joint",
                name: joint_name.to_string(),
            });
        }
        if self.frames.iter().any(|f| f.name == body_name) {
            return Err(RbdError::DuplicateName {
                what: "frame",
                name: body_name.to_string(),
            });
        }
        if let JointKind::Revolute { axis } | JointKind::Prismatic { axis } = &kind {
            if axis.iter().any(|x| !x.is_finite()) {
                return Err(RbdError::InvalidAxis {
                    joint: joint_name.to_string(),
                    axis: [axis.x, axis.y, axis.z],
                });
            }
        }
        if !is_finite_isometry(&parent_from_joint) {
            return Err(invalid_value(
                format!("origin of joint `{joint_name}`"),
                "non-finite placement",
            ));
        }
        let id = self.parents.len();
        self.parents.push(parent.0);
        self.kinds.push(kind);
        self.joint_names.push(joint_name.to_string());
        self.body_names.push(body_name.to_string());
        self.placements.push(parent_from_joint);
        self.inertias.push(inertia);
        self.props.push(JointProperties::default());
        self.mimics.push(None);
        self.frames.push(Frame {
            name: body_name.to_string(),
            body: BodyId(id),
            body_from_frame: Isometry3::identity(),
            kind: FrameKind::Body,
        });
        Ok(BodyId(id))
    }

    /// Sets the limits, damping, friction and armature of the joint carrying `body`.
    ///
    /// # Errors
    /// [`RbdError::InvalidId`], [`RbdError::InvalidValue`] for NaN values, `lower > upper` or
    /// negative limits/damping/friction/armature.
    pub fn set_joint_properties(
        &mut self,
        body: BodyId,
        props: JointProperties,
    ) -> Result<(), RbdError> {
        self.check_body(body, false)?;
        let name = &self.joint_names[body.0];
        let what = || format!("properties of joint `{name}`");
        let values = [
            props.lower,
            props.upper,
            props.velocity_limit,
            props.effort_limit,
            props.damping,
            props.friction,
            props.armature,
        ];
        if values.iter().any(|x| x.is_nan()) {
            return Err(invalid_value(what(), "NaN value"));
        }
        if props.lower > props.upper {
            return Err(invalid_value(
                what(),
                format!("lower limit {} > upper limit {}", props.lower, props.upper),
            ));
        }
        if values[2..].iter().any(|&x| x < 0.0) {
            return Err(invalid_value(
                what(),
                "negative velocity/effort limit, damping, friction or armature",
            ));
        }
        if !props.armature.is_finite() || !props.damping.is_finite() || !props.friction.is_finite()
        {
            return Err(invalid_value(
                what(),
                "infinite damping, friction or armature",
            ));
        }
        self.props[body.0] = props;
        Ok(())
    }

    /// Makes the joint carrying `body` a mimic of another joint (checked in [`Self::build`]).
    ///
    /// # Errors
    /// [`RbdError::InvalidId`]; [`RbdError::InvalidMimic`] for non-finite multiplier or offset.
    pub fn set_mimic(&mut self, body: BodyId, mimic: Mimic) -> Result<(), RbdError> {
        self.check_body(body, false)?;
        if !mimic.multiplier.is_finite() || !mimic.offset.is_finite() {
            return Err(RbdError::InvalidMimic {
                joint: self.joint_names[body.0].clone(),
                mimicked: format!("body {}", mimic.mimicked.0),
                reason: "non-finite multiplier or offset".into(),
            });
        }
        self.mimics[body.0] = Some(mimic);
        Ok(())
    }

    /// Merges the inertia of a rigidly attached (fixed-joint) child, given in `body`'s frame.
    /// Allowed on `BodyId(0)` (the universe), where it has no dynamic effect.
    ///
    /// # Errors
    /// [`RbdError::InvalidId`].
    pub fn add_inertia(
        &mut self,
        body: BodyId,
        inertia_in_body_frame: &Inertia,
    ) -> Result<(), RbdError> {
        self.check_body(body, true)?;
        self.inertias[body.0] = self.inertias[body.0].combined(inertia_in_body_frame);
        Ok(())
    }

    /// Adds a named frame attached to `body`.
    ///
    /// # Errors
    /// [`RbdError::InvalidId`], [`RbdError::DuplicateName`], [`RbdError::InvalidValue`] for a
    /// non-finite placement.
    pub fn add_frame(
        &mut self,
        name: &str,
        body: BodyId,
        body_from_frame: Isometry3<f64>,
        kind: FrameKind,
    ) -> Result<FrameId, RbdError> {
        self.check_body(body, true)?;
        if self.frames.iter().any(|f| f.name == name) {
            return Err(RbdError::DuplicateName {
                what: "frame",
                name: name.to_string(),
            });
        }
        if !is_finite_isometry(&body_from_frame) {
            return Err(invalid_value(
                format!("frame `{name}`"),
                "non-finite placement",
            ));
        }
        self.frames.push(Frame {
            name: name.to_string(),
            body,
            body_from_frame,
            kind,
        });
        Ok(FrameId(self.frames.len() - 1))
    }

    /// Checks the model and freezes it.
    ///
    /// # Errors
    /// - [`RbdError::DuplicateName`] for two joints, two bodies or two frames of one name;
    /// - [`RbdError::InvalidMimic`] unless the mimicked joint exists, is not itself a mimic, is
    ///   not the joint itself and both are 1-DOF;
    /// - [`RbdError::NonPhysicalInertia`] (see [`Inertia::check_physical`], or
    ///   [`Inertia::check_positive_semidefinite`] under [`InertiaCheck::PositiveSemiDefinite`]);
    /// - [`RbdError::MasslessLeaf`] for a moving body with no mass and no inertia in it or below
    ///   it (and for a prismatic joint with no mass in or below its body);
    /// - [`RbdError::UnsupportedJoint`] for a free flyer not directly under the universe;
    /// - [`RbdError::InvalidValue`] for armature on a free flyer or non-finite gravity.
    pub fn build(self) -> Result<Model, RbdError> {
        let nb = self.nbodies();
        let mut seen: HashMap<&str, ()> = HashMap::new();
        for n in &self.joint_names[1..] {
            if seen.insert(n.as_str(), ()).is_some() {
                return Err(RbdError::DuplicateName {
                    what: "joint",
                    name: n.clone(),
                });
            }
        }
        let mut frame_index = HashMap::new();
        for (k, f) in self.frames.iter().enumerate() {
            if frame_index.insert(f.name.clone(), k).is_some() {
                return Err(RbdError::DuplicateName {
                    what: "frame",
                    name: f.name.clone(),
                });
            }
        }
        let mut body_index = HashMap::new();
        for (k, n) in self.body_names.iter().enumerate() {
            if body_index.insert(n.clone(), k).is_some() {
                return Err(RbdError::DuplicateName {
                    what: "link",
                    name: n.clone(),
                });
            }
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(invalid_value("gravity", "non-finite"));
        }
        for i in 1..=nb {
            let joint = &self.joint_names[i];
            if matches!(self.kinds[i], JointKind::FreeFlyer) {
                if self.parents[i] != 0 {
                    return Err(RbdError::UnsupportedJoint {
                        joint: joint.clone(),
                        kind: "floating joint inside the tree (a free flyer must hang from the universe)"
                            .into(),
                    });
                }
                if self.props[i].armature != 0.0 {
                    return Err(invalid_value(
                        format!("armature of joint `{joint}`"),
                        "armature is not supported on a free flyer",
                    ));
                }
            }
            if let Some(m) = &self.mimics[i] {
                let j = m.mimicked.0;
                let err = |reason: &str| RbdError::InvalidMimic {
                    joint: joint.clone(),
                    mimicked: self
                        .joint_names
                        .get(j)
                        .cloned()
                        .unwrap_or_else(|| format!("body {j}")),
                    reason: reason.to_string(),
                };
                if j == 0 || j > nb {
                    return Err(err("no such joint"));
                }
                if j == i {
                    return Err(err("a joint cannot mimic itself"));
                }
                if self.mimics[j].is_some() {
                    return Err(err("the mimicked joint is itself a mimic"));
                }
                if self.kinds[i].nv() != 1 || self.kinds[j].nv() != 1 {
                    return Err(err("mimic and mimicked joints must both be 1-DOF"));
                }
            }
        }
        for i in 0..=nb {
            match self.inertia_check {
                InertiaCheck::Physical => self.inertias[i].check_physical(&self.body_names[i])?,
                InertiaCheck::PositiveSemiDefinite => {
                    self.inertias[i].check_positive_semidefinite(&self.body_names[i])?
                }
            }
        }
        // Subtree mass and inertia (tips to base), in each body's own frame is not needed: only
        // whether anything is there.
        let mut subtree_mass = vec![0.0; nb + 1];
        let mut subtree_any = vec![false; nb + 1];
        for i in (1..=nb).rev() {
            let inertia = &self.inertias[i];
            subtree_mass[i] += inertia.mass;
            subtree_any[i] |= inertia.mass > 0.0 || inertia.inertia_com.abs().max() > 0.0;
            let p = self.parents[i];
            subtree_mass[p] += subtree_mass[i];
            subtree_any[p] |= subtree_any[i];
        }
        for i in 1..=nb {
            let prismatic_massless =
                matches!(self.kinds[i], JointKind::Prismatic { .. }) && subtree_mass[i] <= 0.0;
            let free_massless =
                matches!(self.kinds[i], JointKind::FreeFlyer) && subtree_mass[i] <= 0.0;
            if !subtree_any[i] || prismatic_massless || free_massless {
                return Err(RbdError::MasslessLeaf {
                    link: self.body_names[i].clone(),
                });
            }
        }
        // Index maps.
        let mut idx_q = vec![0; nb + 1];
        let mut idx_v = vec![0; nb + 1];
        let mut joint_nv = vec![0; nb + 1];
        let (mut nq, mut nv) = (0, 0);
        for i in 1..=nb {
            joint_nv[i] = self.kinds[i].nv();
            if self.mimics[i].is_none() {
                idx_q[i] = nq;
                idx_v[i] = nv;
                nq += self.kinds[i].nq();
                nv += self.kinds[i].nv();
            }
        }
        let mut multipliers = vec![1.0; nb + 1];
        let mut offsets = vec![0.0; nb + 1];
        for i in 1..=nb {
            if let Some(m) = &self.mimics[i] {
                idx_q[i] = idx_q[m.mimicked.0];
                idx_v[i] = idx_v[m.mimicked.0];
                multipliers[i] = m.multiplier;
                offsets[i] = m.offset;
            }
        }
        let subspaces = self
            .kinds
            .iter()
            .enumerate()
            .map(|(i, k)| {
                if i == 0 {
                    Vector6::zeros()
                } else {
                    k.motion_subspace().unwrap_or_else(Vector6::zeros)
                }
            })
            .collect();
        let mut inertias = self.inertias;
        inertias[0] = Inertia::zero();
        let origin_inertias = inertias.iter().map(OriginInertia::from_inertia).collect();
        let placements_se3 = self.placements.iter().map(Se3::from_isometry).collect();
        let free_flyer_q = (1..self.parents.len())
            .filter(|&i| self.mimics[i].is_none() && matches!(self.kinds[i], JointKind::FreeFlyer))
            .map(|i| idx_q[i])
            .collect();
        Ok(Model {
            name: self.name,
            gravity: self.gravity,
            nq,
            nv,
            parents: self.parents,
            joint_models: self.kinds.iter().map(JointModel::from_kind).collect(),
            kinds: self.kinds,
            joint_names: self.joint_names,
            body_names: self.body_names,
            placements: self.placements,
            placements_se3,
            inertias,
            origin_inertias,
            props: self.props,
            has_mimic: self.mimics.iter().any(Option::is_some),
            free_flyer_q,
            structure_id: NEXT_STRUCTURE_ID.fetch_add(1, Ordering::Relaxed),
            mimics: self.mimics,
            subspaces,
            idx_q,
            idx_v,
            joint_nv,
            multipliers,
            offsets,
            frame_placements_se3: self
                .frames
                .iter()
                .map(|f| Se3::from_isometry(&f.body_from_frame))
                .collect(),
            frames: self.frames,
            frame_index,
            body_index,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_models::{link, z};
    use nalgebra::Matrix3;

    #[test]
    fn rejects_bad_models() {
        let mut b = ModelBuilder::new("bad");
        let l1 = b
            .add_body(BodyId(0), "j1", z(), Isometry3::identity(), link(), "l1")
            .unwrap();
        assert!(matches!(
            b.add_body(l1, "j1", z(), Isometry3::identity(), link(), "l2"),
            Err(RbdError::DuplicateName { .. })
        ));
        assert!(matches!(
            b.add_body(BodyId(7), "j9", z(), Isometry3::identity(), link(), "l9"),
            Err(RbdError::InvalidId { .. })
        ));
        let mut b2 = b.clone();
        b2.add_body(
            l1,
            "j2",
            z(),
            Isometry3::identity(),
            Inertia::zero(),
            "leaf",
        )
        .unwrap();
        assert!(matches!(b2.build(), Err(RbdError::MasslessLeaf { .. })));
        let mut b3 = b.clone();
        b3.add_body(
            l1,
            "ff",
            JointKind::FreeFlyer,
            Isometry3::identity(),
            link(),
            "f",
        )
        .unwrap();
        assert!(matches!(b3.build(), Err(RbdError::UnsupportedJoint { .. })));
        let mut b4 = b.clone();
        b4.set_mimic(
            l1,
            Mimic {
                mimicked: l1,
                multiplier: 1.0,
                offset: 0.0,
            },
        )
        .unwrap();
        assert!(matches!(b4.build(), Err(RbdError::InvalidMimic { .. })));
        let mut b5 = b.clone();
        let bad = Inertia::new(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(1.0, 0.1, 0.1)),
        );
        b5.add_body(l1, "j5", z(), Isometry3::identity(), bad, "l5")
            .unwrap();
        assert!(matches!(
            b5.build(),
            Err(RbdError::NonPhysicalInertia { .. })
        ));
        assert!(b.build().is_ok());
    }
}
