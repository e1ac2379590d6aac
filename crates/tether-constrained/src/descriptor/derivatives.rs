//! The derivative hooks of the descriptor model's `tether_dae::MechanicalSystem`
//! implementation (docs/theory/constraint-derivatives.md):
//!
//! ```text
//! ∂f/∂q = ∂τ/∂q − ∂h/∂q,   ∂f/∂v = ∂τ/∂v − ∂h/∂v,   h(q, v) = RNEA(q, v, 0)
//! ∂(M w)/∂q = ∂RNEA/∂q (q, 0, w) − ∂RNEA/∂q (q, 0, 0)      (RNEA(q, 0, w) = M w + g)
//! ```
//!
//! from `tether_rbd::rnea_derivatives` (Carpentier & Mansard 2018); without velocity terms
//! (`h = g(q)`, [`super::DescriptorOptions::velocity_terms`] off) `∂h/∂q = ∂RNEA/∂q (q, 0, 0)`
//! and `∂h/∂v = 0`. `∂τ/∂q`, `∂τ/∂v` come from [`super::TorqueInput::torque_jacobians`]; the
//! constraint blocks from the [`crate::ConstraintStack`] derivative methods.
//!
//! Allocation: none (every buffer is in the [`DescriptorData`]).

use faer::MatMut;
use nalgebra::DMatrix;
use tether_dae::{EvalError, EvalResult};
use tether_rbd::{rnea_derivatives, Data, Model};

use super::{copy_into, eval_err, DescriptorData, DescriptorSystem, TorqueInput};
use crate::{ConstrainedError, ConstraintData, ConstraintStack};

/// A stack derivative method of a product with a vector `x` at `(t, q)`:
/// [`ConstraintStack::jacobian_product_derivative`] (`x = w`) or
/// [`ConstraintStack::jacobian_transpose_product_derivative`] (`x = μ`).
type ProductDerivative = for<'d> fn(
    &ConstraintStack,
    &Model,
    &mut Data,
    &'d mut ConstraintData,
    f64,
    &[f64],
    &[f64],
) -> Result<&'d ConstraintData, ConstrainedError>;

impl<U: TorqueInput> DescriptorSystem<U> {
    /// Writes `∂f/∂q`, `∂f/∂v` of `f = τ − h` (module documentation).
    pub(super) fn forces_derivatives(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        mut df_dq: MatMut<'_, f64>,
        mut df_dv: MatMut<'_, f64>,
    ) -> Result<(), ConstrainedError> {
        let model = &self.descriptor.model;
        let velocity_terms = self.descriptor.options.velocity_terms;
        let DescriptorData {
            rbd,
            zero_v,
            dtau_dq,
            dtau_dv,
            ..
        } = &mut self.data;
        dtau_dq.fill(0.0);
        dtau_dv.fill(0.0);
        self.input.torque_jacobians(t, q, v, dtau_dq, dtau_dv)?;
        let velocity = if velocity_terms { v } else { zero_v.as_slice() };
        let (dh_dq, dh_dv) = rnea_derivatives(model, rbd, q, velocity, zero_v.as_slice())?;
        for j in 0..dh_dq.ncols() {
            for i in 0..dh_dq.nrows() {
                df_dq[(i, j)] = dtau_dq[(i, j)] - dh_dq[(i, j)];
                let dh = if velocity_terms { dh_dv[(i, j)] } else { 0.0 };
                df_dv[(i, j)] = dtau_dv[(i, j)] - dh;
            }
        }
        Ok(())
    }

    /// Writes `∂(M(q) w)/∂q` (module documentation).
    pub(super) fn mass_product_derivative(
        &mut self,
        q: &[f64],
        w: &[f64],
        mut out: MatMut<'_, f64>,
    ) -> Result<(), ConstrainedError> {
        let model = &self.descriptor.model;
        let DescriptorData { rbd, zero_v, .. } = &mut self.data;
        let zero = zero_v.as_slice();
        let (with_w, _) = rnea_derivatives(model, rbd, q, zero, w)?;
        for j in 0..with_w.ncols() {
            for i in 0..with_w.nrows() {
                out[(i, j)] = with_w[(i, j)];
            }
        }
        let (gravity, _) = rnea_derivatives(model, rbd, q, zero, zero)?;
        for j in 0..gravity.ncols() {
            for i in 0..gravity.nrows() {
                out[(i, j)] -= gravity[(i, j)];
            }
        }
        Ok(())
    }

