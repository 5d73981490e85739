"""Small BVH takes of one dancing humanoid under the naming, unit and up-axis conventions of the
common skeleton families (the fixtures for the families that have no public file here).

The dancer sways its arms up and down and bends its knees on every beat (120 BPM), for ten
seconds. It is built in BVH's usual frame (y up, facing +z, its left at +x) and centimetres, and
rewritten for a family that uses z up or another unit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BPM = 120.0
SECONDS = 10.0
RATE = 30.0

# part: (parent part, offset from the parent in cm, y up), the parts a humanoid's skeleton has
PARTS: dict[str, tuple[str | None, tuple[float, float, float]]] = {
    "pelvis": (None, (0.0, 95.0, 0.0)),
    "spine": ("pelvis", (0.0, 10.0, 0.0)),
    "chest": ("spine", (0.0, 15.0, 0.0)),
    "neck": ("chest", (0.0, 22.0, 0.0)),
    "head": ("neck", (0.0, 10.0, 2.0)),
    "l_collar": ("chest", (3.0, 18.0, 0.0)),
    "l_shoulder": ("l_collar", (13.0, 0.0, 0.0)),
    "l_elbow": ("l_shoulder", (28.0, 0.0, 0.0)),
    "l_wrist": ("l_elbow", (25.0, 0.0, 0.0)),
    "r_collar": ("chest", (-3.0, 18.0, 0.0)),
    "r_shoulder": ("r_collar", (-13.0, 0.0, 0.0)),
    "r_elbow": ("r_shoulder", (-28.0, 0.0, 0.0)),
    "r_wrist": ("r_elbow", (-25.0, 0.0, 0.0)),
    "l_hip": ("pelvis", (9.0, -5.0, 0.0)),
    "l_knee": ("l_hip", (0.0, -42.0, 0.0)),
    "l_ankle": ("l_knee", (0.0, -40.0, 0.0)),
    "l_toe": ("l_ankle", (0.0, -7.0, 13.0)),
    "r_hip": ("pelvis", (-9.0, -5.0, 0.0)),
    "r_knee": ("r_hip", (0.0, -42.0, 0.0)),
    "r_ankle": ("r_knee", (0.0, -40.0, 0.0)),
    "r_toe": ("r_ankle", (0.0, -7.0, 13.0)),
}
END_SITES = {"head": (0.0, 15.0, 0.0), "l_wrist": (8.0, 0.0, 0.0), "r_wrist": (-8.0, 0.0, 0.0),
             "l_toe": (0.0, 0.0, 5.0), "r_toe": (0.0, 0.0, 5.0)}


@dataclass(frozen=True)
class Family:
    names: dict[str, str]  # part: joint name (a part left out is merged into its parent)
    unit: float  # BVH units per cm
    z_up: bool = False


def _sided(left: str, right: str, **pattern: str) -> dict[str, str]:
    out = {}
    for part, name in pattern.items():
        out[f"l_{part}"], out[f"r_{part}"] = name.format(s=left), name.format(s=right)
    return out


FAMILIES = {
    "mixamo": Family({"pelvis": "mixamorig:Hips", "spine": "mixamorig:Spine", "chest": "mixamorig:Spine2",
                      "neck": "mixamorig:Neck", "head": "mixamorig:Head",
                      **_sided("Left", "Right", collar="mixamorig:{s}Shoulder", shoulder="mixamorig:{s}Arm",
                               elbow="mixamorig:{s}ForeArm", wrist="mixamorig:{s}Hand", hip="mixamorig:{s}UpLeg",
                               knee="mixamorig:{s}Leg", ankle="mixamorig:{s}Foot", toe="mixamorig:{s}ToeBase")}, 1.0),
    "mocapbank": Family({"pelvis": "Hips", "spine": "Chest", "chest": "Chest2", "neck": "Neck", "head": "Head",
                         **_sided("Left", "Right", collar="{s}Collar", shoulder="{s}Shoulder", elbow="{s}Elbow",
                                  wrist="{s}Wrist", hip="{s}Hip", knee="{s}Knee", ankle="{s}Ankle", toe="{s}Toe")},
                        1 / 2.54),
    "biovision": Family({"pelvis": "Hips", "chest": "Chest", "neck": "Neck", "head": "Head",
                         **_sided("Left", "Right", collar="{s}Collar", shoulder="{s}UpArm", elbow="{s}LowArm",
                                  wrist="{s}Hand", hip="{s}UpLeg", knee="{s}LowLeg", ankle="{s}Foot")}, 1.0),
    "smpl": Family({"pelvis": "Pelvis", "spine": "Spine1", "chest": "Spine3", "neck": "Neck", "head": "Head",
                    **_sided("L", "R", collar="{s}_Collar", shoulder="{s}_Shoulder", elbow="{s}_Elbow", wrist="{s}_Wrist",
                             hip="{s}_Hip", knee="{s}_Knee", ankle="{s}_Ankle", toe="{s}_Foot")}, 0.01, z_up=True),
    "invented": Family({"pelvis": "Keel", "spine": "Mast", "chest": "Deck", "neck": "Crow", "head": "Lookout",
                        **_sided("Port", "Starboard", collar="{s}Davit", shoulder="{s}Boom", elbow="{s}Gaff",
                                 wrist="{s}Block", hip="{s}Strut", knee="{s}Spar", ankle="{s}Float", toe="{s}Fin")}, 1.0),
}
INVENTED_MAP = {"pelvis": "Keel", "chest": "Deck", "neck": "Crow", "head": "Lookout",
                **{f"{s}_{part}": f"{side}{name}" for s, side in (("l", "Port"), ("r", "Starboard"))
                   for part, name in (("shoulder", "Boom"), ("elbow", "Gaff"), ("wrist", "Block"), ("hip", "Strut"),
                                      ("knee", "Spar"), ("ankle", "Float"), ("toe", "Fin"))}}


def _angles(part: str, t: np.ndarray) -> np.ndarray:
    """(frames, 3) the part's Z, X, Y rotation in degrees (y up) at times ``t``."""
    beat = 2 * np.pi * t * BPM / 60.0
    out = np.zeros((t.size, 3))
    side = 1.0 if part.startswith("l_") else -1.0
    if part.endswith("shoulder"):
        out[:, 0] = side * (-65.0 + 35.0 * np.sin(beat / 2))  # the arms hang and swing up every other beat
        out[:, 2] = side * 20.0 * np.sin(beat / 2)
    elif part.endswith("elbow"):
        out[:, 2] = -side * (25.0 + 20.0 * (1 - np.cos(beat)))
    elif part.endswith("knee"):
        out[:, 1] = 6.0 * (1 - np.cos(beat))  # a bounce on every beat
    elif part.endswith("hip"):
        out[:, 1] = -3.0 * (1 - np.cos(beat))
    elif part.endswith("ankle"):
        out[:, 1] = -3.0 * (1 - np.cos(beat))
    elif part == "chest":
        out[:, 0] = 4.0 * np.sin(beat / 2)
    return out


