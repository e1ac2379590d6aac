//! Helpers shared by the integration tests of this crate: the bundled models and frame
//! placements.
#![allow(dead_code)]

use std::sync::Arc;

use nalgebra::Isometry3;
use tether_rbd::{forward_kinematics, frame_placement, Data, Model};

/// The Panda's home pose.
pub const PANDA_HOME: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

/// The path of a file under `models/`.
pub fn model_path(name: &str) -> String {
    format!("{}/../../models/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// A bundled URDF model.
pub fn model(name: &str) -> Arc<Model> {
    Arc::new(Model::from_urdf_file(model_path(name)).unwrap())
}

/// The world placement of `frame` at q.
pub fn placement(model: &Model, frame: &str, q: &[f64]) -> Isometry3<f64> {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q, None, None).unwrap();
    frame_placement(model, &data, model.frame_id(frame).unwrap())
}
