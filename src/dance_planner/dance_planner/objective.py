"""The objective in the form the solvers search: f(x) = sum_i u_i(x_i) + sum_i b_i(x_i, x_i+1)
+ g sum_(i,j same label) s(x_i, x_j). f equals Problem.score up to a constant (the repetition
weight when no label repeats)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dance_planner.problem import Problem


@dataclass
class Objective:
    unary: np.ndarray  # (N, K), -inf where infeasible
    transition_weight: float
    connectivity_weight: float
    music_change: np.ndarray  # (N - 1,)
    motion_distance: np.ndarray  # (K, K)
    connectivity: np.ndarray  # (K, K)
    similarity: np.ndarray  # (K, K)
    repetition: float  # g
    pairs: np.ndarray  # (P, 2)
    labels: np.ndarray  # (N,) label codes
    sign: float = 1.0  # -1: the objective of the minimum ("lowest" baseline)

    @classmethod
    def of(cls, problem: Problem, sign: float = 1.0) -> Objective:
        n = problem.n_segments
        w = problem.weights
        unary = problem.unary_total()
        return cls(
            unary=np.where(np.isfinite(unary), sign * unary, -np.inf),
            transition_weight=sign * w["transition"] / max(n - 1, 1),
            connectivity_weight=sign * w["connectivity"] / max(n - 1, 1),
            music_change=problem.music_change,
            motion_distance=problem.motion_distance,
            connectivity=problem.connectivity,
            similarity=problem.similarity,
            repetition=sign * problem.repetition_weight(),
            pairs=problem.pairs,
            labels=np.array([ord(c) for c in problem.segments.labels]),
            sign=sign,
        )

    @property
    def n(self) -> int:
        return int(self.unary.shape[0])

    @property
    def k(self) -> int:
        return int(self.unary.shape[1])

    def pairwise(self, boundary: int) -> np.ndarray:
        transition = 1.0 - np.abs(self.music_change[boundary] - self.motion_distance)
        return self.transition_weight * transition + self.connectivity_weight * self.connectivity

    def pairwise_from(self, boundary: int, a: int) -> np.ndarray:
        """Row ``a`` of pairwise(boundary): K values, without the K x K matrix."""
        transition = 1.0 - np.abs(self.music_change[boundary] - self.motion_distance[a])
        return self.transition_weight * transition + self.connectivity_weight * self.connectivity[a]

    def pairwise_to(self, boundary: int, b: int) -> np.ndarray:
        """Column ``b`` of pairwise(boundary)."""
        transition = 1.0 - np.abs(self.music_change[boundary] - self.motion_distance[:, b])
        return self.transition_weight * transition + self.connectivity_weight * self.connectivity[:, b]

    def value(self, x: np.ndarray) -> float:
        return float(self.values(np.asarray(x)[None, :])[0])

    def values(self, xs: np.ndarray) -> np.ndarray:
        """f for a batch of assignments (M, N)."""
        xs = np.asarray(xs)
        total = self.unary[np.arange(self.n)[None, :], xs].sum(axis=1)
        if self.n > 1:
            a, b = xs[:, :-1], xs[:, 1:]
            transition = 1.0 - np.abs(self.music_change[None, :] - self.motion_distance[a, b])
            total = total + (self.transition_weight * transition + self.connectivity_weight * self.connectivity[a, b]).sum(axis=1)
        if len(self.pairs):
            total = total + self.repetition * self.similarity[xs[:, self.pairs[:, 0]], xs[:, self.pairs[:, 1]]].sum(axis=1)
        return total

    def suffix_bounds(self) -> list[np.ndarray]:
        """V[i](x): the best value of segments i.. without repetition, given x at i (Viterbi backward)."""
        v = [np.zeros(self.k)] * self.n
        v[self.n - 1] = self.unary[self.n - 1].copy()
        for i in range(self.n - 2, -1, -1):
            v[i] = self.unary[i] + np.max(self.pairwise(i) + v[i + 1][None, :], axis=1)
        return v

    def viterbi(self) -> np.ndarray:
        """The best assignment ignoring repetition."""
        v = self.suffix_bounds()
        x = np.zeros(self.n, dtype=int)
        x[0] = int(np.argmax(v[0]))
        for i in range(1, self.n):
            x[i] = int(np.argmax(self.pairwise_from(i - 1, x[i - 1]) + v[i]))
        return x

    def local_gain(self, x: np.ndarray, i: int) -> np.ndarray:
        """f's terms that involve segment i, for every candidate at i (others fixed)."""
        gain = self.unary[i].copy()
        if i > 0:
            gain += self.pairwise_from(i - 1, x[i - 1])
        if i + 1 < self.n:
            gain += self.pairwise_to(i, x[i + 1])
        if self.repetition:
            partners = np.flatnonzero((self.labels == self.labels[i]) & (np.arange(self.n) != i))
            if partners.size:
                gain += self.repetition * self.similarity[:, x[partners]].sum(axis=1)
        return gain
