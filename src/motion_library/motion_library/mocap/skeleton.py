"""Which joints of a BVH skeleton are the pelvis, the chest, the head, the shoulders, elbows and
wrists, the hips, knees, ankles and toes (the landmarks), and how the skeleton is measured.

Three ways, in order: a mapping file the user gives (landmark: joint name); the names of the
common families (Mixamo ``mixamorig:LeftArm``, CMU and Biovision ``LeftUpLeg``/``lShldr``,
MocapBank ``LeftShoulder`` = upper arm beside ``LeftCollar``, Blender rigify ``upper_arm.L``,
SMPL ``L_Hip``); and, for any other humanoid, the topology: the joint where three long chains
meet is the pelvis, the one that splits into three (a neck and two arms) is the spine, the other
two the legs; along each arm chain the two longest consecutive bones are the upper arm and the
forearm. The motion itself (its frames, not the zero pose, which many exporters leave with every
bone along one axis) then gives the up axis (pelvis to head), the forward axis (ankle to toe,
else up cross the right-to-left hip line), left and right, and the unit (the skeleton's
standing height read as metres, centimetres or inches).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from motion_library.errors import BvhError
from motion_library.mocap.bvh import Bvh

LANDMARKS = ("pelvis", "chest", "neck", "head",
             "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist",
             "l_hip", "l_knee", "l_ankle", "l_toe", "r_hip", "r_knee", "r_ankle", "r_toe")
REQUIRED = tuple(n for n in LANDMARKS if not n.endswith("_toe") and n != "neck")
HUMAN_HEIGHT = 1.7  # m, for a skeleton whose height fits no unit

# name patterns per landmark; {s} is a side marker (see _SIDES), matched after lower-casing and
# dropping namespaces (mixamorig:, Bip01, DEF-, ...) and separators
_NAMES = {
    "pelvis": [r"hips?", r"pelvis", r"root"],
    "neck": [r"neck", r"neck1", r"neck01"],
    "head": [r"head", r"face"],
    "shoulder": [r"{s}arm", r"{s}upperarm", r"upperarm{s}", r"{s}uparm", r"{s}shldr", r"{s}shoulder", r"shoulder{s}"],
    "clavicle": [r"{s}shoulder", r"{s}collar", r"{s}clavicle", r"shoulder{s}", r"clavicle{s}"],
    "elbow": [r"{s}forearm", r"forearm{s}", r"{s}elbow", r"{s}lowerarm", r"lowerarm{s}", r"{s}lowarm"],
    "wrist": [r"{s}hand", r"hand{s}", r"{s}wrist"],
    "hip": [r"{s}upleg", r"{s}thigh", r"thigh{s}", r"{s}hip", r"{s}upperleg", r"upperleg{s}"],
    "knee": [r"{s}leg", r"{s}shin", r"shin{s}", r"{s}knee", r"{s}lowerleg", r"lowerleg{s}", r"{s}lowleg", r"{s}calf"],
    "ankle": [r"{s}ankle", r"{s}foot", r"foot{s}"],  # beside an ankle, the foot is the toe (SMPL)
    "toe": [r"{s}toebase", r"{s}toe", r"toe{s}", r"{s}foot2", r"{s}toes", r"{s}foot"],
}
_SIDES = {"l": ("left", "l"), "r": ("right", "r")}


@dataclass(frozen=True)
class Skeleton:
    """The landmarks (joint index each), the axes and the scale of one BVH skeleton."""

    joints: dict[str, int]
    to_robot: np.ndarray  # (3, 3): BVH axes to forward, left, up
    scale: float  # m per BVH unit
    unit: str
    method: str  # "mapping file", "names" or "topology"

    def positions(self, bvh: Bvh) -> dict[str, np.ndarray]:
        """Each landmark's (frames, 3) position in m, axes forward, left, up."""
        positions, _ = bvh.global_transforms()
        return {name: positions[:, k] @ self.to_robot.T * self.scale for name, k in self.joints.items()}


def _plain(name: str) -> str:
    name = name.lower().split(":")[-1].split("|")[-1]
    name = re.sub(r"^(bip0?1|cc_base_|def-|org-|mch-|b_|j_|bone_)", "", name)
    return re.sub(r"[\s_.\-]", "", name)


