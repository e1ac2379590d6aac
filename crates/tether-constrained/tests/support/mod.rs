//! What the Jacobian tests share: the PUMA's URDF, the typed error behind an `EvalError` and
//! the allocation check of an analytic Jacobian (each test binary installs the counting
//! allocator of `tether_test_support`).

use tether_constrained::ConstrainedError;
use tether_dae::{EvalError, OdeSystem};
use tether_test_support::allocations;

/// The PUMA 560 of the workspace's models.
pub const PUMA_URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/puma560.urdf");

/// The [`ConstrainedError`] that `e` carries.
pub fn constrained_error(e: &EvalError) -> &ConstrainedError {
    e.downcast_ref::<ConstrainedError>()
        .expect("a ConstrainedError")
}

/// Evaluates the Jacobian of `ode` at `(t, y)` into `jac` twice and asserts that the second
/// evaluation allocates nothing (the first one is not counted: it may warm up buffers).
pub fn assert_jacobian_allocates_nothing(
    ode: &mut impl OdeSystem,
    t: f64,
    y: &[f64],
    jac: &mut faer::Mat<f64>,
) {
    for count in [false, true] {
        let before = allocations();
        ode.jacobian(t, y, jac.as_mut()).unwrap();
        if count {
            assert_eq!(allocations() - before, 0, "the Jacobian allocated");
        }
    }
}
