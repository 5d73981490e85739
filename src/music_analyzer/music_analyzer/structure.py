"""Song structure: k-means over standardised segment features, letters by first appearance."""

from __future__ import annotations

import string
from dataclasses import dataclass

import numpy as np
from sklearn.cluster import KMeans
from sklearn.metrics import pairwise_distances
from sklearn.preprocessing import StandardScaler

MAX_AUTO_CLUSTERS = 8


@dataclass(frozen=True)
class Structure:
    labels: str  # one letter per segment, the first always "A"
    clusters: np.ndarray  # cluster index per segment; cluster k has letter chr(ord("A") + k)
    centroids: np.ndarray  # (n_clusters, n_features), standardised feature space
    standardised: np.ndarray  # (n_segments, n_features)


def silhouette(distances: np.ndarray, labels: np.ndarray) -> float:
    """Mean silhouette; singletons take the median within-cluster distance of the others as a(i)."""
    clusters = np.unique(labels)
    own = np.zeros(labels.size)
    nearest = np.full(labels.size, np.inf)
    for k in clusters:
        members = labels == k
        count = members.sum()
        mean_to_k = distances[:, members].sum(axis=1) / np.maximum(count - members, 1)
        own[members] = mean_to_k[members] if count > 1 else np.nan
        nearest[~members] = np.minimum(nearest[~members], distances[~members][:, members].mean(axis=1))
    typical = np.nanmedian(own) if np.any(np.isfinite(own)) else 0.0
    own = np.where(np.isnan(own), typical, own)
    return float(np.mean((nearest - own) / np.maximum(np.maximum(nearest, own), 1e-12)))


class SegmentClusterer:
    """scikit-learn style and deterministic: ``fit(features)`` sets ``labels_`` (the cluster of
    each segment, numbered by first appearance), ``centroids_`` (standardised feature space) and
    ``structure_`` (letters and all); ``predict(features)`` gives new segments the nearest
    centroid's cluster; ``fit_predict`` returns the Structure.

    ``n_clusters=0`` chooses n in 2..min(8, n_segments // 2 + 1) by the best mean silhouette,
    taking 1 when no n reaches ``min_silhouette`` (a song whose segments are all alike has one
    part). A segment alone in its cluster (a bridge heard once) is scored as if its cluster had
    the median spread of the others, not 0 as in Rousseeuw's silhouette, which would forbid
    single-occurrence parts.
    """

    def __init__(self, n_clusters: int = 0, random_state: int = 0, min_silhouette: float = 0.1) -> None:
        if n_clusters < 0:
            raise ValueError(f"n_clusters must be >= 0 (0 chooses automatically), got {n_clusters}")
        self.n_clusters = n_clusters
        self.random_state = random_state
        self.min_silhouette = min_silhouette

    def _kmeans(self, x: np.ndarray, n: int) -> np.ndarray:
        model = KMeans(n_clusters=n, n_init=10, random_state=self.random_state)
        return model.fit_predict(x)

    def _choose_n(self, x: np.ndarray) -> int:
        n_segments = x.shape[0]
        best_n, best_score = 1, self.min_silhouette
        distances = pairwise_distances(x)
        for n in range(2, min(MAX_AUTO_CLUSTERS, n_segments // 2 + 1) + 1):
            labels = self._kmeans(x, n)
            if len(set(labels)) < 2:
                continue
            score = silhouette(distances, labels)
            if score > best_score + 1e-9:
                best_n, best_score = n, score
        return best_n

    def fit(self, features: np.ndarray) -> SegmentClusterer:
        """Cluster the segments' feature rows.

        Parameters
        ----------
        features : np.ndarray
            (n_segments, n_features) one row per segment, unscaled (standardised here).

        Returns
        -------
        SegmentClusterer
            Itself, with ``labels_`` (n_segments,), ``centroids_`` (n_clusters, n_features, in the
            standardised space), ``scaler_`` and ``structure_`` set. Clusters are numbered, and
            lettered, in the order they first occur.

        Raises
        ------
        ValueError
            ``features`` is not a non-empty 2-D array.
        """
        features = np.asarray(features, dtype=float)
        if features.ndim != 2 or features.shape[0] == 0:
            raise ValueError("features must be a non-empty (n_segments, n_features) array")
        self.scaler_ = StandardScaler().fit(features)
        x = np.nan_to_num(self.scaler_.transform(features))
        n = self.n_clusters or self._choose_n(x)
        n = min(n, x.shape[0])
        raw = self._kmeans(x, n) if n > 1 else np.zeros(x.shape[0], dtype=int)
        order: dict[int, int] = {}
        for cluster in raw:
            order.setdefault(int(cluster), len(order))
        clusters = np.array([order[int(c)] for c in raw])
        centroids = np.array([x[clusters == k].mean(axis=0) for k in range(len(order))])
        letters = string.ascii_uppercase
        self.labels_, self.centroids_ = clusters, centroids
        self.structure_ = Structure(
            labels="".join(letters[c] if c < 26 else "?" for c in clusters),
            clusters=clusters,
            centroids=centroids,
            standardised=x,
        )
        return self

    def predict(self, features: np.ndarray) -> np.ndarray:
        """The cluster of each row of ``features``: its nearest centroid.

        Parameters
        ----------
        features : np.ndarray
            (n, n_features) rows in the units ``fit`` saw.

        Returns
        -------
        np.ndarray
            (n,) cluster indices.
        """
        x = np.nan_to_num(self.scaler_.transform(np.atleast_2d(np.asarray(features, dtype=float))))
        return np.argmin(pairwise_distances(x, self.centroids_), axis=1)

    def fit_predict(self, features: np.ndarray) -> Structure:
        """``fit(features).structure_``: the labels string, clusters and centroids of the segments.
        """
        return self.fit(features).structure_