def _by_names(bvh: Bvh) -> dict[str, int]:
    plain = [_plain(j.name) for j in bvh.joints]
    raw = [j.name.lower() for j in bvh.joints]

    def find(patterns: list[str], side: str | None = None, avoid: set[int] | None = None) -> int | None:
        for pattern in patterns:
            words = _SIDES[side] if side else ("",)
            for word in words:
                regex = re.compile("^" + pattern.format(s=word) + "$")
                for k, name in enumerate(plain):
                    if regex.match(name) and k not in (avoid or set()) and not raw[k].endswith("_end"):
                        return k
        return None

    found: dict[str, int] = {}
    for name in ("pelvis", "neck", "head"):
        k = find(_NAMES[name])
        if k is not None:
            found[name] = k
    for side in ("l", "r"):
        for landmark in ("elbow", "wrist", "hip", "knee", "ankle", "toe"):
            k = find(_NAMES[landmark], side, set(found.values()))
            if k is not None:
                found[f"{side}_{landmark}"] = k
        # "LeftShoulder" is the upper arm in MocapBank (beside LeftCollar) and the clavicle in CMU
        # (beside LeftArm): the upper arm is the parent of the elbow
        elbow = found.get(f"{side}_elbow")
        if elbow is not None and bvh.joints[elbow].parent >= 0:
            found[f"{side}_shoulder"] = bvh.joints[elbow].parent
        # a skeleton without hand or toe joints (rigify's deform bones) ends its forearm and foot in an end site
        for parent, child in (("elbow", "wrist"), ("ankle", "toe")):
            if f"{side}_{child}" not in found and f"{side}_{parent}" in found and bvh.children(found[f"{side}_{parent}"]):
                found[f"{side}_{child}"] = bvh.children(found[f"{side}_{parent}"])[0]
    return found


def _chain(bvh: Bvh, start: int) -> list[int]:
    """``start`` and its descendants along the first child with the longest subtree."""
    def depth(k: int) -> int:
        kids = bvh.children(k)
        return 1 + (max(depth(c) for c in kids) if kids else 0)

    out = [start]
    while kids := bvh.children(out[-1]):
        if len(kids) > 1 and len(out) > 1:
            break  # a branch (fingers, toes): the chain ends at the hand or the foot
        out.append(max(kids, key=depth))
    return out


def _subtree_extent(bvh: Bvh, rest: np.ndarray, k: int) -> float:
    kids = bvh.children(k)
    return max([float(np.linalg.norm(rest[c] - rest[k])) + _subtree_extent(bvh, rest, c) for c in kids], default=0.0)


def _by_topology(bvh: Bvh, rest: np.ndarray, poses: np.ndarray) -> dict[str, int]:
    """Landmarks from the hierarchy and the rest-pose offsets alone (sides decided later)."""
    def long_chains(k: int) -> list[int]:
        extent = _subtree_extent(bvh, rest, k)
        return [c for c in bvh.children(k) if np.linalg.norm(rest[c] - rest[k]) + _subtree_extent(bvh, rest, c) > 0.25 * extent]

    pelvis = 0
    while len(long_chains(pelvis)) < 3 and len(bvh.children(pelvis)) == 1:
        pelvis = bvh.children(pelvis)[0]
    chains = sorted(long_chains(pelvis), key=lambda c: _subtree_extent(bvh, rest, c), reverse=True)
    if len(chains) < 3:
        raise BvhError("no pelvis with two legs and a spine: the skeleton is not a humanoid")
    # the spine is the chain that branches into three (neck and two arms); legs do not branch early
    spine = next((c for c in chains if _branch_point(bvh, c) is not None), chains[0])
    legs = [c for c in chains if c != spine][:2]
    chest = _branch_point(bvh, spine)
    if chest is None:
        raise BvhError("no chest: the spine does not split into a neck and two arms")
    branches = sorted(bvh.children(chest), key=lambda c: _subtree_extent(bvh, rest, c), reverse=True)[:3]
    up = (poses[:, _chain(bvh, spine)[-1]] - poses[:, pelvis]).mean(axis=0)
    neck_branch = max(branches, key=lambda c: float(np.dot((poses[:, _chain(bvh, c)[-1]] - poses[:, chest]).mean(axis=0), up)))
    arms = [c for c in branches if c != neck_branch]
    found = {"pelvis": pelvis, "chest": chest}
    head_chain = _chain(bvh, neck_branch)
    found["neck"], found["head"] = head_chain[0], head_chain[-2] if len(head_chain) > 2 else head_chain[-1]
    for tag, arm in zip(("a", "b"), arms):
        chain = _chain(bvh, arm)
        bones = [float(np.linalg.norm(rest[b] - rest[a])) for a, b in zip(chain[:-1], chain[1:])]
        if len(bones) < 2:
            raise BvhError("an arm with fewer than two bones")
        pair = max(range(len(bones) - 1), key=lambda i: bones[i] + bones[i + 1])
        found[f"{tag}_shoulder"], found[f"{tag}_elbow"], found[f"{tag}_wrist"] = chain[pair], chain[pair + 1], chain[pair + 2]
    for tag, leg in zip(("a", "b"), legs):
        chain = _chain(bvh, leg)
        if len(chain) < 3:
            raise BvhError("a leg with fewer than two bones")
        found[f"{tag}_hip"], found[f"{tag}_knee"], found[f"{tag}_ankle"] = chain[0], chain[1], chain[2]
        if len(chain) > 3:
            found[f"{tag}_toe"] = chain[3]
    return found


