"""Words for what the figures and reports show: axis labels with units from the column names (for
any number of joints), controller and variant names, run labels that tell runs apart."""

import collections
import re

# Per-joint columns: the name with <j> for the joint number -> the label with {j}.
_PER_JOINT = [
    ("rms_q_err_<j>_rad", "RMS angle error, joint {j} (rad)"),
    ("rms_dq_err_<j>_rad_s", "RMS angular velocity error, joint {j} (rad/s)"),
    ("rms_tau_applied_<j>_Nm", "RMS applied (saturated) torque, joint {j} (N·m)"),
    ("rms_tau_<j>_Nm", "RMS torque, joint {j} (N·m)"),
    ("max_tau_<j>_Nm", "max |torque|, joint {j} (N·m)"),
    ("saturated_time_<j>_s", "time saturated in the lap, joint {j} (s)"),
    ("tau_<j>_Nm", "torque, joint {j} (N·m)"),
    ("q_<j>_rad", "angle, joint {j} (rad)"),
    ("dq_<j>_rad_s", "angular velocity, joint {j} (rad/s)"),
    ("q_des_<j>_rad", "desired angle, joint {j} (rad)"),
    ("dq_des_<j>_rad_s", "desired angular velocity, joint {j} (rad/s)"),
]
_PER_JOINT_RE = [(re.compile("^" + re.escape(name).replace("<j>", "([0-9]+)") + "$"), label)
                 for name, label in _PER_JOINT]

# Columns and config keys without a joint number.
COLUMN_LABELS = {
    "rms_pos_err_m": "RMS end-effector position error (m)",
    "max_pos_err_m": "max end-effector position error (m)",
    "rms_cmac_m_err": r"RMS $\|\hat C_M - M^{-1}\|_F$ (1/(kg·m$^2$))",
    "rms_cmac_f_err": r"RMS $\|\hat C_F - (-M^{-1}V)\|$ (rad/s$^2$)",
    "rms_model_est_err": r"RMS $\|g - M^{-1}\|_F$ (1/(kg·m$^2$))",
    "rms_tau_norm_first_second_Nm": r"RMS $\|\tau\|$ over the lap's first second (N·m)",
    "max_tau_norm_Nm": r"max $\|\tau\|$ (N·m)",
    "rms_tau_norm_all_laps_Nm": r"RMS $\|\tau\|$ over all laps so far (N·m)",
    "cmac_m_trained_fraction": "fraction of the lap's C$_M$ cells trained before (—)",
    "pos_err_m": "end-effector position error (m)",
    "plant.friction.coulomb": "Coulomb friction per joint (N·m)",
    "plant.disturbance.std": "disturbance torque, standard deviation per joint (N·m)",
    "plant.torque_limit": "torque limit per joint (N·m)",
    "plant.payload_schedule.mass": "payload picked up at the tool, 1/4 to 3/4 of the lap (kg)",
    "plant.gravity": "gravity (m/s$^2$)",
    "plant.sensor_noise.dq_std": "velocity sensor noise, standard deviation (rad/s)",
    "perturbation.fraction": "model perturbation p, factors in 1 ± p (—)",
    "rms_ilc_ff_Nm": r"RMS $\|u_k\|$, the ILC feed-forward (N·m)",
    "controller.gain": "feedback gain, $K_p = K_v$ (1/s$^2$, 1/s)",
    "iteration": "lap (iteration)",
}
# Where the payload sits: at the end of link 2 on the thesis's planar arm, at the tool on a
# described (URDF) arm.
PAYLOAD_LABELS = {False: "payload at the end of link 2, added to m$_2$ (kg)",
                  True: "payload at the tool (kg)"}

_UNIT_SUFFIXES = [("_per_kg_m2", "1/(kg·m$^2$)"), ("_rad_s2", "rad/s$^2$"), ("_rad_s", "rad/s"),
                  ("_rad", "rad"), ("_Nm", "N·m"), ("_N_m", "N·m"), ("_kg_m2", "kg·m$^2$"),
                  ("_m", "m"), ("_s", "s")]


def joint_of(name):
    """The joint number of a per-joint column, or None."""
    for pattern, _ in _PER_JOINT_RE:
        m = pattern.match(name)
        if m:
            return int(m.group(1))
    return None


def per_joint(name, joints):
    """A per-joint column's name for each of joints joints: per_joint('rms_tau_1_Nm', 3) ->
    ['rms_tau_1_Nm', 'rms_tau_2_Nm', 'rms_tau_3_Nm']; other columns as [name]."""
    for pattern, _ in _PER_JOINT_RE:
        m = pattern.match(name)
        if m:
            a, b = m.span(1)
            return [f"{name[:a]}{j}{name[b:]}" for j in range(1, joints + 1)]
    return [name]