def humanoid_bvh(family: str | Family, parts: tuple[str, ...] | None = None, frames: int | None = None) -> str:
    """The take's BVH text in ``family``'s convention; ``parts`` leaves out every other part."""
    spec = FAMILIES[family] if isinstance(family, str) else family
    keep = [p for p in PARTS if p in spec.names and (parts is None or p in parts)]
    n = int(SECONDS * RATE) if frames is None else frames
    t = np.arange(n) / RATE

    def parent_of(part: str) -> str | None:
        up = PARTS[part][0]
        while up is not None and up not in keep:
            up = PARTS[up][0]
        return up

    def offset_of(part: str) -> np.ndarray:
        total = np.array(PARTS[part][1])
        up = PARTS[part][0]
        while up is not None and up not in keep:
            total += PARTS[up][1]
            up = PARTS[up][0]
        return total

    def axes(v: np.ndarray) -> np.ndarray:
        v = np.asarray(v, dtype=float) * spec.unit
        return np.array([v[..., 0], -v[..., 2], v[..., 1]]).transpose() if spec.z_up else v

    # y up to z up maps x to x, y to z, z to -y: a Z turn becomes a -Y turn, a Y turn a Z turn
    order = "Yrotation Xrotation Zrotation" if spec.z_up else "Zrotation Xrotation Yrotation"
    lines = ["HIERARCHY"]
    columns: list[np.ndarray] = []

    def write(part: str, depth: int) -> None:
        pad = "  " * depth
        head = "ROOT" if depth == 0 else f"{pad}JOINT"
        lines.append(f"{head} {spec.names[part]}")
        lines.append(f"{pad}{{")
        offset = axes(offset_of(part)) if depth else np.zeros(3)
        lines.append(f"{pad}  OFFSET {offset[0]:.4f} {offset[1]:.4f} {offset[2]:.4f}")
        angles = _angles(part, t)
        if spec.z_up:
            angles = np.column_stack([-angles[:, 0], angles[:, 1], angles[:, 2]])
        if depth == 0:
            lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition {order}")
            columns.append(np.tile(axes(offset_of(part)), (n, 1)))
        else:
            lines.append(f"{pad}  CHANNELS 3 {order}")
        columns.append(angles)
        kids = [k for k in keep if parent_of(k) == part]
        for kid in kids:
            write(kid, depth + 1)
        if not kids:
            end = axes(END_SITES.get(part, (0.0, 5.0, 0.0)))
            lines.extend([f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET {end[0]:.4f} {end[1]:.4f} {end[2]:.4f}", f"{pad}  }}"])
        lines.append(f"{pad}}}")

    write(keep[0], 0)
    lines += ["MOTION", f"Frames: {n}", f"Frame Time: {1 / RATE:.6f}"]
    values = np.hstack(columns) if columns else np.zeros((n, 0))
    lines += [" ".join(f"{v:.4f}" for v in row) for row in values]
    return "\n".join(lines) + "\n"
