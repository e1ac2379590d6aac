//! The random test trees and states of this crate's property tests (included with `#[path]`),
//! drawn from a vector of parameters in [−1, 1] that proptest generates:
//!
//! root (revolute, or a free flyer) → `b1` revolute → `b2` prismatic (with a merged fixed child
//! inertia) → `b3` revolute with armature; a branch `b4` revolute from `b1` → `b5` revolute
//! (optionally a mimic of `b3`). With `frames`, operational frames `tool` on `b3` and `finger`
//! on `b5`.
#![allow(dead_code)]

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};
use tether_rbd::{
    BodyId, FrameKind, Inertia, JointKind, JointProperties, Mimic, Model, ModelBuilder,
};

/// Reads the parameters in order, wrapping around.
pub struct Params<'a> {
    pub p: &'a [f64],
    pub k: usize,
}

impl Params<'_> {
    pub fn next(&mut self) -> f64 {
        let x = self.p[self.k % self.p.len()];
        self.k += 1;
        x
    }
    pub fn vec3(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(self.next(), self.next(), self.next()) * scale
    }
    pub fn axis(&mut self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.vec3(1.0) + Vector3::new(0.0, 0.0, 0.5))
    }
    pub fn placement(&mut self) -> Isometry3<f64> {
        let t = self.vec3(0.4);
        let r = self.vec3(1.5);
        Isometry3::from_parts(Translation3::from(t), UnitQuaternion::from_scaled_axis(r))
    }
    /// Physical inertia: principal moments from non-negative second moments, so the triangle
    /// inequality holds.
    pub fn inertia(&mut self) -> Inertia {
        let mass = 0.5 + 0.75 * (self.next() + 1.0);
        let com = self.vec3(0.3);
        let d = self.vec3(0.02).abs() + Vector3::repeat(1e-3);
        let principal = Vector3::new(d.y + d.z, d.x + d.z, d.x + d.y);
        let r = Rotation3::from_scaled_axis(self.vec3(2.0)).into_inner();
        Inertia::new(
            mass,
            com,
            r * Matrix3::from_diagonal(&principal) * r.transpose(),
        )
    }
}

/// The random tree of the module documentation.
pub fn random_tree(p: &[f64], free_flyer: bool, mimic: bool, frames: bool) -> Model {
    let mut ps = Params { p, k: 0 };
    let mut b = ModelBuilder::new("random_tree");
    let root_kind = if free_flyer {
        JointKind::FreeFlyer
    } else {
        JointKind::Revolute { axis: ps.axis() }
    };
    let body = |b: &mut ModelBuilder, ps: &mut Params, parent, joint, kind, name| {
        b.add_body(parent, joint, kind, ps.placement(), ps.inertia(), name)
            .unwrap()
    };
    let root = body(&mut b, &mut ps, BodyId(0), "root", root_kind, "base");
    let kind = JointKind::Revolute { axis: ps.axis() };
    let b1 = body(&mut b, &mut ps, root, "j1", kind, "b1");
    let kind = JointKind::Prismatic { axis: ps.axis() };
    let b2 = body(&mut b, &mut ps, b1, "j2", kind, "b2");
    let fixed_child = ps.inertia().transformed(&ps.placement());
    b.add_inertia(b2, &fixed_child).unwrap();
    let kind = JointKind::Revolute { axis: ps.axis() };
    let b3 = body(&mut b, &mut ps, b2, "j3", kind, "b3");
    if frames {
        b.add_frame("tool", b3, ps.placement(), FrameKind::Operational)
            .unwrap();
    }
    let kind = JointKind::Revolute { axis: ps.axis() };
    let b4 = body(&mut b, &mut ps, b1, "j4", kind, "b4");
    let kind = JointKind::Revolute { axis: ps.axis() };
    let b5 = body(&mut b, &mut ps, b4, "j5", kind, "b5");
    if frames {
        b.add_frame("finger", b5, ps.placement(), FrameKind::Operational)
            .unwrap();
    }
    let armature = 0.05 * (ps.next() + 1.0);
    let props = JointProperties {
        armature,
        ..Default::default()
    };
    b.set_joint_properties(b3, props).unwrap();
    if mimic {
        let mimic = Mimic {
            mimicked: b3,
            multiplier: 1.5 * ps.next(),
            offset: ps.next(),
        };
        b.set_mimic(b5, mimic).unwrap();
    }
    b.build().unwrap()
}

/// A random state of `model` drawn from `p` starting at parameter `k`: `q` (entries `2 p`; with
/// a free flyer, `q[3..7]` then holds a unit quaternion drawn after them) and one
/// velocity-sized vector per entry of `scales` (entries `scale · p`), in that order.
pub fn random_state<const N: usize>(
    model: &Model,
    p: &[f64],
    k: usize,
    scales: [f64; N],
) -> (Vec<f64>, [Vec<f64>; N]) {
    let mut ps = Params { p, k };
    let mut q: Vec<f64> = (0..model.nq()).map(|_| 2.0 * ps.next()).collect();
    if model.nq() != model.nv() {
        let quat = UnitQuaternion::from_scaled_axis(ps.vec3(2.0));
        q[3..7].copy_from_slice(&[quat.i, quat.j, quat.k, quat.w]);
    }
    let vectors = scales.map(|scale| (0..model.nv()).map(|_| scale * ps.next()).collect());
    (q, vectors)
}
