//! URDF loader: the bundled models, every typed error naming its element, element order, the rpy
//! convention, limits, mimic joints, fixed-child merging, free flyer, and a fuzz test on mutated
//! bundled files (no panic, finite inertias whenever a mutated file loads).

use std::path::PathBuf;

use nalgebra::{Isometry3, Matrix3, Vector3};
use proptest::prelude::*;
use tether_rbd::{
    forward_kinematics, frame_placement, BodyId, Data, FrameKind, JointKind, Model, RbdError,
};

const MODELS: [&str; 4] = ["puma560.urdf", "planar2.urdf", "planar3.urdf", "panda.urdf"];

fn model_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(name)
}

fn model_text(name: &str) -> String {
    std::fs::read_to_string(model_path(name)).expect("bundled model exists")
}

fn frame_names(model: &Model) -> Vec<&str> {
    model.frames().iter().map(|f| f.name.as_str()).collect()
}

/// A robot with the given body (links and joints) between `<robot>` tags.
fn robot(body: &str) -> String {
    format!(r#"<?xml version="1.0"?><robot name="test">{body}</robot>"#)
}

const MASSIVE: &str = r#"<inertial><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;

fn link(name: &str) -> String {
    format!(r#"<link name="{name}">{MASSIVE}</link>"#)
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>
        <axis xyz="0 0 1"/>{extra}</joint>"#
    )
}

fn load(body: &str) -> Result<Model, RbdError> {
    Model::from_urdf_str(&robot(body))
}

/// `Rz(y) Ry(p) Rx(r)` written out by hand.
fn rpy_matrix(r: f64, p: f64, y: f64) -> Matrix3<f64> {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

fn assert_isometry(x: &Isometry3<f64>, rotation: &Matrix3<f64>, translation: [f64; 3]) {
    let r = x.rotation.to_rotation_matrix().into_inner();
    assert!(
        (r - rotation).abs().max() < 1e-14,
        "rotation {r} != {rotation}"
    );
    let t = x.translation.vector - Vector3::from(translation);
    assert!(
        t.abs().max() < 1e-14,
        "translation {:?}",
        x.translation.vector
    );
}

#[test]
#[allow(clippy::approx_constant)] // the table's limits, not π/4
fn puma560_loads_with_expected_joints_and_frames() {
    let puma = Model::from_urdf_file(model_path("puma560.urdf")).unwrap();
    assert_eq!((puma.nq(), puma.nv(), puma.nbodies()), (6, 6, 6));
    let six: Vec<String> = (1..=6).map(|i| format!("joint{i}")).collect();
    assert_eq!(
        puma.joint_names(),
        six.iter().map(String::as_str).collect::<Vec<_>>()
    );
    for name in [
        "universe",
        "base_link",
        "link1",
        "link6",
        "dh1",
        "dh6",
        "flange",
        "tool",
    ] {
        puma.frame_id(name).unwrap();
    }
    let tool = puma.frame(puma.frame_id("tool").unwrap());
    assert_eq!(tool.body, puma.body_id("link6").unwrap());
    assert_isometry(
        &tool.body_from_frame,
        &Matrix3::identity(),
        [0.0, 0.0, 0.10],
    );
    assert_eq!(
        puma.joint_properties(BodyId(2)).lower,
        -0.785398,
        "limits from the table"
    );
    assert_eq!(puma.joint_properties(BodyId(2)).upper, 3.92699);
    assert_eq!(
        puma.joint_properties(BodyId(2)).velocity_limit,
        f64::INFINITY
    );
}

#[test]
fn planar_arms_load_with_expected_joints_and_frames() {
    let planar2 = Model::from_urdf_file(model_path("planar2.urdf")).unwrap();
    assert_eq!((planar2.nq(), planar2.nv()), (2, 2));
    assert_eq!(planar2.joint_names(), ["joint1", "joint2"]);
    assert_eq!(
        frame_names(&planar2),
        [
            "universe",
            "base_link",
            "link1",
            "link2",
            "tip_joint",
            "tip"
        ]
    );
    assert_eq!(planar2.joint_properties(BodyId(1)).lower, f64::NEG_INFINITY);

    let planar3 = Model::from_urdf_file(model_path("planar3.urdf")).unwrap();
    assert_eq!((planar3.nq(), planar3.nv()), (3, 3));
    assert_eq!(planar3.joint_names(), ["joint1", "joint2", "joint3"]);
    planar3.frame_id("tip").unwrap();
    let total: f64 = (1..=3).map(|b| planar3.inertia(BodyId(b)).mass).sum();
    assert!((total - 4.5).abs() < 1e-15);
}

#[test]
fn panda_loads_with_expected_joints_and_frames() {
    let panda = Model::from_urdf_file(model_path("panda.urdf")).unwrap();
    assert_eq!((panda.nq(), panda.nv()), (7, 7));
    let seven: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    assert_eq!(
        panda.joint_names(),
        seven.iter().map(String::as_str).collect::<Vec<_>>()
    );
    let ee = panda.frame(panda.frame_id("ee").unwrap());
    assert_eq!(ee.body, panda.body_id("panda_link7").unwrap());
    assert_isometry(&ee.body_from_frame, &Matrix3::identity(), [0.0, 0.0, 0.107]);
    let p4 = panda.joint_properties(BodyId(4));
    assert_eq!(
        (p4.lower, p4.upper, p4.effort_limit, p4.velocity_limit),
        (-3.0718, -0.0698, 87.0, 2.175)
    );
    assert_eq!(panda.inertia(BodyId(7)).mass, 0.735522);
}

#[test]
fn planar2_point_masses_sit_at_the_link_tips() {
    let model = Model::from_urdf_file(model_path("planar2.urdf")).unwrap();
    let l1 = model.inertia(BodyId(1));
    let l2 = model.inertia(BodyId(2));
    assert_eq!((l1.mass, l2.mass), (3.5, 1.5));
    assert_eq!(l1.com, Vector3::new(1.0, 0.0, 0.0));
    assert_eq!(l2.com, Vector3::new(0.8, 0.0, 0.0));
    assert_eq!(l1.inertia_com, Matrix3::zeros());
    // Joint axes horizontal: joint 1's z axis is world -y, its y axis world z (up).
    let r = model.parent_from_joint(BodyId(1)).rotation;
    assert!((r * Vector3::z() - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
    assert!((r * Vector3::y() - Vector3::z()).norm() < 1e-15);
}

/// `Rz(θ) Tz(d) Tx(a) Rx(α)` of standard DH, by hand.
fn standard_dh(theta: f64, d: f64, a: f64, alpha: f64) -> Isometry3<f64> {
    let (st, ct) = theta.sin_cos();
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(rpy_matrix(alpha, 0.0, theta));
    Isometry3::from_parts(
        nalgebra::Translation3::new(a * ct, a * st, d),
        nalgebra::UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

#[test]
fn puma_flange_and_dh_frames_follow_the_standard_dh_table() {
    use std::f64::consts::FRAC_PI_2;
    let model = Model::from_urdf_file(model_path("puma560.urdf")).unwrap();
    let table = [
        (0.67183, 0.0, FRAC_PI_2),
        (0.0, 0.4318, 0.0),
        (0.15005, 0.0203, -FRAC_PI_2),
        (0.4318, 0.0, FRAC_PI_2),
        (0.0, 0.0, -FRAC_PI_2),
        (0.0, 0.0, 0.0),
    ];
    let mut data = Data::new(&model);
    for q in [
        [0.0; 6],
        [0.3, -0.2, 0.5, 1.1, -0.7, 2.0],
        [-2.0, 1.5, -3.0, 0.4, 1.2, -4.0],
    ] {
        forward_kinematics(&model, &mut data, &q, None, None).unwrap();
        let mut x = Isometry3::identity();
        for (i, &(d, a, alpha)) in table.iter().enumerate() {
            x *= standard_dh(q[i], d, a, alpha);
            let frame = frame_placement(
                &model,
                &data,
                model.frame_id(&format!("dh{}", i + 1)).unwrap(),
            );
            let r = x.rotation.to_rotation_matrix().into_inner();
            assert_isometry(
                &frame,
                &r,
                [x.translation.x, x.translation.y, x.translation.z],
            );
        }
        let flange = frame_placement(&model, &data, model.frame_id("flange").unwrap());
        assert!((flange.to_homogeneous() - x.to_homogeneous()).abs().max() < 1e-14);
        let tool = frame_placement(&model, &data, model.frame_id("tool").unwrap());
        let expected = x.translation.vector + x.rotation * Vector3::new(0.0, 0.0, 0.10);
        assert!((tool.translation.vector - expected).norm() < 1e-14);
    }
}

#[test]
fn puma_link3_halves_merge_to_the_published_inertia() {
    let model = Model::from_urdf_file(model_path("puma560.urdf")).unwrap();
    let link3 = model.inertia(model.body_id("link3").unwrap());
    // Published: m = 4.8, COM (-0.0203, -0.0141, 0.070) and diag(0.066, 0.086, 0.0125) in DH
    // frame 3 = link3 * Tz(0.15005) Tx(0.0203) Rx(-pi/2).
    let rx = rpy_matrix(-std::f64::consts::FRAC_PI_2, 0.0, 0.0);
    let com = Vector3::new(0.0203, 0.0, 0.15005) + rx * Vector3::new(-0.0203, -0.0141, 0.070);
    let inertia = rx * Matrix3::from_diagonal(&Vector3::new(0.066, 0.086, 0.0125)) * rx.transpose();
    assert_eq!(link3.mass, 4.8);
    assert!((link3.com - com).norm() < 1e-15, "{}", link3.com);
    assert!(
        (link3.inertia_com - inertia).abs().max() < 1e-15,
        "{}",
        link3.inertia_com
    );
}

#[test]
fn missing_parent_or_child_link_is_named() {
    for (parent, child, missing) in [("nowhere", "a", "nowhere"), ("a", "ghost", "ghost")] {
        let err = load(&(link("a") + &joint("j", "revolute", parent, child, ""))).unwrap_err();
        assert_eq!(
            err,
            RbdError::UnknownLink {
                joint: "j".into(),
                link: missing.into()
            }
        );
    }
}

#[test]
fn two_roots_are_listed() {
    let body = link("a") + &link("b") + &link("c") + &joint("j", "revolute", "a", "b", "");
    assert_eq!(
        load(&body).unwrap_err(),
        RbdError::MultipleRoots {
            roots: vec!["a".into(), "c".into()]
        }
    );
}

#[test]
fn cycles_and_second_parents_are_not_trees() {
    let not_a_tree = |link: &str| RbdError::NotATree {
        link: link.into(),
        joint: "j2".into(),
    };
    let cases = [
        // b gets a second parent.
        (
            link("a")
                + &link("b")
                + &link("c")
                + &joint("j1", "revolute", "a", "b", "")
                + &joint("j2", "revolute", "c", "b", ""),
            not_a_tree("b"),
        ),
        // Every link has a parent: a pure cycle.
        (
            link("a")
                + &link("b")
                + &joint("j1", "revolute", "a", "b", "")
                + &joint("j2", "revolute", "b", "a", ""),
            RbdError::NoRoot,
        ),
        // A cycle beside a proper root.
        (
            link("r")
                + &link("a")
                + &link("b")
                + &joint("j0", "revolute", "r", "x", "")
                + &link("x")
                + &joint("j1", "revolute", "a", "b", "")
                + &joint("j2", "revolute", "b", "a", ""),
            not_a_tree("a"),
        ),
    ];
    for (body, expected) in cases {
        assert_eq!(load(&body).unwrap_err(), expected);
    }
    // A link that is its own parent.
    let body = link("a")
        + &link("b")
        + &joint("j1", "revolute", "a", "b", "")
        + &joint("j2", "revolute", "b", "b", "");
    assert!(matches!(load(&body).unwrap_err(), RbdError::NotATree { link, .. } if link == "b"));
}

#[test]
fn unsupported_and_unknown_joint_types_name_the_joint() {
    for kind in ["planar", "floating", "spherical", "hinge", ""] {
        let body = link("a") + &link("b") + &joint("the_joint", kind, "a", "b", "");
        assert_eq!(
            load(&body).unwrap_err(),
            RbdError::UnsupportedJoint {
                joint: "the_joint".into(),
                kind: kind.into()
            },
            "type `{kind}`"
        );
    }
}

#[test]
fn zero_length_axis_is_rejected() {
    let body = link("a")
        + &link("b")
        + r#"<joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
           <axis xyz="0 0 0"/></joint>"#;
    assert_eq!(
        load(&body).unwrap_err(),
        RbdError::InvalidAxis {
            joint: "j".into(),
            axis: [0.0, 0.0, 0.0]
        }
    );
}

fn link_with_inertia(name: &str, mass: &str, diag: [&str; 3]) -> String {
    format!(
        r#"<link name="{name}"><inertial><mass value="{mass}"/>
        <inertia ixx="{}" ixy="0" ixz="0" iyy="{}" iyz="0" izz="{}"/></inertial></link>"#,
        diag[0], diag[1], diag[2]
    )
}

#[test]
fn non_physical_inertias_name_the_link() {
    for (mass, diag, reason) in [
        ("-1", ["0.1", "0.1", "0.1"], "negative mass"),
        ("1", ["-0.1", "0.1", "0.1"], "positive semi-definite"),
        ("1", ["0.1", "0.1", "0.3"], "triangle inequality"),
    ] {
        let body = link("a")
            + &link_with_inertia("bad", mass, diag)
            + &joint("j", "revolute", "a", "bad", "");
        match load(&body).unwrap_err() {
            RbdError::NonPhysicalInertia { link, reason: r } => {
                assert_eq!(link, "bad");
                assert!(r.contains(reason), "{r}");
            }
            e => panic!("expected NonPhysicalInertia, got {e}"),
        }
    }
    // A fixed child is checked on its own, before merging into its parent.
    let body = link("a")
        + &link("b")
        + &link_with_inertia("bad", "1", ["0.1", "0.1", "0.3"])
        + &joint("j", "revolute", "a", "b", "")
        + &joint("f", "fixed", "b", "bad", "");
    assert!(
        matches!(load(&body).unwrap_err(), RbdError::NonPhysicalInertia { link, .. } if link == "bad")
    );
}

#[test]
fn massless_moving_leaf_is_rejected_but_massive_fixed_child_rescues_it() {
    let body = link("a") + r#"<link name="empty"/>"# + &joint("j", "revolute", "a", "empty", "");
    assert_eq!(
        load(&body).unwrap_err(),
        RbdError::MasslessLeaf {
            link: "empty".into()
        }
    );
    let body = link("a")
        + r#"<link name="empty"/>"#
        + &link("payload")
        + &joint("j", "revolute", "a", "empty", "")
        + &joint(
            "f",
            "fixed",
            "empty",
            "payload",
            r#"<origin xyz="0.5 0 0"/>"#,
        );
    let model = load(&body).unwrap();
    assert_eq!(model.inertia(BodyId(1)).mass, 1.0);
    assert_eq!(model.inertia(BodyId(1)).com, Vector3::new(0.5, 0.0, 0.0));
}

#[test]
fn malformed_text_and_numbers_are_typed_errors() {
    assert!(matches!(
        Model::from_urdf_str("<robot name=\"x\"><link"),
        Err(RbdError::UrdfParse(_))
    ));
    assert!(
        matches!(Model::from_urdf_str("<model/>"), Err(RbdError::UrdfParse(m)) if m.contains("<robot>"))
    );
    assert!(matches!(
        Model::from_urdf_file(model_path("no_such_model.urdf")),
        Err(RbdError::UrdfParse(m)) if m.contains("cannot read")
    ));
    for (origin, what) in [
        (r#"<origin xyz="0 x 1"/>"#, "joint `j` origin xyz"),
        (r#"<origin xyz="0 0 1 2"/>"#, "joint `j` origin xyz"),
        (r#"<origin rpy="0 nan 0"/>"#, "joint `j` origin rpy"),
        (r#"<origin xyz="1e400 0 0"/>"#, "joint `j` origin xyz"),
    ] {
        let body = link("a") + &link("b") + &joint("j", "revolute", "a", "b", origin);
        match load(&body).unwrap_err() {
            RbdError::InvalidValue { what: w, .. } => assert_eq!(w, what),
            e => panic!("{origin}: expected InvalidValue, got {e}"),
        }
    }
    let body = link("a")
        + &link_with_inertia("b", "1", ["0.1", "inf", "0.1"])
        + &joint("j", "revolute", "a", "b", "");
    assert!(
        matches!(load(&body).unwrap_err(), RbdError::InvalidValue { what, .. } if what.contains("link `b`"))
    );
    let body = link("a") + &link("a") + &joint("j", "revolute", "a", "b", "");
    assert_eq!(
        load(&body).unwrap_err(),
        RbdError::DuplicateName {
            what: "link",
            name: "a".into()
        }
    );
    let two_origins = r#"<origin xyz="0 0 1"/><origin xyz="0 0 2"/>"#;
    let body = link("a") + &link("b") + &joint("j", "revolute", "a", "b", two_origins);
    assert!(
        matches!(load(&body).unwrap_err(), RbdError::UrdfParse(m) if m.contains("more than one <origin>"))
    );
    let limit = r#"<limit lower="1" upper="-1" effort="1" velocity="1"/>"#;
    let body = link("a") + &link("b") + &joint("j", "revolute", "a", "b", limit);
    assert!(
        matches!(load(&body).unwrap_err(), RbdError::InvalidValue { what, .. } if what == "joint `j` limit")
    );
}

#[test]
fn deep_nesting_is_rejected_before_the_xml_reader_recurses() {
    let deep = "<a>".repeat(100_000) + &"</a>".repeat(100_000);
    let body = link("a") + &deep;
    assert!(matches!(load(&body).unwrap_err(), RbdError::UrdfParse(m) if m.contains("nested")));
    // Tags inside comments, CDATA and quoted values do not count.
    let hidden = format!(
        "<!-- {} --><link name=\"b\" note=\"{}\">{MASSIVE}</link>",
        "<x>".repeat(100),
        "<y>".repeat(100)
    );
    let body = link("a") + &hidden + &joint("j", "revolute", "a", "b", "");
    assert_eq!(load(&body).unwrap().nv(), 1);
}

#[test]
fn element_order_inside_tags_does_not_matter() {
    // <origin> after <geometry> in visual and collision, after <axis>/<limit> in the joint,
    // after <inertia> in the inertial; meshes and package:// paths are never opened.
    let body = r#"
      <link name="a"/>
      <link name="b">
        <visual><geometry><mesh filename="package://nowhere/meshes/b.dae"/></geometry>
          <origin xyz="9 9 9"/><material name="red"><color rgba="1 0 0 1"/></material></visual>
        <collision><geometry><box size="1 2 3"/></geometry><origin rpy="1 0 0"/></collision>
        <inertial><inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/><mass value="2"/>
          <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/></inertial>
      </link>
      <joint name="j" type="revolute">
        <limit effort="5" velocity="2" upper="1" lower="-1"/><axis xyz="0 2 0"/>
        <child link="b"/><origin xyz="1 2 3" rpy="0.3 -0.5 1.1"/><parent link="a"/>
      </joint>
      <gazebo reference="b"><material>Gazebo/Red</material></gazebo>
      <transmission name="t"><type>SimpleTransmission</type></transmission>"#;
    let model = load(body).unwrap();
    let b = model.body_id("b").unwrap();
    assert_isometry(
        model.parent_from_joint(b),
        &rpy_matrix(0.3, -0.5, 1.1),
        [1.0, 2.0, 3.0],
    );
    match model.joint_kind(b) {
        JointKind::Revolute { axis } => assert!((axis.into_inner() - Vector3::y()).norm() < 1e-15),
        k => panic!("{k:?}"),
    }
    let inertia = model.inertia(b);
    assert_eq!(inertia.mass, 2.0);
    assert!((inertia.com - Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15);
    // Inertial frame turned by +90° about z: its x axis is the link's y axis.
    let expected = Matrix3::from_diagonal(&Vector3::new(2.0, 1.0, 3.0));
    assert!(
        (inertia.inertia_com - expected).abs().max() < 1e-15,
        "{}",
        inertia.inertia_com
    );
    let props = model.joint_properties(b);
    assert_eq!(
        (
            props.lower,
            props.upper,
            props.effort_limit,
            props.velocity_limit
        ),
        (-1.0, 1.0, 5.0, 2.0)
    );
}

#[test]
fn rpy_is_fixed_axis_xyz_composed_through_fixed_joints() {
    // Two fixed joints in a row: frame placement = product of the two origins.
    let body = link("a")
        + &link("b")
        + r#"<link name="c"/><link name="d"/>"#
        + &joint("j", "revolute", "a", "b", "")
        + &joint(
            "f1",
            "fixed",
            "b",
            "c",
            r#"<origin xyz="0 0 1" rpy="0.7 0 0"/>"#,
        )
        + &joint(
            "f2",
            "fixed",
            "c",
            "d",
            r#"<origin xyz="0 1 0" rpy="0 0.4 -0.2"/>"#,
        );
    let model = load(&body).unwrap();
    let d = model.frame(model.frame_id("d").unwrap());
    assert_eq!(d.body, BodyId(1));
    assert_eq!(d.kind, FrameKind::Body);
    let r1 = rpy_matrix(0.7, 0.0, 0.0);
    let expected_r = r1 * rpy_matrix(0.0, 0.4, -0.2);
    let expected_t = Vector3::new(0.0, 0.0, 1.0) + r1 * Vector3::new(0.0, 1.0, 0.0);
    assert_isometry(
        &d.body_from_frame,
        &expected_r,
        [expected_t.x, expected_t.y, expected_t.z],
    );
    let f2 = model.frame(model.frame_id("f2").unwrap());
    assert_eq!(f2.kind, FrameKind::Fixed);
    assert_eq!(f2.body_from_frame, d.body_from_frame);
    // A pure yaw of 90°: x -> y.
    let body = link("a")
        + &link("b")
        + &joint(
            "j",
            "revolute",
            "a",
            "b",
            r#"<origin rpy="0 0 1.5707963267948966"/>"#,
        );
    let r = load(&body).unwrap().parent_from_joint(BodyId(1)).rotation;
    assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
}

#[test]
fn urdf_1_1_quaternion_origin_is_read() {
    // quat_xyzw of a 90° turn about x: (sin 45°, 0, 0, cos 45°).
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let text = format!(
        r#"<robot name="q" version="1.1">{}{}<joint name="j" type="revolute">
           <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
           <origin xyz="0 0 1" quat_xyzw="{h} 0 0 {h}"/></joint></robot>"#,
        link("a"),
        link("b")
    );
    let model = Model::from_urdf_str(&text).unwrap();
    let expected = rpy_matrix(std::f64::consts::FRAC_PI_2, 0.0, 0.0);
    let r = model
        .parent_from_joint(BodyId(1))
        .rotation
        .to_rotation_matrix()
        .into_inner();
    assert!((r - expected).abs().max() < 1e-12, "{r}");
}

#[test]
fn limits_and_dynamics_are_read() {
    let extra = r#"<limit lower="-0.5" upper="0.25" effort="30" velocity="4"/>
                   <dynamics damping="0.7" friction="0.2"/>"#;
    let body = link("a")
        + &link("b")
        + &link("c")
        + &joint("j1", "prismatic", "a", "b", extra)
        + &joint("j2", "continuous", "b", "c", extra);
    let model = load(&body).unwrap();
    let p = model.joint_properties(BodyId(1));
    assert_eq!(
        (p.lower, p.upper, p.effort_limit, p.velocity_limit),
        (-0.5, 0.25, 30.0, 4.0)
    );
    assert_eq!((p.damping, p.friction, p.armature), (0.7, 0.2, 0.0));
    assert!(matches!(
        model.joint_kind(BodyId(1)),
        JointKind::Prismatic { .. }
    ));
    let c = model.joint_properties(BodyId(2));
    assert_eq!(
        (c.lower, c.upper),
        (f64::NEG_INFINITY, f64::INFINITY),
        "continuous: no position limits"
    );
    assert_eq!((c.effort_limit, c.damping), (30.0, 0.7));
    // No <limit>: unlimited.
    let body = link("a") + &link("b") + &joint("j", "revolute", "a", "b", "");
    let p = *load(&body).unwrap().joint_properties(BodyId(1));
    assert_eq!(
        (p.lower, p.upper, p.velocity_limit),
        (f64::NEG_INFINITY, f64::INFINITY, f64::INFINITY)
    );
}

#[test]
fn children_are_visited_in_joint_name_order_like_urdfdom() {
    let body = link("root")
        + &link("x")
        + &link("y")
        + &joint("z_joint", "revolute", "root", "x", "")
        + &joint("a_joint", "revolute", "root", "y", "");
    let model = load(&body).unwrap();
    assert_eq!(model.joint_names(), ["a_joint", "z_joint"]);
    assert_eq!(model.body_name(BodyId(1)), "y");
}

#[test]
fn mimic_joint_is_not_a_dof() {
    let body = link("a")
        + &link("b")
        + &link("c")
        + &joint("lead", "revolute", "a", "b", "")
        + &joint(
            "follow",
            "revolute",
            "b",
            "c",
            r#"<origin xyz="1 0 0"/><mimic joint="lead" multiplier="-2" offset="0.3"/>"#,
        );
    let model = load(&body).unwrap();
    assert_eq!((model.nq(), model.nv()), (1, 1));
    assert_eq!(model.joint_names(), ["lead"]);
    let follow = model.body_id("c").unwrap();
    let mimic = model.mimic(follow).unwrap();
    assert_eq!(
        (mimic.mimicked, mimic.multiplier, mimic.offset),
        (BodyId(1), -2.0, 0.3)
    );
    assert_eq!(model.idx_q(follow), 0);
    // It moves as multiplier * q + offset: c = Rz(q) Tx(1) Rz(-2 q + 0.3), tip 0.5 along x of c.
    let with_tip = load(
        &(body.clone()
            + r#"<link name="tip"/>"#
            + &joint("t", "fixed", "c", "tip", r#"<origin xyz="0.5 0 0"/>"#)),
    )
    .unwrap();
    let mut data = Data::new(&with_tip);
    for q in [0.0, 0.4, -1.3] {
        forward_kinematics(&with_tip, &mut data, &[q], None, None).unwrap();
        let tip = frame_placement(&with_tip, &data, with_tip.frame_id("tip").unwrap());
        let qc = -2.0 * q + 0.3;
        let expected = Vector3::new(q.cos(), q.sin(), 0.0)
            + 0.5 * Vector3::new((q + qc).cos(), (q + qc).sin(), 0.0);
        assert!(
            (tip.translation.vector - expected).norm() < 1e-14,
            "q = {q}: {}",
            tip.translation.vector
        );
        assert_isometry(
            &tip,
            &rpy_matrix(0.0, 0.0, q + qc),
            [expected.x, expected.y, expected.z],
        );
    }
    // Default multiplier 1 and offset 0.
    let body = link("a")
        + &link("b")
        + &link("c")
        + &joint("lead", "revolute", "a", "b", "")
        + &joint("follow", "revolute", "b", "c", r#"<mimic joint="lead"/>"#);
    let m = *load(&body).unwrap().mimic(BodyId(2)).unwrap();
    assert_eq!((m.multiplier, m.offset), (1.0, 0.0));
    // A mimic of a fixed or unknown joint.
    let body = link("a")
        + &link("b")
        + &link("c")
        + &joint("lead", "fixed", "a", "b", "")
        + &joint("follow", "revolute", "b", "c", r#"<mimic joint="lead"/>"#);
    assert!(
        matches!(load(&body).unwrap_err(), RbdError::InvalidMimic { joint, mimicked, .. } if joint == "follow" && mimicked == "lead")
    );
}

#[test]
fn fixed_child_merge_preserves_mass_and_centre_of_mass() {
    let body = link("a")
        + r#"<link name="b"><inertial><origin xyz="0.2 0 0"/><mass value="2"/>
             <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
           <link name="c"><inertial><origin xyz="0 0.1 0"/><mass value="1"/>
             <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.06"/></inertial></link>"#
        + &joint("j", "revolute", "a", "b", "")
        + &joint(
            "f",
            "fixed",
            "b",
            "c",
            r#"<origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>"#,
        );
    let model = load(&body).unwrap();
    assert_eq!(model.nbodies(), 1);
    let merged = model.inertia(BodyId(1));
    assert_eq!(merged.mass, 3.0);
    // c's COM in b's frame: (0, 0, 0.5) + Rz(90°)(0, 0.1, 0) = (-0.1, 0, 0.5).
    let c_com = Vector3::new(-0.1, 0.0, 0.5);
    let b_com = Vector3::new(0.2, 0.0, 0.0);
    let com = (b_com * 2.0 + c_com) / 3.0;
    assert!((merged.com - com).norm() < 1e-15, "{}", merged.com);
    // Parallel-axis theorem by hand; c's inertia rotated by 90° about z swaps xx and yy.
    let pa =
        |d: Vector3<f64>, m: f64| (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m;
    let expected = Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.03))
        + pa(b_com - com, 2.0)
        + Matrix3::from_diagonal(&Vector3::new(0.05, 0.04, 0.06))
        + pa(c_com - com, 1.0);
    assert!(
        (merged.inertia_com - expected).abs().max() < 1e-15,
        "{}",
        merged.inertia_com
    );
    let c = model.frame(model.frame_id("c").unwrap());
    assert_isometry(
        &c.body_from_frame,
        &rpy_matrix(0.0, 0.0, std::f64::consts::FRAC_PI_2),
        [0.0, 0.0, 0.5],
    );
}

#[test]
fn free_flyer_root_and_fixed_base() {
    let text = model_text("panda.urdf");
    let floating = Model::from_urdf_str_with_free_flyer(&text).unwrap();
    assert_eq!(
        (floating.nq(), floating.nv(), floating.nbodies()),
        (14, 13, 8)
    );
    assert_eq!(floating.joint_names()[0], tether_rbd::FREE_FLYER_JOINT_NAME);
    assert!(matches!(
        floating.joint_kind(BodyId(1)),
        JointKind::FreeFlyer
    ));
    assert_eq!(floating.body_name(BodyId(1)), "panda_link0");
    // panda_link0 carries no inertia, but the arm hangs from it: the free body is not massless.
    let file = Model::from_urdf_file_with_free_flyer(model_path("planar3.urdf")).unwrap();
    assert_eq!((file.nq(), file.nv()), (10, 9));
    let fixed = Model::from_urdf_str(&text).unwrap();
    let root = fixed.frame(fixed.frame_id("panda_link0").unwrap());
    assert_eq!(root.body, BodyId(0));
}

/// One text mutation of the fuzz test.
#[derive(Clone, Debug)]
enum Mutation {
    DeleteChar(prop::sample::Index),
    DuplicateChar(prop::sample::Index),
    ReplaceChar(prop::sample::Index, char),
    DeleteLine(prop::sample::Index),
    DuplicateLine(prop::sample::Index),
    ReplaceNumber(prop::sample::Index, &'static str),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let chars = prop::sample::select(vec![
        '<', '>', '/', '"', '=', ' ', 'a', '0', '.', '-', 'e', '\n',
    ]);
    let numbers =
        prop::sample::select(vec!["nan", "-1", "1e400", "0", "inf", "-0", "", "1 2", "x"]);
    prop_oneof![
        any::<prop::sample::Index>().prop_map(Mutation::DeleteChar),
        any::<prop::sample::Index>().prop_map(Mutation::DuplicateChar),
        (any::<prop::sample::Index>(), chars).prop_map(|(i, c)| Mutation::ReplaceChar(i, c)),
        any::<prop::sample::Index>().prop_map(Mutation::DeleteLine),
        any::<prop::sample::Index>().prop_map(Mutation::DuplicateLine),
        (any::<prop::sample::Index>(), numbers).prop_map(|(i, n)| Mutation::ReplaceNumber(i, n)),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let chars: Vec<char> = text.chars().collect();
    let lines: Vec<&str> = text.lines().collect();
    match m {
        Mutation::DeleteChar(i) => {
            let k = i.index(chars.len());
            chars[..k].iter().chain(&chars[k + 1..]).collect()
        }
        Mutation::DuplicateChar(i) => {
            let k = i.index(chars.len());
            chars[..=k].iter().chain(&chars[k..]).collect()
        }
        Mutation::ReplaceChar(i, c) => {
            let k = i.index(chars.len());
            chars[..k]
                .iter()
                .chain(std::iter::once(c))
                .chain(&chars[k + 1..])
                .collect()
        }
        Mutation::DeleteLine(i) => {
            let k = i.index(lines.len());
            lines
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != k)
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n")
        }
        Mutation::DuplicateLine(i) => {
            let k = i.index(lines.len());
            let mut out = lines.clone();
            out.insert(k, lines[k]);
            out.join("\n")
        }
        Mutation::ReplaceNumber(i, replacement) => {
            // Numbers: maximal runs of digits, '.', 'e', '-' that contain a digit.
            let is_num = |c: char| c.is_ascii_digit() || c == '.' || c == '-' || c == 'e';
            let mut spans = Vec::new();
            let mut start = None;
            for (k, c) in chars.iter().enumerate() {
                match (is_num(*c), start) {
                    (true, None) => start = Some(k),
                    (false, Some(s)) => {
                        spans.push((s, k));
                        start = None;
                    }
                    _ => {}
                }
            }
            spans.retain(|&(s, e)| chars[s..e].iter().any(|c| c.is_ascii_digit()));
            if spans.is_empty() {
                return text.to_owned();
            }
            let (s, e) = spans[i.index(spans.len())];
            chars[..s].iter().collect::<String>()
                + replacement
                + &chars[e..].iter().collect::<String>()
        }
    }
}

fn assert_finite_model(model: &Model) {
    for b in 0..=model.nbodies() {
        let inertia = model.inertia(BodyId(b));
        assert!(inertia.mass.is_finite() && inertia.mass >= 0.0);
        assert!(inertia
            .com
            .iter()
            .chain(inertia.inertia_com.iter())
            .all(|x| x.is_finite()));
        if b > 0 {
            let x = model.parent_from_joint(BodyId(b));
            assert!(x
                .translation
                .vector
                .iter()
                .chain(x.rotation.coords.iter())
                .all(|v| v.is_finite()));
        }
    }
    for f in model.frames() {
        assert!(f
            .body_from_frame
            .translation
            .vector
            .iter()
            .all(|v| v.is_finite()));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn mutated_bundled_urdf_never_panics(
        which in 0..MODELS.len(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut text = model_text(MODELS[which]);
        for m in &mutations {
            text = apply(&text, m);
        }
        for free_flyer in [false, true] {
            let result = std::panic::catch_unwind(|| {
                if free_flyer {
                    Model::from_urdf_str_with_free_flyer(&text)
                } else {
                    Model::from_urdf_str(&text)
                }
            });
            prop_assert!(result.is_ok(), "loader panicked on mutations {:?}", mutations);
            if let Ok(Ok(model)) = result {
                assert_finite_model(&model);
            }
        }
    }
}
