"""The evaluation corpus: music this project did not compose, with exact beats and bar lines.

Three sources (``mma.py``, ``folk.py``, ``blupi.py``), rendered with four synthesisers and six
degradations (``render.py``). Every source unit (an MMA groove file, a music21 corpus file, a
Planet Blupi song) belongs to the development side or the held-out side, fixed by a hash of its
name, stratified by meter: songs of one groove file or one tune file are never on both sides,
and no tuning ever reads the held-out side. The held-out side is sampled twice, as the parts
``heldout`` and ``heldout2``. ``plan`` lists what a part holds (deterministic); ``build`` renders
it into a folder with one ``manifest.json``.

    .venv/bin/python -m music_analyzer.corpus build --out corpus [--part dev|heldout|heldout2] [--limit N]
"""

from __future__ import annotations

import json
import random
from collections.abc import Iterable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from music_analyzer.corpus import blupi, folk, mma, nobeat, render
from music_analyzer.corpus.split import PARTS, SIDE, digest, split
from music_analyzer.corpus.truth import Truth

MMA_SONGS = {"dev": range(3), "heldout": range(1), "heldout2": range(1, 2)}  # song numbers per groove file
FOLK_TUNES = {"dev": range(500), "heldout": range(60), "heldout2": range(60, 120)}  # places in the side's tune order
# every other tune file of the dev side (292), listed after the sample above so that a prefix of
# the plan stays the sample it is: more melodies to learn bar lines from
MORE_FOLK_TUNES = {"dev": range(500, 800), "heldout": range(0), "heldout2": range(0)}
BLUPI_EXCERPTS = {"dev": range(10), "heldout": range(4), "heldout2": range(4, 8)}  # excerpt numbers per song
NO_BEAT = {"dev": 80, "heldout": 20, "heldout2": 20}  # speech, applause, noise: sound with no beat
LICENCES = {"mma": "GPL-2+ (MMA groove library, Bob van der Poel and contributors)",
            "folk": "public domain tunes (music21 corpus, BSD-3)",
            "blupi": "GPL-3+ (Planet Blupi music, Daniel Roux, EPSITEC SA, Denis Dumoulin)",
            "nobeat": "made by the corpus script (espeak-ng speech, GPL-3+; applause and noise synthesised)"}


@dataclass(frozen=True)
class Item:
    """One song of the corpus: what it is made of and how it is rendered."""

    id: str
    source: str  # mma | folk | blupi | nobeat
    origin: str  # groove file, tune, or MIDI file
    part: str
    seed: int
    synth: str
    effect: str
    meter: str = ""
    beats_per_bar: int = 0
    audio: str = ""  # relative to the corpus folder, once built
    truth: str = ""


def _rendering(seed: int, fast_only: bool) -> tuple[str, str]:
    rng = random.Random(seed)
    synths = render.FAST_SYNTHS if fast_only else render.SYNTHS
    weights = [0.15 if s == "musescore" else 1.0 for s in synths]
    synth = rng.choices(synths, weights=weights)[0]
    effect = rng.choices(render.EFFECTS, weights=[4, 1.5, 1.5, 1.5, 1, 0.5])[0]
    return synth, effect


def folk_files(side: str, paths: list[Path] | None = None) -> list[Path]:
    """The tune files of one side (``dev`` or ``heldout``) of the split, in the plan's order."""
    paths = paths if paths is not None else folk.tune_paths()
    units = {p: folk_unit(p) for p in paths}
    parts = split(list(units.values()), {unit: p.parent.name for p, unit in units.items()})
    return sorted((p for p in paths if parts[units[p]] == side), key=lambda p: digest(p.name))


def folk_unit(path: Path) -> str:
    """A tune file's source unit, the corpus item's origin (not the path: where music21 is
    installed must not matter)."""
    return f"{path.parent.name}/{path.name}"


