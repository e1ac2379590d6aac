#!/usr/bin/env python3
"""Writes the generated benchmark models of models/: humanoid.urdf, binary_tree384.urdf and
chain384.urdf (see models/README.md). Deterministic: no randomness, every number a closed-form
function of the joint's position in the tree, printed with a fixed format, so running it again
reproduces the committed files byte for byte.

Usage: scripts/generate_tree_models.py [MODELS_DIR]   (default: the models/ beside scripts/)

Sibling joints are written in the alphabetical order of their names. Pinocchio's URDF parser
(through urdfdom, which keeps joints in a name-sorted map) numbers the joints depth first with
siblings in name order; tether-rbd numbers them depth first in file order. Written this way,
both number the joints, and so lay out q and v, identically.
"""

import math
import os
import sys


def fmt(x):
    """A number as URDF text, fixed format (the same bits on every run)."""
    s = f"{x:.6g}"
    return "0" if s == "-0" else s


def vec(v):
    return " ".join(fmt(x) for x in v)


def box_inertia(m, sx, sy, sz):
    """Principal moments of a solid box of mass m and sides sx, sy, sz about its centre."""
    return (
        m * (sy * sy + sz * sz) / 12.0,
        m * (sx * sx + sz * sz) / 12.0,
        m * (sx * sx + sy * sy) / 12.0,
    )


def cylinder_inertia(m, r, length, axis):
    """Principal moments of a solid cylinder of mass m, radius r, along coordinate axis `axis`."""
    along = m * r * r / 2.0
    across = m * (3.0 * r * r + length * length) / 12.0
    return tuple(along if k == axis else across for k in range(3))


def link_xml(name, mass=None, com=(0.0, 0.0, 0.0), moments=None):
    if mass is None:
        return f'  <link name="{name}"/>\n'
    ixx, iyy, izz = moments
    return (
        f'  <link name="{name}">\n'
        f"    <inertial>\n"
        f'      <origin xyz="{vec(com)}" rpy="0 0 0"/>\n'
        f'      <mass value="{fmt(mass)}"/>\n'
        f'      <inertia ixx="{fmt(ixx)}" ixy="0" ixz="0" iyy="{fmt(iyy)}" iyz="0" '
        f'izz="{fmt(izz)}"/>\n'
        f"    </inertial>\n"
        f"  </link>\n"
    )


AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


def joint_xml(name, parent, child, xyz, axis=None, rpy=(0.0, 0.0, 0.0), limit=None):
    kind = "fixed" if axis is None else "revolute"
    out = (
        f'  <joint name="{name}" type="{kind}">\n'
        f'    <parent link="{parent}"/>\n'
        f'    <child link="{child}"/>\n'
        f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
    )
    if axis is not None:
        lower, upper, effort, velocity = limit
        out += (
            f'    <axis xyz="{vec(AXES[axis])}"/>\n'
            f'    <limit lower="{fmt(lower)}" upper="{fmt(upper)}" effort="{fmt(effort)}" '
            f'velocity="{fmt(velocity)}"/>\n'
        )
    return out + "  </joint>\n"


HUMANOID_HEADER = """<?xml version="1.0"?>
<!--
  Humanoid-like benchmark tree, 31 revolute joints, written by scripts/generate_tree_models.py
  (do not edit by hand). Load it with a free-flyer root: tether_rbd
  `Model::from_urdf_file_with_free_flyer`, Pinocchio `buildModelFromUrdf(path,
  JointModelFreeFlyer())`; then nq = 38, nv = 37.

  Root link `pelvis`; two 6-DOF legs (hip yaw z, hip roll x, hip pitch y, knee y, ankle pitch y,
  ankle roll x), a 3-DOF torso (yaw z, pitch y, roll x) carrying `chest`, on it two 7-DOF arms
  (shoulder pitch y, roll x, yaw z, elbow y, wrist yaw z, pitch y, roll x) and a 2-DOF neck (yaw z,
  pitch y) carrying `head`. About 1.95 m tall and 76 kg: segment masses and lengths in the
  proportions of adult anthropometric tables (Winter, Biomechanics and Motor Control of Human
  Movement, 4th ed., Table 4.1), each segment a solid box or cylinder (principal axes along the link
  frame, inertia about the centre of mass), each actuator link a small cylinder. x forward, y
  left, z up, all joint angles zero = standing with arms down. Frames: `l_sole`, `r_sole`, `l_palm`,
  `r_palm` (massless fixed children), `head`.
-->
<robot name="humanoid">
"""


