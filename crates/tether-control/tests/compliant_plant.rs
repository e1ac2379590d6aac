//! The compliant plant's joint friction and second contact.

use nalgebra::{Isometry3, Vector6};
use tether_control::{CompliantPlant, ControlError, Plant, PlantOutput, SpringDamperSurface};
use tether_rbd::{aba, Data};

mod support;

fn far_floor() -> SpringDamperSurface {
    SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, -10.0),
        stiffness: 1e4,
        damping: 0.0,
    }
}

#[test]
fn joint_friction_opposes_the_applied_torque() {
    let model = support::model("planar3.urdf");
    let (fv, fc) = ([0.5, 0.3, 0.2], [1.0, 0.8, 0.0]);
    let mut plant = CompliantPlant::new(model.clone(), "tip", far_floor())
        .unwrap()
        .with_joint_friction(&fv, &fc)
        .unwrap();
    let (q, v, tau) = ([0.3, -0.4, 0.5], [0.7, -1.1, 0.0], [2.0, -1.0, 0.5]);
    let mut out = PlantOutput::new(3, 0);
    plant.dynamics(0.0, &q, &v, &tau, None, &mut out).unwrap();
    let sign = [1.0, -1.0, 0.0];
    let effective: Vec<f64> = (0..3)
        .map(|j| tau[j] - fv[j] * v[j] - fc[j] * sign[j])
        .collect();
    let mut data = Data::new(&model);
    let expected = aba(&model, &mut data, &q, &v, &effective).unwrap();
    assert!((&out.vdot - expected).amax() < 1e-12);
    assert_eq!(out.wrench, Vector6::zeros());
    assert!(matches!(
        CompliantPlant::new(model.clone(), "tip", far_floor())
            .unwrap()
            .with_joint_friction(&[0.1, -0.1, 0.0], &fc),
        Err(ControlError::InvalidOption { .. })
    ));
    assert!(matches!(
        CompliantPlant::new(model, "tip", far_floor())
            .unwrap()
            .with_joint_friction(&[0.1; 2], &fc),
        Err(ControlError::DimensionMismatch { .. })
    ));
}

#[test]
fn a_coulomb_band_makes_the_friction_linear_near_zero_velocity() {
    // sat(q̇ / v_s) with v_s = 0.01 rad/s: q̇ = 0.005 gives half of f_c, −0.5 the full −f_c.
    let model = support::model("planar3.urdf");
    let (fv, fc) = ([0.0; 3], [1.0, 0.8, 0.6]);
    let mut plant = CompliantPlant::new(model.clone(), "tip", far_floor())
        .unwrap()
        .with_joint_friction(&fv, &fc)
        .unwrap()
        .with_coulomb_band(0.01)
        .unwrap();
    let (q, v, tau) = ([0.3, -0.4, 0.5], [0.005, -0.5, 0.0], [2.0, -1.0, 0.5]);
    let mut out = PlantOutput::new(3, 0);
    plant.dynamics(0.0, &q, &v, &tau, None, &mut out).unwrap();
    let effective = [tau[0] - 0.5 * fc[0], tau[1] + fc[1], tau[2]];
    let mut data = Data::new(&model);
    let expected = aba(&model, &mut data, &q, &v, &effective).unwrap();
    assert!((&out.vdot - expected).amax() < 1e-12);
    for band in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            CompliantPlant::new(model.clone(), "tip", far_floor())
                .unwrap()
                .with_coulomb_band(band),
            Err(ControlError::InvalidOption { .. })
        ));
    }
}

#[test]
fn the_second_contact_force_is_reported_as_multiplier_rows() {
    let model = support::model("planar3.urdf");
    let q = [0.3, -0.4, 0.5];
    let elbow = support::placement(&model, "link2", &q).translation.vector;
    // A floor 1 cm above the elbow: 1 cm of penetration at 2e3 N/m pushes with 20 N up.
    let floor = SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, elbow.z + 0.01),
        stiffness: 2e3,
        damping: 0.0,
    };
    let mut plant = CompliantPlant::new(model, "tip", far_floor())
        .unwrap()
        .with_second_contact("link2", floor)
        .unwrap();
    assert_eq!(plant.multiplier_names(), ["f2x", "f2y", "f2z"]);
    let mut out = PlantOutput::new(3, 3);
    plant
        .dynamics(0.0, &q, &[0.0; 3], &[0.0; 3], None, &mut out)
        .unwrap();
    assert!(
        (out.lambda[2] - 20.0).abs() < 1e-9 && out.lambda[0].abs() < 1e-12,
        "{:?}",
        out.lambda
    );
}
