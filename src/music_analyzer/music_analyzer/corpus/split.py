"""Which part of the corpus a source unit belongs to (no heavy imports: the training script uses it)."""

from __future__ import annotations

import hashlib
from collections.abc import Iterable

HELDOUT_SHARE = 0.3
PARTS = ("dev", "heldout", "heldout2")
# heldout2 is a second sample of the held-out side's source units: other renderings of the same
# groove files and Blupi songs (another tempo, key, chart, synthesiser and excerpt), other tunes of
# the same tune books, other no-beat sounds: a measure of the shipped models that none of the
# choices behind them was scored on (several were scored on heldout).
SIDE = {"dev": "dev", "heldout": "heldout", "heldout2": "heldout"}
HELD_OUT_PARTS = tuple(part for part in PARTS if SIDE[part] == "heldout")


def digest(text: str) -> int:
    return int(hashlib.sha1(text.encode()).hexdigest()[:12], 16)


def is_validation(origin: str) -> bool:
    """A seventh of the development part, by source unit: where training picks its epoch and
    tuning is judged (the held-out part is never looked at)."""
    return int(hashlib.sha1(origin.encode()).hexdigest()[:8], 16) % 7 == 0


def training_fold(origin: str, folds: int) -> int:
    """Which of ``folds`` folds of the training songs a source unit is in (other bits of the hash
    than is_validation's, so every fold holds each kind of song): a network trained without fold k
    gives fold k's songs outputs it did not learn them from (stacking)."""
    if folds < 1:
        raise ValueError(f"folds must be at least 1, not {folds}")
    return int(hashlib.sha1(origin.encode()).hexdigest()[8:16], 16) % folds


def fold_error(option: str, fold: int, folds: int) -> str | None:
    """What is wrong with ``option`` naming fold ``fold`` of ``folds`` (None: nothing): leaving out
    or scoring one fold takes two folds or more."""
    if folds >= 2 and 0 <= fold < folds:
        return None
    return f"{option} takes --folds 2 or more and a fold from 0 to --folds - 1: --folds {folds}, {option} {fold}"


def split(units: Iterable[str], strata: dict[str, str] | None = None) -> dict[str, str]:
    """Each unit's part: within each stratum, units in hash order, every ~1/HELDOUT_SHARE-th held out
    (the first of a stratum too, so that a rare meter is on both sides when it has two units)."""
    groups: dict[str, list[str]] = {}
    for unit in units:
        groups.setdefault((strata or {}).get(unit, ""), []).append(unit)
    parts = {}
    for members in groups.values():
        ordered = sorted(members, key=digest)
        for i, unit in enumerate(ordered):
            held = int((i + 1) * HELDOUT_SHARE) > int(i * HELDOUT_SHARE) or (i == 0 and len(ordered) <= 2)
            parts[unit] = "heldout" if held else "dev"
    return parts
