"""The library's feature spread: intensity, span and density of every clip, by section."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from motion_library.library import MotionLibrary, section_of  # noqa: E402

MARKERS = {"composed": ("o", "tab:blue"), "mocap": ("^", "tab:red")}


def plot_feature_spread(library: MotionLibrary, path: Path) -> None:
    """Span against intensity (coloured by tempo) and tempo against density, a marker a section."""
    entries = [e for e in library.entries if not e.clip.mirrored]
    sections = sorted({section_of(e.clip.source) for e in entries})
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    tempi = [e.clip.tempo_bpm for e in entries]
    points = None
    for section in sections:
        chosen = [e for e in entries if section_of(e.clip.source) == section]
        marker, colour = MARKERS.get(section, ("s", "tab:green"))
        label = f"{section} ({len(chosen)})"
        points = axes[0].scatter([e.features.span for e in chosen], [e.features.intensity for e in chosen],
                                 c=[e.clip.tempo_bpm for e in chosen], cmap="viridis", vmin=min(tempi), vmax=max(tempi),
                                 marker=marker, s=40, label=label)
        axes[1].scatter([e.clip.tempo_bpm for e in chosen], [e.features.density for e in chosen], c=colour, marker=marker,
                        s=40, label=label)
    if len(entries) <= 60:
        for e in entries:
            axes[0].annotate(e.clip.name, (e.features.span, e.features.intensity), fontsize=6, alpha=0.7)
    axes[0].set_xlabel("span S (m)")
    axes[0].set_ylabel("intensity I (m)")
    axes[0].legend(fontsize=8)
    if points is not None:
        fig.colorbar(points, ax=axes[0], label="native tempo (BPM)")
    axes[1].set_xlabel("native tempo (BPM)")
    axes[1].set_ylabel("density D = I / S")
    axes[1].legend(fontsize=8)
    fig.suptitle(f"{len(entries)} clips from {', '.join(sections)}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