def _branch_point(bvh: Bvh, start: int) -> int | None:
    k = start
    while True:
        kids = bvh.children(k)
        if len(kids) >= 3:
            return k
        if len(kids) != 1:
            return None
        k = kids[0]


def _reference(bvh: Bvh) -> np.ndarray:
    """(samples, joints, 3) global positions at up to 60 frames spread over the take."""
    picks = np.unique(np.linspace(0, len(bvh.frames) - 1, min(60, len(bvh.frames))).astype(int))
    sub = Bvh(bvh.joints, bvh.frames[picks], bvh.frame_time)
    return sub.global_transforms()[0]


def _axes(poses: np.ndarray, found: dict[str, int]) -> tuple[np.ndarray, dict[str, int]]:
    """The rotation from BVH axes to (forward, left, up), and the landmarks with "a"/"b" sides
    resolved; from the poses (samples, joints, 3) of the take."""

    def mean(a: int, b: int) -> np.ndarray:
        return (poses[:, a] - poses[:, b]).mean(axis=0)

    up_axis = _nearest_axis(mean(found["head"], found["pelvis"]))
    forward = np.zeros(3)
    for t in ("a", "b", "l", "r"):
        if f"{t}_ankle" in found and f"{t}_toe" in found:
            forward += mean(found[f"{t}_toe"], found[f"{t}_ankle"])
    forward -= np.dot(forward, up_axis) * up_axis
    if np.linalg.norm(forward) < 1e-6 * max(1.0, float(np.abs(poses).max())):
        if "l_hip" not in found:
            raise BvhError("no toes and no named left hip: cannot tell forward from backward; give a mapping file (--map)")
        forward = np.cross(mean(found["l_hip"], found["r_hip"]), up_axis)  # left x up = forward
    forward_axis = _nearest_axis(forward)
    left_axis = np.cross(up_axis, forward_axis)
    to_robot = np.vstack([forward_axis, left_axis, up_axis])
    resolved = {k: v for k, v in found.items() if not k.startswith(("a_", "b_"))}
    for limb in (("shoulder", "elbow", "wrist"), ("hip", "knee", "ankle", "toe")):
        if f"a_{limb[0]}" in found and f"b_{limb[0]}" in found:  # a whole limb is left or right
            a_left = float(np.dot(mean(found[f"a_{limb[0]}"], found[f"b_{limb[0]}"]), left_axis)) > 0
            for part in limb:
                if f"a_{part}" in found and f"b_{part}" in found:
                    a, b = found[f"a_{part}"], found[f"b_{part}"]
                    resolved[f"l_{part}"], resolved[f"r_{part}"] = (a, b) if a_left else (b, a)
    return to_robot, resolved


def _nearest_axis(v: np.ndarray) -> np.ndarray:
    k = int(np.argmax(np.abs(v)))
    axis = np.zeros(3)
    axis[k] = np.sign(v[k]) or 1.0
    return axis


