//! The models of the repository that the property tests load and the models of their cases
//! (included with `#[path]`, next to `random_tree.rs`); a missing or invalid file fails the
//! test.
#![allow(dead_code)]

use std::sync::LazyLock;

use tether_rbd::Model;

/// The PUMA 560 of `models/`.
pub static PUMA: LazyLock<Model> = LazyLock::new(|| bundled("models/puma560.urdf", false));
/// The Panda of `models/`.
pub static PANDA: LazyLock<Model> = LazyLock::new(|| bundled("models/panda.urdf", false));
/// The PUMA on a free-flying pedestal of the Pinocchio reference data.
pub static PEDESTAL: LazyLock<Model> = LazyLock::new(|| {
    bundled(
        "crates/tether-rbd/tests/data/pinocchio/puma560_pedestal.urdf",
        true,
    )
});
/// The arm with a mimic joint of the Pinocchio reference data.
pub static MIMIC_ARM: LazyLock<Model> = LazyLock::new(|| {
    bundled(
        "crates/tether-rbd/tests/data/pinocchio/mimic_arm.urdf",
        false,
    )
});

/// Which model a property-test case runs on: 0–3 the random trees of `random_tree.rs` from `p`
/// (free flyer × mimic), 4 the PUMA 560, 5 the Panda, 6 the PUMA on a free-flying pedestal, 7
/// the mimic arm.
pub fn case_model(which: u8, p: &[f64]) -> Model {
    match which {
        0..=3 => super::random_tree::random_tree(p, which & 1 == 1, which & 2 == 2, false),
        4 => PUMA.clone(),
        5 => PANDA.clone(),
        6 => PEDESTAL.clone(),
        _ => MIMIC_ARM.clone(),
    }
}

/// The URDF `file` (relative to the repository root), with a free-flyer root if `free_flyer`.
fn bundled(file: &str, free_flyer: bool) -> Model {
    let path = format!("{}/../../{file}", env!("CARGO_MANIFEST_DIR"));
    let model = if free_flyer {
        Model::from_urdf_file_with_free_flyer(&path)
    } else {
        Model::from_urdf_file(&path)
    };
    model.unwrap_or_else(|e| panic!("cannot load {path}: {e}"))
}
