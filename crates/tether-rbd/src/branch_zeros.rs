//! Which entries of a result buffer are known to be zero, so that a pass over a tree writes only
//! the entries its structure can make non-zero.
//!
//! The joint-space matrices of a tree (`M`, `C`, `∂τ/∂q`, `∂τ/∂q̇`) are zero at every pair of
//! joints of which neither is an ancestor of the other, and the joint-torque regressor is zero at
//! every joint that does not support the body of the column (Featherstone 2008, RBDA §6.5,
//! branch-induced sparsity). A pass that sets (`=`) every other entry leaves those zeros in place,
//! so after the first call on a model the buffer need not be zeroed again: [`BranchZeros`]
//! records for which model structure (`Model::structure_id`) a buffer holds them. With mimic
//! joints several joints add into one entry, so such a pass adds (`+=`) into a buffer zeroed on
//! every call.

use crate::model::Model;

/// The model structure whose branch zeros a buffer holds (0: none known).
#[derive(Clone, Copy, Debug)]
pub(crate) struct BranchZeros(u64);

impl BranchZeros {
    /// The record of a buffer that is all zero, as [`crate::Data::new`] allocates them.
    pub(crate) fn of_zeros(model: &Model) -> Self {
        Self(if model.has_mimic {
            0
        } else {
            model.structure_id
        })
    }

    /// Readies `buf` for a pass of `model`: zeroes it unless it holds `model`'s branch zeros.
    /// Returns `true` when the pass must add into its entries (mimic joints), `false` when it
    /// sets each of them once.
    pub(crate) fn prepare(&mut self, model: &Model, buf: &mut [f64]) -> bool {
        if model.has_mimic {
            buf.fill(0.0);
            self.0 = 0;
            true
        } else {
            if self.0 != model.structure_id {
                buf.fill(0.0);
                self.0 = model.structure_id;
            }
            false
        }
    }

    /// Records that a pass of `model` has just set every entry of the buffer.
    pub(crate) fn set_all(&mut self, model: &Model) {
        *self = Self::of_zeros(model);
    }
}

/// `entry` increased by `val` when `add` (a pass with mimic joints), else set to it.
#[inline(always)]
pub(crate) fn put(entry: &mut f64, val: f64, add: bool) {
    if add {
        *entry += val;
    } else {
        *entry = val;
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{BodyId, JointKind, ModelBuilder};
    use crate::{
        coriolis_matrix, crba, joint_torque_regressor, rnea_derivatives, slotine_li_regressor,
        Data, Inertia, Model,
    };
    use nalgebra::{DMatrix, Isometry3, Matrix3, Unit, Vector3};

    /// Every result with branch zeros, at one state.
    fn results(model: &Model, data: &mut Data) -> Vec<DMatrix<f64>> {
        let (q, v, a) = ([0.4, -0.7, 1.1], [0.3, 0.9, -0.5], [-1.2, 0.2, 0.8]);
        let (dq, dv) = rnea_derivatives(model, data, &q, &v, &a).unwrap();
        let (dq, dv) = (dq.clone(), dv.clone());
        vec![
            crba(model, data, &q).unwrap().clone(),
            coriolis_matrix(model, data, &q, &v).unwrap().clone(),
            joint_torque_regressor(model, data, &q, &v, &a)
                .unwrap()
                .clone(),
            slotine_li_regressor(model, data, &q, &v, &a, &v)
                .unwrap()
                .clone(),
            dq,
            dv,
        ]
    }

    #[test]
    fn data_of_another_structure_gives_the_same_results() {
        // a chain and a tree of three bodies: one `Data` fits both (same sizes)
        let axis = || JointKind::Revolute {
            axis: Unit::new_normalize(Vector3::new(0.3, -0.5, 1.0)),
        };
        let inertia = Inertia::new(1.2, Vector3::new(0.1, 0.2, 0.0), Matrix3::identity() * 0.02);
        let x = Isometry3::translation(0.2, 0.1, 0.3);
        let build = |tree: bool| {
            let mut b = ModelBuilder::new("three");
            let b1 = b
                .add_body(BodyId(0), "j1", axis(), x, inertia, "b1")
                .unwrap();
            let b2 = b.add_body(b1, "j2", axis(), x, inertia, "b2").unwrap();
            let p3 = if tree { b1 } else { b2 };
            b.add_body(p3, "j3", axis(), x, inertia, "b3").unwrap();
            b.build().unwrap()
        };
        let (chain, tree) = (build(false), build(true));
        let fresh = results(&tree, &mut Data::new(&tree));
        assert_eq!(fresh[0][(1, 2)], 0.0);
        let mut data = Data::new(&chain);
        let dense = results(&chain, &mut data);
        // the chain's joint-space matrices have no zero (the regressors have their own)
        for k in [0, 1, 4, 5] {
            assert!(dense[k].iter().all(|&x| x != 0.0), "result {k}");
        }
        assert_eq!(results(&tree, &mut data), fresh);
        // and once more on the data that now holds the tree's zeros
        assert_eq!(results(&tree, &mut data), fresh);
    }
}