def humanoid():
    out = [HUMANOID_HEADER]
    out.append(link_xml("pelvis", 9.0, (0.0, 0.0, 0.0), box_inertia(9.0, 0.2, 0.3, 0.15)))
    rot = (-2.6, 2.6, 150.0, 8.0)
    # Legs (left first: "l_" < "r_" < "torso").
    for side, sy in (("l", 1.0), ("r", -1.0)):
        p = "pelvis"
        leg = [
            ("hip_yaw", "z", (0.0, sy * 0.09, -0.08), 1.0, (0.0, 0.0, -0.04), ("cyl", 0.05, 0.08, 2)),
            ("hip_roll", "x", (0.0, 0.0, -0.06), 1.2, (0.0, 0.0, 0.0), ("cyl", 0.05, 0.1, 0)),
            ("hip_pitch", "y", (0.0, 0.0, 0.0), 7.0, (0.0, 0.0, -0.18), ("box", 0.14, 0.14, 0.42)),
            ("knee", "y", (0.0, 0.0, -0.42), 3.2, (0.0, 0.0, -0.17), ("box", 0.1, 0.1, 0.42)),
            ("ankle_pitch", "y", (0.0, 0.0, -0.42), 0.4, (0.0, 0.0, 0.0), ("cyl", 0.04, 0.08, 1)),
            ("ankle_roll", "x", (0.0, 0.0, 0.0), 1.0, (0.04, 0.0, -0.05), ("box", 0.24, 0.1, 0.06)),
        ]
        for name, axis, xyz, m, com, shape in leg:
            child = f"{side}_{name}_link"
            lim = (-2.5, 2.5, 200.0, 8.0) if name in ("hip_pitch", "knee") else rot
            if name == "knee":
                lim = (0.0, 2.6, 250.0, 8.0)
            out.append(joint_xml(f"{side}_{name}", p, child, xyz, axis, limit=lim))
            out.append(link_xml(child, m, com, shape_inertia(m, shape)))
            p = child
        out.append(joint_xml(f"{side}_sole_joint", p, f"{side}_sole", (0.04, 0.0, -0.08)))
        out.append(link_xml(f"{side}_sole"))
    # Torso.
    p = "pelvis"
    torso = [
        ("torso_yaw", "z", (0.0, 0.0, 0.1), 1.0, (0.0, 0.0, 0.03), ("cyl", 0.06, 0.06, 2)),
        ("torso_pitch", "y", (0.0, 0.0, 0.06), 1.0, (0.0, 0.0, 0.0), ("cyl", 0.06, 0.12, 1)),
        ("torso_roll", "x", (0.0, 0.0, 0.0), 22.0, (0.0, 0.0, 0.2), ("box", 0.22, 0.34, 0.45)),
    ]
    for name, axis, xyz, m, com, shape in torso:
        child = "chest" if name == "torso_roll" else f"{name}_link"
        out.append(joint_xml(name, p, child, xyz, axis, limit=(-1.0, 1.0, 300.0, 6.0)))
        out.append(link_xml(child, m, com, shape_inertia(m, shape)))
        p = child
    # Arms and neck on the chest ("l_" < "neck" < "r_").
    for side in ("l", "neck", "r"):
        if side == "neck":
            neck = [
                ("neck_yaw", "z", (0.0, 0.0, 0.45), 0.5, (0.0, 0.0, 0.03), ("cyl", 0.04, 0.06, 2)),
                ("neck_pitch", "y", (0.0, 0.0, 0.06), 4.5, (0.02, 0.0, 0.12), ("box", 0.2, 0.16, 0.24)),
            ]
            p = "chest"
            for name, axis, xyz, m, com, shape in neck:
                child = "head" if name == "neck_pitch" else f"{name}_link"
                out.append(joint_xml(name, p, child, xyz, axis, limit=(-1.2, 1.2, 30.0, 6.0)))
                out.append(link_xml(child, m, com, shape_inertia(m, shape)))
                p = child
            continue
        sy = 1.0 if side == "l" else -1.0
        arm = [
            ("shoulder_pitch", "y", (0.0, sy * 0.2, 0.4), 0.8, (0.0, sy * 0.03, 0.0), ("cyl", 0.045, 0.08, 1)),
            ("shoulder_roll", "x", (0.0, sy * 0.04, 0.0), 0.6, (0.0, 0.0, 0.0), ("cyl", 0.045, 0.08, 0)),
            ("shoulder_yaw", "z", (0.0, 0.0, 0.0), 1.9, (0.0, 0.0, -0.14), ("cyl", 0.045, 0.28, 2)),
            ("elbow", "y", (0.0, 0.0, -0.3), 1.1, (0.0, 0.0, -0.12), ("cyl", 0.04, 0.26, 2)),
            ("wrist_yaw", "z", (0.0, 0.0, -0.26), 0.3, (0.0, 0.0, 0.0), ("cyl", 0.03, 0.05, 2)),
            ("wrist_pitch", "y", (0.0, 0.0, 0.0), 0.2, (0.0, 0.0, 0.0), ("cyl", 0.03, 0.05, 1)),
            ("wrist_roll", "x", (0.0, 0.0, 0.0), 0.45, (0.0, 0.0, -0.07), ("box", 0.04, 0.08, 0.16)),
        ]
        p = "chest"
        for name, axis, xyz, m, com, shape in arm:
            child = f"{side}_{name}_link"
            lim = (0.0, 2.6, 60.0, 8.0) if name == "elbow" else (-2.6, 2.6, 60.0, 8.0)
            out.append(joint_xml(f"{side}_{name}", p, child, xyz, axis, limit=lim))
            out.append(link_xml(child, m, com, shape_inertia(m, shape)))
            p = child
        out.append(joint_xml(f"{side}_palm_joint", p, f"{side}_palm", (0.0, 0.0, -0.1)))
        out.append(link_xml(f"{side}_palm"))
    out.append("</robot>\n")
    return "".join(out)