    /// Runs the stack method `f` (a derivative method, a full evaluation at `(t, q)`) on this
    /// system's model and data; its last argument is a zero velocity. The position cache
    /// (`positions_at`) then holds `(t, q)`.
    pub(super) fn with_stack<'s>(
        &'s mut self,
        (t, q): (f64, &[f64]),
        f: impl FnOnce(
            &ConstraintStack,
            &Model,
            &mut Data,
            &'s mut ConstraintData,
            &[f64],
        ) -> Result<&'s ConstraintData, ConstrainedError>,
    ) -> Result<&'s ConstraintData, EvalError> {
        let (model, stack) = (&self.descriptor.model, &self.descriptor.stack);
        let DescriptorData {
            rbd,
            constraints,
            zero_v,
            ..
        } = &mut self.data;
        self.positions_at.valid = false;
        let c = f(stack, model, rbd, constraints, zero_v.as_slice()).map_err(eval_err)?;
        self.positions_at.set(t, q);
        Ok(c)
    }

    /// Runs the stack product derivative `method` with `x` at `(t, q)` ([`Self::with_stack`])
    /// and copies its block `block` of the constraint data into `out`.
    pub(super) fn product_derivative(
        &mut self,
        (t, q, x): (f64, &[f64], &[f64]),
        method: ProductDerivative,
        block: fn(&ConstraintData) -> &DMatrix<f64>,
        out: MatMut<'_, f64>,
    ) -> EvalResult {
        let c = self.with_stack((t, q), |s, model, rbd, c, _| {
            method(s, model, rbd, c, t, q, x)
        })?;
        copy_into(block(c), out);
        Ok(())
    }

    /// [`crate::ConstraintStack::evaluate_derivatives`] at `(t, q, v)` (`v = None`: zero) into
    /// this system's data.
    pub(super) fn constraint_derivatives(
        &mut self,
        t: f64,
        q: &[f64],
        v: Option<&[f64]>,
    ) -> Result<&ConstraintData, EvalError> {
        self.with_stack((t, q), |s, model, rbd, c, zero| {
            s.evaluate_derivatives(model, rbd, c, t, q, v.unwrap_or(zero))
        })
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::DVector;
    use tether_dae::mechanical::{check_derivatives, DerivativeCheck};
    use tether_dae::problems::WithoutDerivatives;
    use tether_dae::{DaeError, MechanicalSystem};

    use crate::constraints::helix_machining;
    use crate::test_models::{generic_state, peg_stack, puma};
    use crate::{
        ConstrainedError, ConstraintStack, DescriptorModel, DescriptorOptions, HeldTorque,
    };

    fn descriptor(stack: ConstraintStack, velocity_terms: bool) -> DescriptorModel {
        let options = DescriptorOptions {
            velocity_terms,
            ..Default::default()
        };
        DescriptorModel::new(puma(), stack, options).unwrap()
    }

    fn machining_stack() -> ConstraintStack {
        let model = puma();
        let mut stack = ConstraintStack::new(&model);
        stack
            .extend(
                &model,
                helix_machining("tool", 0.4, 0.03, nalgebra::Vector3::x()).unwrap(),
            )
            .unwrap();
        stack
    }

    /// The peg constraints and a rheonomic row (`∂Φ_t/∂q ≠ 0`).
    fn rheonomic_stack() -> ConstraintStack {
        let model = puma();
        let mut stack = peg_stack(&model).1;
        let plane = crate::constraint::testing::TurningPlane {
            o: nalgebra::Vector3::new(0.5, 0.1, 0.4),
            n0: nalgebra::Vector3::new(0.0, 0.6, 0.8),
            w: 0.9,
        };
        stack.push(&model, Box::new(plane)).unwrap();
        stack
    }

    /// The default check (relative and absolute tolerance 1e-6) at two states of each system
    /// (peg in hole, helix machining, peg with a rheonomic row).
    #[test]
    fn derivative_check_passes_on_the_peg_and_machining_systems() {
        let tau = DVector::from_column_slice(&[1.0, -2.0, 3.0, 0.5, -0.25, 0.1]);
        let (q1, v1, _) = generic_state();
        let (q0, _) = peg_stack(&puma());
        let v0 = [0.2, -0.1, 0.3, 0.4, -0.2, 0.1];
        for velocity_terms in [true, false] {
            let stacks = [peg_stack(&puma()).1, machining_stack(), rheonomic_stack()];
            for stack in stacks {
                let mut system =
                    descriptor(stack, velocity_terms).system(HeldTorque::new(tau.clone()));
                assert!(system.has_derivatives());
                for (q, v) in [(q0, v0), (q1, v1)] {
                    check_derivatives(&mut system, 0.3, &q, &v, &DerivativeCheck::default())
                        .unwrap_or_else(|e| panic!("velocity_terms {velocity_terms}: {e}"));
                }
            }
        }
    }

    /// Every formulation runs with its derivative check on (first evaluation compared with
    /// central differences) and forms its matrices without a finite-difference column.
    #[test]
    fn formulations_with_the_derivative_check_integrate_the_peg_system() {
        use tether_dae::mechanical::{GglDae, Index1Ode, OverdeterminedMechanical};
        use tether_dae::{
            Bdf, BdfDae, BdfOptions, DaeIntegrator, Odassl, OdasslOptions, OdeIntegrator,
        };
        let model = puma();
        let (q0, stack) = peg_stack(&model);
        let mut data = tether_rbd::Data::new(&model);
        let hold = tether_rbd::gravity_torques(&model, &mut data, &q0)
            .unwrap()
            .clone();
        let tau = hold + DVector::from_column_slice(&[0.5, -0.4, 0.3, 0.2, -0.1, 0.1]);
        let system = descriptor(stack, true).system(HeldTorque::new(tau));
        let check = DerivativeCheck::default();
        let t_out = [0.01, 0.02];
        let (v0, y0) = ([0.0; 6], [q0, [0.0; 6]].concat());
        let options = || BdfOptions::with_tolerances(1e-8, 1e-8);

        let mut ode = Index1Ode::new(system.clone())
            .with_derivative_check(check)
            .unwrap();
        let sol = Bdf::new(options())
            .unwrap()
            .solve(&mut ode, 0.0, &y0, &t_out)
            .unwrap();
        assert_eq!(sol.stats.fd_evals, 0, "index 1");

        let mut ggl = GglDae::new(system.clone())
            .with_derivative_check(check)
            .unwrap();
        let dim = 12 + 2 * 4;
        let (mut y, mut yp) = (vec![0.0; dim], vec![0.0; dim]);
        ggl.consistent_derivative(0.0, &q0, &v0, &mut y, &mut yp)
            .unwrap();
        let ggl_options = BdfOptions {
            variable_index: Some(ggl.variable_index()),
            suppress_algebraic: true,
            ..options()
        };
        let sol = BdfDae::new(ggl_options)
            .unwrap()
            .solve(&mut ggl, 0.0, &y, &yp, &t_out)
            .unwrap();
        assert_eq!(sol.stats.fd_evals, 0, "ggl");

        let mut od = OverdeterminedMechanical::new(system)
            .with_derivative_check(check)
            .unwrap();
        let (mut y, mut yp) = (vec![0.0; 12], vec![0.0; 12]);
        od.consistent_derivative(0.0, &q0, &v0, &mut y, &mut yp)
            .unwrap();
        let odassl = OdasslOptions {
            bdf: options(),
            ..Default::default()
        };
        let sol = Odassl::new(odassl)
            .unwrap()
            .solve(&mut od, 0.0, &y, &yp, &t_out)
            .unwrap();
        assert_eq!(sol.stats.fd_evals, 0, "odassl");
    }

    /// A wrong hook is caught: the check compares with central differences of the callbacks.
    #[test]
    fn a_wrong_torque_derivative_is_a_derivative_mismatch() {
        #[derive(Debug)]
        struct Spring;
        impl crate::TorqueInput for Spring {
            fn torque(
                &mut self,
                _t: f64,
                q: &[f64],
                _v: &[f64],
                tau: &mut [f64],
            ) -> Result<(), ConstrainedError> {
                for (t, q) in tau.iter_mut().zip(q) {
                    *t = -3.0 * q;
                }
                Ok(())
            }
            fn has_derivatives(&self) -> bool {
                true
            }
            // Claims a held torque: ∂τ/∂q = 0 instead of −3·1.
            fn torque_jacobians(
                &mut self,
                _t: f64,
                _q: &[f64],
                _v: &[f64],
                _dtau_dq: &mut nalgebra::DMatrix<f64>,
                _dtau_dv: &mut nalgebra::DMatrix<f64>,
            ) -> Result<(), ConstrainedError> {
                Ok(())
            }
        }
        let (q, v, _) = generic_state();
        let mut system = descriptor(peg_stack(&puma()).1, true).system(Spring);
        let r = check_derivatives(&mut system, 0.0, &q, &v, &DerivativeCheck::default());
        assert!(
            matches!(r, Err(DaeError::DerivativeMismatch { block: "df_dq", .. })),
            "{r:?}"
        );
    }

    #[test]
    fn closures_have_no_derivatives_and_hidden_hooks_stay_hidden() {
        let zero =
            |_: f64, _: &[f64], _: &[f64], tau: &mut [f64]| -> Result<(), ConstrainedError> {
                tau.fill(0.0);
                Ok(())
            };
        let dm = descriptor(peg_stack(&puma()).1, true);
        let mut system = dm.system(zero);
        assert!(!system.has_derivatives());
        let mut a = faer::Mat::<f64>::zeros(6, 6);
        let mut b = faer::Mat::<f64>::zeros(6, 6);
        let (q, v, _) = generic_state();
        let e = system
            .forces_jacobians(0.0, &q, &v, a.as_mut(), b.as_mut())
            .unwrap_err();
        assert!(matches!(
            e.downcast_ref::<ConstrainedError>(),
            Some(ConstrainedError::DerivativesNotProvided { .. })
        ));
        let hidden = WithoutDerivatives(dm.system(HeldTorque::new(DVector::zeros(6))));
        assert!(!hidden.has_derivatives());
    }
}