def _unit(height: float) -> tuple[float, str]:
    """m per BVH unit from the skeleton's height, read as m, cm or inches."""
    if 0.8 <= height <= 2.5:
        return 1.0, "m"
    if 80.0 <= height <= 250.0:
        return 0.01, "cm"
    if 30.0 <= height < 80.0:
        return 0.0254, "inch"
    return HUMAN_HEIGHT / height, "scaled to a 1.7 m person"


def read_mapping(path: str | Path, bvh: Bvh) -> dict[str, int]:
    """A mapping file: ``landmark: joint name`` lines (YAML). Raises BvhError naming the file and the
    landmark or joint that is wrong."""
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as error:
        raise BvhError(f"{path}: cannot read the mapping file: {error}") from None
    if not isinstance(raw, dict):
        raise BvhError(f"{path}: expected a mapping of landmark: joint name ({', '.join(LANDMARKS)})")
    names = {j.name: k for k, j in enumerate(bvh.joints)}
    found = {}
    for landmark, joint in raw.items():
        if landmark not in LANDMARKS:
            raise BvhError(f"{path}: {landmark!r} is not a landmark; the landmarks are {', '.join(LANDMARKS)}")
        if str(joint) not in names:
            raise BvhError(f"{path}: {landmark}: the BVH has no joint {joint!r} (it has {', '.join(list(names)[:12])}, ...)")
        found[str(landmark)] = names[str(joint)]
    return found


def find_skeleton(bvh: Bvh, source: str = "<bvh>", mapping: str | Path | None = None) -> Skeleton:
    """The landmarks, axes and unit of ``bvh``.

    Parameters
    ----------
    bvh : Bvh
        The parsed take.
    source : str
        The file's name, for the messages.
    mapping : str or Path, optional
        A YAML file of ``landmark: joint name`` (LANDMARKS); without it, names then topology.

    Returns
    -------
    Skeleton
        The joint index of each landmark, the rotation from the file's axes to forward/left/up,
        metres per file unit, and how the landmarks were found.

    Raises
    ------
    BvhError
        A landmark is missing (a skeleton without legs or arms), the mapping file is unreadable or
        names a landmark or joint that does not exist, or the head is not above the feet.
    """
    rest = bvh.rest_positions()  # bone lengths only: many exporters' zero pose is not a standing one
    poses = _reference(bvh)
    if mapping is not None:
        found, method = read_mapping(mapping, bvh), "mapping file"
    else:
        found, method = _by_names(bvh), "names"
        if not all(k in found for k in REQUIRED if k != "chest"):
            try:
                found, method = _by_topology(bvh, rest, poses), "topology"
            except BvhError as error:
                missing = [k for k in REQUIRED if k not in found]
                raise BvhError(f"{source}: cannot tell the humanoid's parts: {error}; by name, missing "
                               f"{', '.join(missing)}; give a mapping file (--map) of landmark: joint name") from None
    if "chest" not in found and all(k in found for k in ("neck", "l_shoulder", "r_shoulder")):
        found["chest"] = _common_ancestor(bvh, [found["neck"], found["l_shoulder"], found["r_shoulder"]])
    to_robot, found = _axes(poses, found)
    missing = [k for k in REQUIRED if k not in found]
    if missing:
        raise BvhError(f"{source}: the skeleton has no {', '.join(missing)} ({method}); give a mapping file (--map)")
    if "neck" not in found:
        found["neck"] = found["chest"]
    up = to_robot[2]
    feet = [found[f"{s}_{p}"] for s in "lr" for p in ("ankle", "toe") if f"{s}_{p}" in found]
    standing = (poses[:, found["head"]] @ up) - np.min(poses[:, feet] @ up, axis=1)
    height = float(np.percentile(standing, 90))
    if height <= 0:
        raise BvhError(f"{source}: the head is not above the feet")
    scale, unit = _unit(height)
    return Skeleton(joints=found, to_robot=to_robot, scale=scale, unit=unit, method=method)


def _common_ancestor(bvh: Bvh, joints: list[int]) -> int:
    def ancestors(k: int) -> list[int]:
        out = []
        while k >= 0:
            out.append(k)
            k = bvh.joints[k].parent
        return out

    paths = [ancestors(k) for k in joints]
    shared = set(paths[0]).intersection(*paths[1:])
    return next(k for k in paths[0] if k in shared)