def plan(part: str, fast_only: bool = False, folk_paths: list[Path] | None = None) -> list[Item]:
    """Every song of ``part``, in a fixed order (the first N are a fair sample of the whole)."""
    if part not in PARTS:
        raise ValueError(f"part must be one of {PARTS}, got {part!r}")
    items: list[Item] = []
    grooves = mma.catalog()
    side = SIDE[part]
    groove_parts = split([g.name for g in grooves], {g.name: g.meter for g in grooves})
    for g in grooves:
        if groove_parts[g.name] != side:
            continue
        for k in MMA_SONGS[part]:
            seed = digest(f"mma:{g.name}:{k}")
            synth, effect = _rendering(seed, fast_only)
            items.append(Item(id=f"mma-{g.name.replace('/', '-')}-{k}", source="mma", origin=g.name, part=part, seed=seed,
                              synth=synth, effect=effect, meter=g.meter, beats_per_bar=g.beats_per_bar))
    chosen = folk_files(side, folk_paths)

    def folk_item(p: Path) -> Item:
        seed = digest(f"folk:{p.parent.name}/{p.name}")
        synth, effect = _rendering(seed, fast_only)
        return Item(id=f"folk-{p.parent.name}-{p.stem}", source="folk", origin=folk_unit(p), part=part,
                    seed=seed, synth=synth, effect=effect)

    items += [folk_item(chosen[k]) for k in FOLK_TUNES[part] if k < len(chosen)]
    songs = blupi.songs()
    blupi_parts = split([p.name for p in songs])
    for p in songs:
        if blupi_parts[p.name] != side:
            continue
        for k in BLUPI_EXCERPTS[part]:
            seed = digest(f"blupi:{p.name}:{k}")
            synth, effect = _rendering(seed, fast_only)
            items.append(Item(id=f"blupi-{p.stem}-{k}", source="blupi", origin=p.name, part=part, seed=seed, synth=synth,
                              effect=effect, meter="4/4", beats_per_bar=4))
    for k in range(NO_BEAT[part]):
        kind = nobeat.KINDS[k % len(nobeat.KINDS)]
        seed = digest(f"nobeat:{part}:{k}")
        synth, effect = _rendering(seed, fast_only)
        items.append(Item(id=f"nobeat-{part}-{kind}-{k}", source="nobeat", origin=f"nobeat:{part}:{k}", part=part, seed=seed,
                          synth="none", effect=effect, meter="none", beats_per_bar=0))
    rng = random.Random(part)
    rng.shuffle(items)  # sources interleaved: a prefix samples all of them
    return items + [folk_item(chosen[k]) for k in MORE_FOLK_TUNES[part] if k < len(chosen)]


def _crop(audio: np.ndarray, truth: Truth, rng: random.Random, sr: int) -> tuple[np.ndarray, Truth]:
    """Half the songs start at a random point of their first two bars, not on a bar line."""
    if rng.random() < 0.5 or truth.downbeats.size < 3:
        return audio, truth
    start = rng.uniform(0.0, float(truth.downbeats[2]))
    first = int(round(start * sr))
    return audio[first:], truth.within(first / sr, audio.size / sr + 1.0)


INTERMEDIATES = (".mid", ".mma", ".render.wav")  # what the renderers write beside a song: MIDI, MMA's chart, the synthesiser's audio


def _sound(item: Item, stem: Path, rng: random.Random) -> tuple[np.ndarray, Truth, str]:
    """The item's audio at render.SR before cropping and degrading, its truth and its meter."""
    meter = item.meter
    if item.source == "mma":
        groove = next(g for g in mma.catalog() if g.name == item.origin)
        song = mma.compose(groove, rng, tempo_change=rng.random() < 0.3)
        midi_path = render.with_extension(stem, ".mid")
        truth = mma.render_midi(song, midi_path)
        midi_source: object = midi_path
    elif item.source == "folk":
        tunes = folk.read_tunes(next(p for p in folk.tune_paths() if p.name == item.origin.split("/")[-1] and p.parent.name == item.origin.split("/")[0]))
        if not tunes:
            raise RuntimeError(f"{item.origin}: no usable tune")
        tune = tunes[rng.randrange(len(tunes))]
        midi_source, truth = folk.to_midi(tune, rng)
        meter = tune.meter
    elif item.source == "blupi":
        midi_source, truth = blupi.excerpt(blupi.FOLDER / item.origin, rng)
    if item.source == "nobeat":
        kind = item.id.split("-")[2]
        audio = nobeat.sound(kind, rng, rng.uniform(20.0, 40.0), render.SR)
        truth = Truth(beats=np.zeros(0), downbeats=np.zeros(0), beats_per_bar=0)
        meter = "none"
    else:
        audio = render.synthesize(midi_source, render.with_extension(stem, ".render.wav"), item.synth)  # type: ignore[arg-type]
    return audio, truth, meter


