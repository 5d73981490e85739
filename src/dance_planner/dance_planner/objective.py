"""The objective: the one place a plan is scored.

The criteria (problem.py defines their terms) of an assignment x, N segments, x_i the candidate
of segment i:
  E_beat, E_intensity  the mean over segments of the unary terms
  E_repetition         the mean similarity over same-label pairs; 1 when no label repeats
  E_transition, E_connectivity  the mean over boundaries of the pairwise terms; 1 with one segment
E = sum_c k_c E_c. The solvers search it in the separable form
  f(x) = sum_i u_i(x_i) + sum_i b_i(x_i, x_i+1) + g sum_(i,j same label) s(x_i, x_j)
with every weight and mean folded into u, b and g; f equals E (``value`` and ``score`` agree)
up to the constant repetition weight when no label repeats. ``sign=-1`` makes the objective of
the minimum (the "lowest" baseline).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dance_planner.problem import CRITERIA, Problem


def chain_viterbi(unary: np.ndarray, pairwise: list[np.ndarray]) -> tuple[list[np.ndarray], np.ndarray]:
    """The best chain: V[i](x) = the best value of segments i.. given x at i (backward), and the
    assignment that reaches max V[0]. ``unary`` (N, K); ``pairwise[i]`` (K, K) between i and i+1."""
    n, k = unary.shape
    v = [np.zeros(k)] * n
    v[n - 1] = unary[n - 1].copy()
    for i in range(n - 2, -1, -1):
        v[i] = unary[i] + np.max(pairwise[i] + v[i + 1][None, :], axis=1)
    x = np.zeros(n, dtype=int)
    x[0] = int(np.argmax(v[0]))
    for i in range(1, n):
        x[i] = int(np.argmax(pairwise[i - 1][x[i - 1]] + v[i]))
    return v, x


@dataclass
class Objective:
    problem: Problem
    unary: np.ndarray  # (N, K) weighted beat + intensity terms; -inf where infeasible
    transition_weight: float
    connectivity_weight: float
    repetition: float  # g
    labels: np.ndarray  # (N,) label codes
    sign: float = 1.0

    @classmethod
    def of(cls, problem: Problem, sign: float = 1.0) -> Objective:
        n = problem.n_segments
        w = problem.weights
        unary = (w["beat"] * problem.unary["beat"] + w["intensity"] * problem.unary["intensity"]) / n
        repetition = w["repetition"] / len(problem.pairs) if len(problem.pairs) else 0.0
        return cls(
            problem=problem,
            unary=np.where(problem.feasible, sign * unary, -np.inf),
            transition_weight=sign * w["transition"] / max(n - 1, 1),
            connectivity_weight=sign * w["connectivity"] / max(n - 1, 1),
            repetition=sign * repetition,
            labels=np.array([ord(c) for c in problem.segments.labels]),
            sign=sign,
        )

    # -- the arrays the solvers read --
    @property
    def n(self) -> int:
        return int(self.unary.shape[0])

    @property
    def k(self) -> int:
        return int(self.unary.shape[1])

    @property
    def pairs(self) -> np.ndarray:
        return self.problem.pairs

    @property
    def similarity(self) -> np.ndarray:
        return self.problem.similarity

    # -- the criteria --
    def transition_terms(self, boundary: int, a: np.ndarray | slice | int = slice(None),
                         b: np.ndarray | slice | int = slice(None)) -> np.ndarray:
        """1 - |music change - motion change| at ``boundary`` for candidates ``a`` -> ``b``."""
        p = self.problem
        return 1.0 - np.abs(p.music_change[boundary] - p.motion_distance[a, b])

    def criteria(self, x: np.ndarray) -> dict[str, float]:
        """Each criterion E_c in [0, 1] of an assignment (1: best).

        Parameters
        ----------
        x : np.ndarray
            (N,) a candidate index per segment.

        Returns
        -------
        dict
            Criterion name to value, for every criterion of CRITERIA.
        """
        x = np.asarray(x)
        p, n = self.problem, x.size
        rows = np.arange(n)
        out = {
            "beat": float(p.unary["beat"][rows, x].mean()),
            "intensity": float(p.unary["intensity"][rows, x].mean()),
            "repetition": float(p.similarity[x[p.pairs[:, 0]], x[p.pairs[:, 1]]].mean()) if len(p.pairs) else 1.0,
            "transition": float(np.mean(1.0 - np.abs(p.music_change - p.motion_distance[x[:-1], x[1:]]))) if n > 1 else 1.0,
            "connectivity": float(p.connectivity[x[:-1], x[1:]].mean()) if n > 1 else 1.0,
        }
        return {c: out[c] for c in CRITERIA}

    def score(self, x: np.ndarray) -> float:
        """E = sum_c k_c E_c, the weighted sum of ``criteria(x)`` (the problem's weights; ``sign`` not
        applied).
        """
        terms = self.criteria(x)
        return float(sum(self.problem.weights[c] * terms[c] for c in CRITERIA))

    def segment_scores(self, x: np.ndarray, i: int) -> dict[str, float]:
        """Segment i's share of each criterion: its unary terms, its pairs, the boundary after it."""
        x = np.asarray(x)
        p = self.problem
        partners = [b if a == i else a for a, b in p.pairs if i in (a, b)]
        last = i + 1 >= x.size
        scores = {
            "beat": float(p.unary["beat"][i, x[i]]),
            "intensity": float(p.unary["intensity"][i, x[i]]),
            "repetition": float(np.mean([p.similarity[x[i], x[j]] for j in partners])) if partners else 1.0,
            "transition": 1.0 if last else float(self.transition_terms(i, x[i], x[i + 1])),
            "connectivity": 1.0 if last else float(p.connectivity[x[i], x[i + 1]]),
        }
        return {c: scores[c] for c in CRITERIA}

    # -- the separable form --
    def pairwise(self, boundary: int) -> np.ndarray:
        """(K, K) weighted terms between segment ``boundary`` and the next."""
        return self.transition_weight * self.transition_terms(boundary) + self.connectivity_weight * self.problem.connectivity

    def pairwise_from(self, boundary: int, a: int) -> np.ndarray:
        """Row ``a`` of pairwise(boundary): K values, without the K x K matrix."""
        return self.transition_weight * self.transition_terms(boundary, a) + self.connectivity_weight * self.problem.connectivity[a]

    def pairwise_to(self, boundary: int, b: int) -> np.ndarray:
        """Column ``b`` of pairwise(boundary)."""
        return (self.transition_weight * self.transition_terms(boundary, slice(None), b)
                + self.connectivity_weight * self.problem.connectivity[:, b])

    def value(self, x: np.ndarray) -> float:
        return float(self.values(np.asarray(x)[None, :])[0])

    def values(self, xs: np.ndarray) -> np.ndarray:
        """f for a batch of assignments (M, N)."""
        xs = np.asarray(xs)
        p = self.problem
        total = self.unary[np.arange(self.n)[None, :], xs].sum(axis=1)
        if self.n > 1:
            a, b = xs[:, :-1], xs[:, 1:]
            transition = 1.0 - np.abs(p.music_change[None, :] - p.motion_distance[a, b])
            total = total + (self.transition_weight * transition + self.connectivity_weight * p.connectivity[a, b]).sum(axis=1)
        if len(p.pairs):
            total = total + self.repetition * p.similarity[xs[:, p.pairs[:, 0]], xs[:, p.pairs[:, 1]]].sum(axis=1)
        return total

    def suffix_bounds(self) -> list[np.ndarray]:
        """V[i](x): the best value of segments i.. without repetition, given x at i."""
        return chain_viterbi(self.unary, [self.pairwise(i) for i in range(self.n - 1)])[0]

    def viterbi(self) -> np.ndarray:
        """The best assignment ignoring repetition."""
        return chain_viterbi(self.unary, [self.pairwise(i) for i in range(self.n - 1)])[1]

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
                gain += self.repetition * self.problem.similarity[:, x[partners]].sum(axis=1)
        return gain