def shape_inertia(m, shape):
    if shape[0] == "box":
        return box_inertia(m, *shape[1:])
    _, r, length, axis = shape
    return cylinder_inertia(m, r, length, axis)


TREE_JOINTS = 384
CHAIN_JOINTS = 384


def binary_tree():
    """Heap-numbered: joint k (1..=384) carries link k, its parent is link k // 2 (link 0 the base);
    depth of joint k = floor(log2 k), 9 joints on the longest path."""
    out = [
        f"""<?xml version="1.0"?>
<!--
  Branched benchmark tree: {TREE_JOINTS} revolute joints in a binary tree, written by
  scripts/generate_tree_models.py (do not edit by hand). Fixed base `link000`.

  Joint `jK` (K = 001..{TREE_JOINTS}, zero-padded) carries link `linkK`; its parent is link K / 2
  (integer division; link 000 is the base), so joint K sits at depth floor(log2 K) and the longest
  path from the base holds 9 joints. Joint axes cycle z, y, x with the depth. The two children of a
  link sit 0.1 m along its x, 0.04 m to either side along y. Link K: a solid rod 0.1 m long along
  x, mass 1 / (1 + depth / 4) kg, centre of mass at (0.05, 0, 0). Frame `tip` on the last link.
-->
<robot name="binary_tree{TREE_JOINTS}">
""",
        link_xml("link000", 2.0, (0.0, 0.0, 0.0), box_inertia(2.0, 0.1, 0.1, 0.1)),
    ]
    for k in range(1, TREE_JOINTS + 1):
        depth = k.bit_length() - 1
        parent = k // 2
        if parent == 0:
            xyz = (0.0, 0.0, 0.1)
        else:
            xyz = (0.1, 0.04 if k % 2 == 0 else -0.04, 0.0)
        axis = "zyx"[depth % 3]
        m = 1.0 / (1.0 + depth / 4.0)
        out.append(
            joint_xml(f"j{k:03d}", f"link{parent:03d}", f"link{k:03d}", xyz, axis,
                      limit=(-3.0, 3.0, 100.0, 5.0))
        )
        out.append(link_xml(f"link{k:03d}", m, (0.05, 0.0, 0.0), cylinder_inertia(m, 0.02, 0.1, 0)))
    out.append(joint_xml("tip_joint", f"link{TREE_JOINTS:03d}", "tip", (0.1, 0.0, 0.0)))
    out.append(link_xml("tip"))
    out.append("</robot>\n")
    return "".join(out)


def chain():
    out = [
        f"""<?xml version="1.0"?>
<!--
  Serial benchmark chain: {CHAIN_JOINTS} revolute joints, written by scripts/generate_tree_models.py
  (do not edit by hand). Fixed base `link000`.

  Joint `jK` (K = 001..{CHAIN_JOINTS}) carries link `linkK` from link K - 1, 0.05 m along the
  parent's x; axes cycle z, y, x. Link K: a solid rod 0.05 m long along x, mass 1 kg, centre of
  mass at (0.025, 0, 0). Frame `tip` 0.05 m along x of the last link.
-->
<robot name="chain{CHAIN_JOINTS}">
""",
        link_xml("link000"),
    ]
    for k in range(1, CHAIN_JOINTS + 1):
        xyz = (0.0, 0.0, 0.05) if k == 1 else (0.05, 0.0, 0.0)
        axis = "zyx"[(k - 1) % 3]
        out.append(
            joint_xml(f"j{k:03d}", f"link{k - 1:03d}", f"link{k:03d}", xyz, axis,
                      limit=(-3.0, 3.0, 100.0, 5.0))
        )
        out.append(link_xml(f"link{k:03d}", 1.0, (0.025, 0.0, 0.0), cylinder_inertia(1.0, 0.01, 0.05, 0)))
    out.append(joint_xml("tip_joint", f"link{CHAIN_JOINTS:03d}", "tip", (0.05, 0.0, 0.0)))
    out.append(link_xml("tip"))
    out.append("</robot>\n")
    return "".join(out)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    models = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(here), "models")
    for name, text in (
        ("humanoid", humanoid()),
        (f"binary_tree{TREE_JOINTS}", binary_tree()),
        (f"chain{CHAIN_JOINTS}", chain()),
    ):
        with open(os.path.join(models, f"{name}.urdf"), "w", encoding="utf-8") as f:
            f.write(text)


if __name__ == "__main__":
    main()