def column_label(name, note="", urdf=False, joints=None):
    """An axis label with the unit, from the column's name (any joint number) or the key; note
    goes before the unit ('max end-effector position error, last lap (m)'); urdf: the payload of a
    described arm sits at the tool. A per-joint name with '*' for the joint is the worst joint
    (results.column_values): 'RMS torque, worst of joints 1–6 (N·m)'."""
    if "*" in name:
        worst = "worst joint" + (f" of 1–{joints}" if joints else "")
        return column_label(name.replace("*", "1"), note, urdf).replace("joint 1", worst, 1)
    if name == "arm.payload":
        label = PAYLOAD_LABELS[bool(urdf)]
    else:
        label = COLUMN_LABELS.get(name)
    for pattern, text in _PER_JOINT_RE:
        m = label is None and pattern.match(name)
        if m:
            label = text.format(j=m.group(1))
    if label is None:
        label = name
        for suffix, unit in _UNIT_SUFFIXES:
            if name.endswith(suffix):
                label = f"{name[: -len(suffix)].replace('_', ' ')} ({unit})"
                break
    if note:
        head, sep, unit = label.rpartition(" (")
        label = f"{head}, {note} ({unit}" if sep else f"{label}, {note}"
    return label


def key_words(key, value):
    """A swept key and its value in words for a legend: 'gain 5', 'payload 1 kg'."""
    short = key.split(".")[-1].replace("_", " ")
    unit = {"arm.payload": " kg", "plant.gravity": " m/s²", "plant.torque_limit": " N·m",
            "plant.friction.coulomb": " N·m", "plant.disturbance.std": " N·m",
            "plant.payload_schedule.mass": " kg"}.get(key, "")
    return f"{short} {value}{unit}"


# The one table of controller names: in figure labels ('computed torque (real model), gain 5'),
# in report tables (docs/BEYOND.md: 'computed torque (nominal), gain 5'), and whether
# controller.gain is theirs. forward_cmac is named by its method (run_label, variant_name).
ControllerName = collections.namedtuple("ControllerName", "plot report uses_gain")
CONTROLLER_NAMES = {
    "computed_torque": ControllerName("computed torque", "computed torque (nominal)", True),
    "adaptive_ct": ControllerName("adaptive CT", "adaptive computed torque", True),
    "slotine_li": ControllerName("Slotine–Li", "Slotine–Li (adaptive)", False),
    "pd": ControllerName("PD", "PD", False),
    "ilc": ControllerName("ILC", "ILC (computed-torque feedback, nominal)", True),
}
# The swept keys a run's label names through its config (run_label).
LABELLED_KEYS = {"controller.type", "controller.method", "controller.gain", "controller.model",
                 "controller.cmac_m.e_modification", "controller.cmac_f.e_modification",
                 "controller.cmac_m.deadzone", "controller.cmac_f.deadzone"}


def variant(config):
    """The controller variant of a run's config, the key of its colour and marker (style.py):
    'FD-CMAC method 3', 'FD-CMAC method 3 with C_F on the model', 'computed torque (real model)',
    'PD'; None for a config without a controller."""
    kind = config.get("controller.type")
    if kind == "forward_cmac":
        text = f"FD-CMAC method {config.get('controller.method', '?')}"
        if config.get("controller.cmac_f_prior") == "model":
            text += " with C_F on the model"
        for net in ("m", "f"):
            for key, words in (("e_modification", "e-mod"), ("deadzone", "deadzone")):
                if f"controller.cmac_{net}.{key}" in config:
                    text += f" + {words} on C_{net.upper()} ({config[f'controller.cmac_{net}.{key}']})"
        return text
    if kind in CONTROLLER_NAMES:
        name = CONTROLLER_NAMES[kind].plot
        return f"{name} ({config.get('controller.model', '?')} model)"
    return kind


def run_label(run, skip=(), others=()):
    """'FD-CMAC method 3, gain 0.5' or 'computed torque (real model), gain 5', then the swept
    values (of a run of a sweep) that this does not name, except the keys in skip; others: runs
    drawn beside it, whose differences in robot, path or seed are named too."""
    c = run.config
    kind = c.get("controller.type")
    parts = []
    v = variant(c)
    if v is not None:
        parts.append(v)
        uses_gain = kind == "forward_cmac" or (kind in CONTROLLER_NAMES and CONTROLLER_NAMES[kind].uses_gain)
        if uses_gain and "controller.gain" in c:
            parts[-1] += f", gain {c['controller.gain']}"
    elif not run.swept:
        parts.append(run.name)
    named = LABELLED_KEYS if c else set()
    parts += [f"{k.split('.')[-1]}={val}" for k, val in run.swept.items()
              if k not in named and k not in skip]
    for key, words in (("arm.description", "robot"), ("task.path", "path"), ("seed", "seed")):
        values = {o.config.get(key) for o in others} | {c.get(key)}
        if len(values) > 1 and key not in run.swept and key not in skip:
            value = c.get(key, "default")
            parts.append(f"{words} {robot_name(run) if key == 'arm.description' else value}")
    text = ", ".join(parts)
    if run.summary.get("status", "ok") != "ok":
        text += f" [{run.summary['status']}]"
    return text


def robot_name(run):
    """The arm's name: the URDF file's robot name, else 'planar two-link arm'."""
    desc = run.config.get("arm.description")
    if not desc:
        return "planar two-link arm"
    import os
    path = desc if os.path.isabs(desc) else os.path.join(run.path, desc)
    try:
        with open(path) as f:
            m = re.search(r'<robot\s+name="([^"]+)"', f.read(4000))
        if m:
            return m.group(1)
    except OSError:
        pass
    return os.path.splitext(os.path.basename(desc))[0]


def ordinal(n):
    return f"{n}{'th' if 10 <= n % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th')}"
