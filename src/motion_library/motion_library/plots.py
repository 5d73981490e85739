"""The library's feature spread: intensity, span and density of every clip."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from motion_library.library import MotionLibrary  # noqa: E402


def plot_feature_spread(library: MotionLibrary, path: Path) -> None:
    entries = [e for e in library.entries if not e.clip.mirrored]
    intensity = [e.features.intensity for e in entries]
    span = [e.features.span for e in entries]
    density = [e.features.density for e in entries]
    tempo = [e.clip.tempo_bpm for e in entries]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    points = axes[0].scatter(span, intensity, c=tempo, cmap="viridis", s=40)
    for e, x, y in zip(entries, span, intensity):
        axes[0].annotate(e.clip.name, (x, y), fontsize=6, alpha=0.7)
    axes[0].set_xlabel("span S (m)")
    axes[0].set_ylabel("intensity I (m)")
    fig.colorbar(points, ax=axes[0], label="native tempo (BPM)")
    axes[1].scatter(tempo, density, c="tab:orange", s=40)
    axes[1].set_xlabel("native tempo (BPM)")
    axes[1].set_ylabel("density D = I / S")
    fig.suptitle(f"{len(entries)} clips of the default library")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
