"""The numpy network: its causal form streamed block by block equals the whole-stream pass."""

from __future__ import annotations

import numpy as np

from music_analyzer.beat_features import N_FEATURES
from music_analyzer.beat_network import BeatNetwork, Ensemble, Layer, StreamingNetwork, load_network, model_paths


def _random_network(causal: bool, rng: np.random.Generator) -> BeatNetwork:
    channels = 8

    def layer(cin: int, cout: int, kernel: int, dilation: int = 1) -> Layer:
        return Layer(rng.normal(0, 0.3, (cout, cin, kernel)).astype(np.float32), rng.normal(0, 0.1, cout).astype(np.float32), dilation)

    return BeatNetwork(mean=rng.normal(0, 1, N_FEATURES).astype(np.float32), std=rng.uniform(0.5, 2, N_FEATURES).astype(np.float32),
                       front=layer(N_FEATURES, channels, 3),
                       blocks=tuple((layer(channels, channels, 5, 2**i), layer(channels, channels, 1)) for i in range(4)),
                       head=layer(channels, 2, 1), causal=causal)


def test_streaming_equals_the_whole_stream() -> None:
    rng = np.random.default_rng(0)
    network = _random_network(True, rng)
    features = rng.normal(0, 1, (N_FEATURES, 300)).astype(np.float32)
    whole = network.activations(features)
    stream = StreamingNetwork(network)
    pieces, at = [], 0
    for size in (1, 7, 50, 2, 100, 140):
        pieces.append(stream.push(features[:, at: at + size]))
        at += size
    assert np.allclose(np.concatenate(pieces, axis=1), whole, atol=1e-5)


def test_an_ensemble_averages_its_members_streamed_or_whole() -> None:
    rng = np.random.default_rng(4)
    members = (_random_network(True, rng), _random_network(True, rng))
    ensemble = Ensemble(members)
    features = rng.normal(0, 1, (N_FEATURES, 240)).astype(np.float32)
    whole = ensemble.activations(features)
    assert np.allclose(whole, (members[0].activations(features) + members[1].activations(features)) / 2)
    assert not np.allclose(whole, members[0].activations(features))
    stream = StreamingNetwork(ensemble)
    streamed = np.concatenate([stream.push(features[:, a: a + 60]) for a in range(0, 240, 60)], axis=1)
    assert np.allclose(streamed, whole, atol=1e-5)


def test_the_shipped_members_are_the_model_file_and_its_numbered_siblings() -> None:
    for kind in ("beat", "bar"):
        for causal in (False, True):
            paths = model_paths(kind, causal)
            stem = paths[0].stem
            assert paths[0].is_file() and all(p.name.startswith(f"{stem}.") for p in paths[1:])
            assert len(load_network(kind, causal).members) == len(paths)


def test_causal_outputs_do_not_depend_on_the_future() -> None:
    rng = np.random.default_rng(1)
    network = _random_network(True, rng)
    features = rng.normal(0, 1, (N_FEATURES, 200)).astype(np.float32)
    changed = features.copy()
    changed[:, 150:] += 5.0
    a, b = network.activations(features), network.activations(changed)
    assert np.allclose(a[:, :150], b[:, :150]) and not np.allclose(a[:, 150:], b[:, 150:])


def test_the_shipped_networks_load_and_give_probabilities() -> None:
    for causal in (False, True):
        network = load_network("beat", causal)
        assert network.causal == causal and network.receptive_field() > 1000, "tens of seconds of context"
        out = network.activations(np.random.default_rng(2).normal(0, 1, (N_FEATURES, 500)).astype(np.float32))
        assert out.shape == (2, 500) and np.all((out >= 0) & (out <= 1))


def test_long_inputs_in_pieces_give_the_same_values() -> None:
    network = load_network("beat")
    features = np.random.default_rng(3).normal(0, 1, (network.mean.size, 12000)).astype(np.float32)
    assert np.allclose(network.activations(features, chunk=10**9), network.activations(features, chunk=2500), atol=1e-5)