def make(item: Item, folder: Path) -> Item:
    """Render one item into ``folder`` (skipped when its files exist); returns it with its paths."""
    stem = folder / item.part / item.id
    truth_path = render.with_extension(stem, ".json")
    existing = [p for p in (render.with_extension(stem, ".wav"), render.with_extension(stem, ".mp3")) if p.is_file()]
    if truth_path.is_file() and existing:
        data = json.loads(truth_path.read_text())
        return Item(**{**asdict(item), "audio": str(existing[0].relative_to(folder)), "truth": str(truth_path.relative_to(folder)),
                       "meter": data.get("meter", item.meter), "beats_per_bar": data["beats_per_bar"]})
    stem.parent.mkdir(parents=True, exist_ok=True)
    rng = random.Random(item.seed)
    try:
        audio, truth, meter = _sound(item, stem, rng)
    finally:  # a song leaves only its audio and truth, whether its rendering succeeds or fails
        for intermediate in INTERMEDIATES:
            render.with_extension(stem, intermediate).unlink(missing_ok=True)
    if item.source != "nobeat":
        audio, truth = _crop(audio, truth, rng, render.SR)
    end = audio.size / render.SR
    truth = truth.within(0.0, end)
    path = render.degrade(audio, item.effect, stem, np.random.default_rng(item.seed), render.SR)
    data = truth.to_dict()
    data.update({"meter": meter, "source": item.source, "origin": item.origin, "synth": item.synth, "effect": item.effect,
                 "licence": LICENCES[item.source]})
    truth_path.write_text(json.dumps(data) + "\n")
    return Item(**{**asdict(item), "audio": str(path.relative_to(folder)), "truth": str(truth_path.relative_to(folder)),
                   "meter": meter, "beats_per_bar": truth.beats_per_bar})


def _make(args: tuple[Item, Path]) -> Item | str:
    try:
        return make(*args)
    except Exception as error:  # noqa: BLE001 - one song that fails to render is reported, the rest go on
        return f"{args[0].id}: {error}"


def build(folder: Path, parts: Iterable[str] = PARTS, limit: int | None = None, jobs: int = 2,
          fast_only: bool = False, log=print) -> list[Item]:  # noqa: ANN001 - a print-like callable
    folder.mkdir(parents=True, exist_ok=True)
    built: list[Item] = []
    for part in parts:
        items = plan(part, fast_only)[:limit]
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for result in pool.map(_make, [(item, folder) for item in items]):
                if isinstance(result, str):
                    log(f"skipped {result}")
                else:
                    built.append(result)
        log(f"{part}: {sum(1 for b in built if b.part == part)} songs")
    manifest = folder / "manifest.json"
    old = json.loads(manifest.read_text()) if manifest.is_file() else []
    keep = {entry["id"]: entry for entry in old}
    keep.update({b.id: asdict(b) for b in built})
    manifest.write_text(json.dumps(sorted(keep.values(), key=lambda e: (e["part"], e["id"])), indent=1) + "\n")
    return built


def load(folder: Path, part: str) -> list[tuple[Item, Truth]]:
    """The built songs of ``part`` and their truth."""
    manifest = folder / "manifest.json"
    if not manifest.is_file():
        raise FileNotFoundError(f"{manifest}: no corpus here; build it with python -m music_analyzer.corpus build --out {folder}")
    out = []
    for entry in json.loads(manifest.read_text()):
        if entry["part"] == part:
            item = Item(**entry)
            out.append((item, Truth.from_dict(json.loads((folder / item.truth).read_text()))))
    return out
