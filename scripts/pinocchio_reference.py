#!/usr/bin/env python3
"""Pinocchio reference data for the tether-rbd cross-validation test.

For every bundled model (see MODELS below) this script draws seeded random states
(q within the joint limits, v, a, tau) and writes, per model,
``crates/tether-rbd/tests/data/pinocchio/MODEL.json`` holding the states and Pinocchio's

* ``rnea``               tau = RNEA(q, v, a)                       (pin.rnea)
* ``mass_matrix``        M(q), full symmetric, list of rows        (pin.crba fills the upper
                         triangle only; this script symmetrises it)
* ``aba``                qdd = ABA(q, v, tau)                      (pin.aba; for a model with
                         mimic joints, which pin.aba rejects, M⁻¹ (tau − h) instead)
* ``nonlinear_effects``  h(q, v) = C(q, v) v + g(q)                (pin.nonLinearEffects)
* ``gravity``            g(q)                                      (pin.computeGeneralizedGravity)
* ``frame_translation``  world position of the named frame         (data.oMf[id].translation)
* ``frame_rotation``     world_from_frame rotation, list of rows   (data.oMf[id].rotation)
* ``jacobian_world_aligned`` 6 x nv frame Jacobian, LOCAL_WORLD_ALIGNED, linear rows first
* ``jacobian_local``     6 x nv frame Jacobian, LOCAL
* ``frame_classical_acceleration_world_aligned``  J̇q̇ of the frame: pin.forwardKinematics(q, v, 0)
                         then pin.getFrameClassicalAcceleration(..., LOCAL_WORLD_ALIGNED),
                         [linear (classical), angular]
* ``rnea_dq``, ``rnea_dv``  dtau/dq, dtau/dv at (q, v, a), nv x nv lists of rows
                         (pin.computeRNEADerivatives; the q-derivative in the tangent space,
                         along pin.integrate(q, dq))
* ``aba_dq``, ``aba_dv``, ``aba_dtau``  dqdd/dq, dqdd/dv, dqdd/dtau = M⁻¹ at (q, v, tau)
                         (pin.computeABADerivatives; ``aba_dtau`` is data.Minv, symmetrised)

The five derivative keys are absent from the states of a model with mimic joints: Pinocchio 4.1's
computeRNEADerivatives and computeABADerivatives reject mimic joints ("This algorithm does not
support Joint Mimic type in the model"); tether-rbd's derivatives of that model are checked
against finite differences instead (crates/tether-rbd/tests/derivative_properties.rs).

Models: models/puma560.urdf, planar2.urdf, planar3.urdf, panda.urdf; the PUMA on a 25 kg
pedestal with a free-flyer root (PEDESTAL_URDF below, written next to the JSON: a free flyer on
the bundled massless root link would make M singular); and mimic_arm.urdf (committed next to the
JSON), a small test arm with two mimic joints, read with Pinocchio's mimic=True; and
models/humanoid.urdf (31 revolute joints in a tree on a free-flyer root, nv = 37; 6 states, see
STATES below).

Each state holds ``q``, ``v``, ``a``, ``tau`` and the keys above, which are exactly those of each
entry of ``results`` printed by
``cargo run --release -p tether-rbd --example eval -- MODEL.urdf STATES.json --frame NAME``
(add ``--free-flyer`` for the free-flyer model), so the two outputs compare key by key.

How to run (from anywhere; paths are relative to the repository root):

    pip install pin==4.1.0        # PyPI package "pin" = Pinocchio; numpy comes with it
    python3 scripts/pinocchio_reference.py                 # rewrites the committed JSON
    python3 scripts/pinocchio_reference.py --out DIR       # writes DIR/MODEL.json instead
    python3 scripts/pinocchio_reference.py --states 50     # states per model (default 50)

Generated with Pinocchio 4.1.0 (PyPI ``pin`` 4.1.0), Python 3.11, numpy 2.4. Floats are written with
Python's ``repr`` (shortest round-trip), so the JSON reproduces Pinocchio's doubles exactly.
The states depend only on the seed and numpy's PCG64 generator, so a rerun on another machine
regenerates the same states; the Rust test ``pinocchio_crosscheck`` reruns this script when
``python3 -c "import pinocchio"`` works and checks the numbers against the committed files.

Layout: as tether-rbd and Pinocchio, except for continuous joints, which Pinocchio represents by
(cos θ, sin θ) (nq = 2) and tether-rbd by θ: the JSON holds tether-rbd's q (one angle per
continuous joint) and its "nq"; "pinocchio_nq" is Pinocchio's.

Sampling: q uniform within [lower, upper] for bounded revolute/prismatic joints, uniform in
[-pi, pi] for continuous (unbounded) joints; a free-flyer root gets a position uniform in
[-1, 1]^3 and a uniformly random unit quaternion (x, y, z, w). v uniform in [-2, 2], a uniform in
[-4, 4], tau uniform in [-10, 10] (SI units, per coordinate).
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np
import pinocchio as pin

REPO = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_OUT = REPO / "crates" / "tether-rbd" / "tests" / "data" / "pinocchio"

# The free-flyer case. Every bundled URDF has a massless root link, and under a free flyer a
# massless root makes M singular (root and joint 1 counter-rotate with zero kinetic energy;
# Pinocchio's ABA then returns NaN). So the free-flyer model is the PUMA 560 standing on a
# 25 kg pedestal (a 0.3 x 0.3 x 0.6 m box whose centre is 0.3 m above the floor), written by
# this script next to the JSON from models/puma560.urdf.
PEDESTAL_URDF = "puma560_pedestal.urdf"
PEDESTAL_LINK = """<link name="base_link">
    <!-- added by scripts/pinocchio_reference.py: 25 kg pedestal, 0.3 x 0.3 x 0.6 m box -->
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="25.0"/>
      <inertia ixx="0.9375" ixy="0" ixz="0" iyy="0.9375" iyz="0" izz="0.375"/>
    </inertial>
  </link>"""
PEDESTAL_REL = "crates/tether-rbd/tests/data/pinocchio/" + PEDESTAL_URDF

# (output name, URDF path relative to the repository root, frame name, free-flyer root, seed)
MODELS = [
    ("puma560", "models/puma560.urdf", "tool", False, 5601),
    ("planar2", "models/planar2.urdf", "tip", False, 2002),
    ("planar3", "models/planar3.urdf", "tip", False, 3003),
    ("panda", "models/panda.urdf", "ee", False, 7007),
    ("puma560_free_flyer", PEDESTAL_REL, "tool", True, 5602),
    ("mimic_arm", "crates/tether-rbd/tests/data/pinocchio/mimic_arm.urdf", "tcp", False, 4004),
    ("humanoid", "models/humanoid.urdf", "l_palm", True, 3737),
]

# States of the models whose files would be large at the default count (nv = 37: about 170 kB
# per state); every other model gets --states.
STATES = {"humanoid": 6}

V_RANGE = 2.0
A_RANGE = 4.0
TAU_RANGE = 10.0


def has_mimic(urdf_path):
    return "<mimic" in urdf_path.read_text()


def load(urdf_path, free_flyer):
    mimic = has_mimic(urdf_path)
    if free_flyer:
        return pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer(), mimic)
    return pin.buildModelFromUrdf(str(urdf_path), mimic)


def sample_q(model, rng):
    """Returns (q in tether-rbd's layout, q in Pinocchio's layout).

    The layouts differ only for continuous joints: Pinocchio's unbounded revolute joint
    (JointModelRUB*) has nq = 2 (cos θ, sin θ); tether-rbd keeps one angle θ.
    """
    ours = []
    q_pin = np.zeros(model.nq)
    for jid in range(1, model.njoints):
        joint = model.joints[jid]
        if joint.nq == 0:  # mimic joint: no coordinate of its own
            continue
        iq = joint.idx_q
        short = joint.shortname()
        if short == "JointModelFreeFlyer":
            position = rng.uniform(-1.0, 1.0, 3)
            quat = rng.normal(size=4)
            quat /= np.linalg.norm(quat)
            q_pin[iq : iq + 7] = np.concatenate([position, quat])
            ours.extend(q_pin[iq : iq + 7])
        elif short.startswith("JointModelRUB"):
            theta = rng.uniform(-math.pi, math.pi)
            q_pin[iq : iq + 2] = (math.cos(theta), math.sin(theta))
            ours.append(theta)
        elif joint.nq == 1:
            lo = model.lowerPositionLimit[iq]
            hi = model.upperPositionLimit[iq]
            if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
                lo, hi = -math.pi, math.pi
            q_pin[iq] = rng.uniform(lo, hi)
            ours.append(q_pin[iq])
        else:
            sys.exit(f"unsupported joint {model.names[jid]} of type {short} (nq = {joint.nq})")
    return np.array(ours), q_pin


def rows(matrix):
    return [list(map(float, r)) for r in np.asarray(matrix)]


def vec(vector):
    return list(map(float, np.asarray(vector).ravel()))


def has_mimic_joint(model):
    return any(model.joints[j].nq == 0 for j in range(1, model.njoints))


def evaluate(model, data, frame_id, q, v, a, tau):
    out = {}
    out["rnea"] = vec(pin.rnea(model, data, q, v, a))
    # eigenpy returns an n x 1 matrix as a 1-D array: reshape to the documented shapes.
    m = np.array(pin.crba(model, data, q)).reshape(model.nv, model.nv)
    out["mass_matrix"] = rows(np.triu(m) + np.triu(m, 1).T)
    h = np.array(pin.nonLinearEffects(model, data, q, v))
    if has_mimic_joint(model):
        # Pinocchio 4.1's ABA rejects mimic joints: q̈ = M⁻¹ (τ − h) from its CRBA and NLE.
        out["aba"] = vec(np.linalg.solve(np.triu(m) + np.triu(m, 1).T, tau - h))
    else:
        out["aba"] = vec(pin.aba(model, data, q, v, tau))
    out["nonlinear_effects"] = vec(h)
    out["gravity"] = vec(pin.computeGeneralizedGravity(model, data, q))
    pin.framesForwardKinematics(model, data, q)
    placement = data.oMf[frame_id]
    out["frame_translation"] = vec(placement.translation)
    out["frame_rotation"] = rows(placement.rotation)
    jac_wa = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL_WORLD_ALIGNED)
    out["jacobian_world_aligned"] = rows(np.reshape(jac_wa, (6, model.nv)))
    jac_l = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL)
    out["jacobian_local"] = rows(np.reshape(jac_l, (6, model.nv)))
    pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
    acc = pin.getFrameClassicalAcceleration(model, data, frame_id, pin.LOCAL_WORLD_ALIGNED)
    out["frame_classical_acceleration_world_aligned"] = vec(acc.vector)
    if not has_mimic_joint(model):
        nv = model.nv
        # np.array copies: data.dtau_dq is overwritten by computeABADerivatives below.
        dq, dv, _ = pin.computeRNEADerivatives(model, data, q, v, a)
        out["rnea_dq"] = rows(np.array(dq).reshape(nv, nv))
        out["rnea_dv"] = rows(np.array(dv).reshape(nv, nv))
        ddq_dq, ddq_dv, minv = pin.computeABADerivatives(model, data, q, v, tau)
        out["aba_dq"] = rows(np.array(ddq_dq).reshape(nv, nv))
        out["aba_dv"] = rows(np.array(ddq_dv).reshape(nv, nv))
        minv = np.array(minv).reshape(nv, nv)
        out["aba_dtau"] = rows(np.triu(minv) + np.triu(minv, 1).T)
    return out


def nv_joint_names(model):
    return [model.names[j] for j in range(1, model.njoints) if model.joints[j].nv > 0]


def write_pedestal_urdf(out_dir):
    text = (REPO / "models" / "puma560.urdf").read_text()
    bare = '<link name="base_link"/>'
    if text.count(bare) != 1:
        sys.exit(f"models/puma560.urdf: expected one {bare!r} to replace")
    (out_dir / PEDESTAL_URDF).write_text(text.replace(bare, PEDESTAL_LINK))


def generate(name, urdf_rel, frame, free_flyer, seed, n_states, out_dir):
    # Generated models are read from the output directory, bundled ones from the repository.
    urdf_path = out_dir / PEDESTAL_URDF if urdf_rel == PEDESTAL_REL else REPO / urdf_rel
    model = load(urdf_path, free_flyer)
    data = model.createData()
    if not model.existFrame(frame):
        names = [f.name for f in model.frames]
        sys.exit(f"{urdf_rel}: no frame named {frame!r}; frames: {names}")
    frame_id = model.getFrameId(frame)
    rng = np.random.default_rng(seed)
    states = []
    q = []
    for _ in range(n_states):
        q, q_pin = sample_q(model, rng)
        v = rng.uniform(-V_RANGE, V_RANGE, model.nv)
        a = rng.uniform(-A_RANGE, A_RANGE, model.nv)
        tau = rng.uniform(-TAU_RANGE, TAU_RANGE, model.nv)
        entry = {"q": vec(q), "v": vec(v), "a": vec(a), "tau": vec(tau)}
        results = evaluate(model, data, frame_id, q_pin, v, a, tau)
        bad = [key for key, value in results.items() if not np.all(np.isfinite(value))]
        if bad:
            sys.exit(f"{name}: Pinocchio returned non-finite {bad} at q = {list(q_pin)}")
        entry.update(results)
        states.append(entry)
    header = {
        "generator": "scripts/pinocchio_reference.py",
        "pinocchio_version": pin.__version__,
        "model": name,
        "urdf": urdf_rel,
        "free_flyer": free_flyer,
        "frame": frame,
        "seed": seed,
        "gravity": vec(model.gravity.linear),
        "nq": len(q),
        "pinocchio_nq": model.nq,
        "nv": model.nv,
        "joint_names": nv_joint_names(model),
    }
    return header, states


def write(path, header, states):
    # One state per line: diffs of regenerated data stay readable.
    compact = {"separators": (",", ":")}
    head = json.dumps(header, **compact)[:-1]
    lines = [json.dumps(s, **compact) for s in states]
    text = head + ',"states":[\n' + ",\n".join(lines) + "\n]}\n"
    json.loads(text)  # sanity: valid JSON
    path.write_text(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT, help="output directory")
    parser.add_argument("--states", type=int, default=50, help="random states per model")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    write_pedestal_urdf(args.out)
    for name, urdf_rel, frame, free_flyer, seed in MODELS:
        n_states = STATES.get(name, args.states)
        header, states = generate(name, urdf_rel, frame, free_flyer, seed, n_states, args.out)
        path = args.out / f"{name}.json"
        write(path, header, states)
        print(f"{path}: nq = {header['nq']}, nv = {header['nv']}, {len(states)} states")


if __name__ == "__main__":
    main()
