"""The beat and downbeat network, inference in numpy.

A temporal convolutional network in the manner of Davies and Böck (2019): a convolution over
the features (beat_features.py), then residual blocks of dilated convolutions (dilation 1, 2,
4, ... frames, so that the top block hears tens of seconds), and two outputs a frame: the
probability that a beat, and that a bar line, falls on it. The weights (a few hundred KB) are
trained by ``scripts/train_beat_network.py`` on the development part of the evaluation corpus
and shipped in ``models/``. A causal twin (every convolution looks only back) runs on a live
stream, a block at a time, with the same weights format (``StreamingNetwork``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

MODELS = Path(__file__).resolve().parent / "models"
# a frame's beat and bar line (the beat network, whose probabilities the bar features read; the
# wide beat network, 48 channels where it has 32, whose probabilities the beat decoder reads); a
# beat's bar line (bar_features.py)
KINDS = ("beat", "wide_beat", "bar")


def model_path(kind: str = "beat", causal: bool = False) -> Path:
    return MODELS / f"{kind}_tcn{'_causal' if causal else ''}.npz"


def model_paths(kind: str = "beat", causal: bool = False) -> list[Path]:
    """The members of the shipped ``kind`` network: model_path's file and its siblings
    ``<stem>.<n>.npz`` (the same network trained from other seeds)."""
    first = model_path(kind, causal)
    return [first, *sorted(first.parent.glob(f"{first.stem}.*.npz"))]


def _elu(x: np.ndarray) -> np.ndarray:
    return np.where(x > 0, x, np.expm1(np.minimum(x, 0.0)))


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))


@dataclass(frozen=True)
class Layer:
    weight: np.ndarray  # (out, in, kernel)
    bias: np.ndarray  # (out,)
    dilation: int = 1

    @property
    def kernel(self) -> int:
        return int(self.weight.shape[2])

    def reach(self) -> int:
        return self.dilation * (self.kernel - 1)


@dataclass(frozen=True)
class BeatNetwork:
    """The weights: input standardisation, the front convolution, the blocks, the output layer."""

    mean: np.ndarray
    std: np.ndarray
    front: Layer
    blocks: tuple[tuple[Layer, Layer], ...]  # (dilated convolution, 1x1 mix) each, with a residual
    head: Layer
    causal: bool
    pos_weight: tuple[float, ...] = (1.0, 1.0)  # the training's weights of positive frames (one an output), undone on output

    @classmethod
    def load(cls, path: Path) -> BeatNetwork:
        with np.load(path) as data:
            n_blocks = int(data["n_blocks"])
            blocks = tuple(
                (Layer(data[f"block{i}.conv.weight"], data[f"block{i}.conv.bias"], int(data[f"block{i}.dilation"])),
                 Layer(data[f"block{i}.mix.weight"], data[f"block{i}.mix.bias"]))
                for i in range(n_blocks)
            )
            outputs = int(data["head.weight"].shape[0])
            weight = tuple(float(w) for w in data["pos_weight"]) if "pos_weight" in data else (1.0,) * outputs
            return cls(mean=data["mean"], std=data["std"], front=Layer(data["front.weight"], data["front.bias"]),
                       blocks=blocks, head=Layer(data["head.weight"], data["head.bias"]), causal=bool(data["causal"]),
                       pos_weight=weight)  # type: ignore[arg-type]

    def receptive_field(self) -> int:
        """Frames of input before (causal) or around each output frame it depends on."""
        return self.front.reach() + sum(conv.reach() for conv, _ in self.blocks)

    def activations(self, features: np.ndarray, chunk: int = 16384) -> np.ndarray:
        """(outputs, steps) probabilities at each step of ``features`` ((inputs, steps)): for the
        beat network a beat and a bar line at each frame (beat_features.py), for the bar network
        a bar line at each beat (bar_features.py)."""
        self.check(features)
        steps = features.shape[1]
        if steps <= chunk:
            return self._forward(features)
        # long input in pieces with their receptive field as margin: the same values, bounded memory
        before = self.receptive_field() if self.causal else self.left_reach()
        after = 0 if self.causal else self.receptive_field() - self.left_reach()
        out = np.empty((self.head.weight.shape[0], steps), dtype=np.float32)
        for start in range(0, steps, chunk):
            stop = min(steps, start + chunk)
            lo, hi = max(0, start - before), min(steps, stop + after)
            out[:, start:stop] = self._forward(features[:, lo:hi])[:, start - lo: stop - lo]
        return out

    def left_reach(self) -> int:
        """Frames before an output frame it depends on (all of the reach when causal)."""
        layers = [self.front, *(conv for conv, _ in self.blocks)]
        return sum(layer.reach() if self.causal else layer.reach() // 2 for layer in layers)

    def _forward(self, features: np.ndarray) -> np.ndarray:
        x = ((features - self.mean[:, None]) / self.std[:, None]).astype(np.float32)
        x = _elu(self._conv(self.front, x))
        for conv, mix in self.blocks:
            x = x + self._conv(mix, _elu(self._conv(conv, x)))
        return self.probabilities(self._conv(self.head, _elu(x)))

    def check(self, features: np.ndarray) -> None:
        if features.ndim != 2 or features.shape[0] != self.mean.size:
            raise ValueError(f"the network takes ({self.mean.size}, steps) features, got {features.shape}: "
                             "its weights and the feature code are from different versions")

    def probabilities(self, logits: np.ndarray) -> np.ndarray:
        """Sigmoid of the outputs, with the training's weight w of positive frames undone: a
        network trained so is calibrated for odds w times too high, so p = q / (w - (w - 1) q)."""
        q = _sigmoid(logits)
        w = np.asarray(self.pos_weight, dtype=np.float32)[:, None]
        return q / (w - (w - 1.0) * q)

    def _conv(self, layer: Layer, x: np.ndarray) -> np.ndarray:
        """A 1-D convolution over time with zero padding: 'same' (centred) or causal (all on the left)."""
        reach = layer.reach()
        left = reach if self.causal else reach // 2
        padded = np.pad(x, ((0, 0), (left, reach - left)))
        frames = x.shape[1]
        out = np.broadcast_to(layer.bias[:, None], (layer.weight.shape[0], frames)).astype(np.float32)
        for k in range(layer.kernel):
            start = k * layer.dilation
            out = out + layer.weight[:, :, k] @ padded[:, start: start + frames]
        return out


@dataclass(frozen=True)
class Ensemble:
    """Networks of one kind trained from different seeds, their probabilities averaged (as
    madmom averages its eight beat networks): their errors are partly independent."""

    members: tuple[BeatNetwork, ...]

    @classmethod
    def load(cls, paths: list[Path]) -> Ensemble:
        return cls(tuple(BeatNetwork.load(p) for p in paths))

    @property
    def causal(self) -> bool:
        return self.members[0].causal

    @property
    def mean(self) -> np.ndarray:
        return self.members[0].mean

    def receptive_field(self) -> int:
        return max(m.receptive_field() for m in self.members)

    def activations(self, features: np.ndarray, chunk: int = 16384) -> np.ndarray:
        out = self.members[0].activations(features, chunk)
        for member in self.members[1:]:
            out = out + member.activations(features, chunk)
        return out / len(self.members)


@lru_cache(maxsize=4)
def load_network(kind: str = "beat", causal: bool = False) -> Ensemble:
    """The shipped weights of the ``kind`` network (one of KINDS), offline or causal."""
    path = model_path(kind, causal)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: the {kind} network's weights are missing (train them with scripts/train_beat_network.py)")
    return Ensemble.load(model_paths(kind, causal))


class StreamingNetwork:
    """A causal network (or ensemble) run on a stream, ``push`` a block of feature frames at a
    time: the outputs equal those of ``activations`` on the whole stream."""

    def __init__(self, network: BeatNetwork | Ensemble) -> None:
        if not network.causal:
            raise ValueError("streaming needs a causal network (models/*_causal.npz)")
        members = network.members if isinstance(network, Ensemble) else (network,)
        self._streams = [_MemberStream(m) for m in members]
        self.inputs = int(members[0].mean.size)  # the feature rows it reads

    def push(self, features: np.ndarray) -> np.ndarray:
        """(outputs, frames) activations of the new frames ``features`` ((inputs, frames))."""
        out = self._streams[0].push(features)
        for stream in self._streams[1:]:
            out = out + stream.push(features)
        return out / len(self._streams)


class _MemberStream:
    """One network on a stream: each layer keeps the last frames of its input that its kernel
    still needs, so a block costs what its own frames cost."""

    def __init__(self, network: BeatNetwork) -> None:
        self.network = network
        layers = [network.front] + [conv for conv, _ in network.blocks] + [mix for _, mix in network.blocks] + [network.head]
        self._history = {id(layer): np.zeros((layer.weight.shape[1], layer.reach()), dtype=np.float32) for layer in layers}

    def _conv(self, layer: Layer, x: np.ndarray) -> np.ndarray:
        history = self._history[id(layer)]
        joined = np.concatenate([history, x], axis=1)
        reach = layer.reach()
        if reach:
            self._history[id(layer)] = joined[:, -reach:]
        frames = x.shape[1]
        out = np.broadcast_to(layer.bias[:, None], (layer.weight.shape[0], frames)).astype(np.float32)
        for k in range(layer.kernel):
            start = k * layer.dilation
            out = out + layer.weight[:, :, k] @ joined[:, start: start + frames]
        return out

    def push(self, features: np.ndarray) -> np.ndarray:
        net = self.network
        net.check(features)
        x = ((features - net.mean[:, None]) / net.std[:, None]).astype(np.float32)
        x = _elu(self._conv(net.front, x))
        for conv, mix in net.blocks:
            x = x + self._conv(mix, _elu(self._conv(conv, x)))
        return net.probabilities(self._conv(net.head, _elu(x)))
