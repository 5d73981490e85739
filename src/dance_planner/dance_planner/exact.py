"""The exact solver: branch and bound with a Lagrangian bound.

C2 couples segments far apart, so Viterbi alone cannot give the optimum. The objective is split
into the chain (unary, transition and connectivity terms: solved exactly by Viterbi) and one
small problem per same-label pair (g s(a, b)); multipliers lambda price the disagreement
between the chain's clip for a segment and the pair's copy of it. For any lambda,
  L(lambda) = max_x [chain(x) - sum lambda(x)] + sum_p max_(a,b) [g s(a, b) + lambda_p(a, b)]
bounds the optimum from above; subgradient steps at the root make it tight. Depth-first branch
and bound in time order then uses the same lambda: the chain suffix by backward Viterbi, each
pair by its table restricted to what is assigned, both incremental, so a node costs O(K^2).
"""

from __future__ import annotations

import time

import numpy as np

from dance_planner.objective import Objective, chain_viterbi
from dance_planner.search import EPS, SolverResult, feasible_lists, local_search, root_bound

ROOT_ITERATIONS = 150
DUAL_LIMIT = 30_000_000  # pairs x K x K entries of the Lagrangian tables; beyond it, no dual bound


class _Dual:
    def __init__(self, objective: Objective) -> None:
        self.o = objective
        n, k = objective.n, objective.k
        self.pairs = objective.pairs.reshape(-1, 2)
        p = len(self.pairs)
        self.first = np.zeros((p, k))
        self.second = np.zeros((p, k))
        self.base = objective.repetition * objective.similarity  # (K, K)
        self.pairwise = [objective.pairwise(i) for i in range(n - 1)]
        self.by_first = [np.flatnonzero(self.pairs[:, 0] == d) for d in range(n)]
        self.by_second = [np.flatnonzero(self.pairs[:, 1] == d) for d in range(n)]

    def adjusted_unary(self) -> np.ndarray:
        u = self.o.unary.copy()
        if len(self.pairs):
            np.subtract.at(u, self.pairs[:, 0], self.first)
            np.subtract.at(u, self.pairs[:, 1], self.second)
        return u

    def tables(self) -> np.ndarray:
        return self.base[None] + self.first[:, :, None] + self.second[:, None, :]

    def chain(self, unary: np.ndarray) -> tuple[list[np.ndarray], np.ndarray, float]:
        v, x = chain_viterbi(unary, self.pairwise)
        return v, x, float(v[0][x[0]])

    def bound(self) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
        v, x, chain_value = self.chain(self.adjusted_unary())
        if not len(self.pairs):
            return chain_value, x, np.zeros(0, dtype=int), np.zeros(0, dtype=int)
        t = self.tables()
        flat = t.reshape(len(self.pairs), -1)
        best = np.argmax(flat, axis=1)
        a, b = np.divmod(best, self.o.k)
        return chain_value + float(flat[np.arange(len(best)), best].sum()), x, a, b

    def optimise(self, incumbent: float, iterations: int, deadline: float) -> tuple[float, list[np.ndarray]]:
        """Subgradient descent on L; returns the best bound, and candidate primal points seen."""
        best_bound, best_state = np.inf, (self.first.copy(), self.second.copy())
        points = []
        scale = 1.0
        for it in range(iterations):
            if it and time.perf_counter() > deadline:
                break
            value, x, a, b = self.bound()
            points.append(x)
            if value < best_bound - EPS:
                best_bound, best_state = value, (self.first.copy(), self.second.copy())
            else:
                scale *= 0.93
            if not len(self.pairs) or value - incumbent <= EPS:
                break
            g1 = np.zeros_like(self.first)
            g2 = np.zeros_like(self.second)
            rows = np.arange(len(self.pairs))
            g1[rows, a] += 1.0
            g1[rows, x[self.pairs[:, 0]]] -= 1.0
            g2[rows, b] += 1.0
            g2[rows, x[self.pairs[:, 1]]] -= 1.0
            norm = float((g1**2).sum() + (g2**2).sum())
            if norm == 0:
                break
            step = scale * (value - incumbent) / norm
            self.first -= step * g1
            self.second -= step * g2
        self.first, self.second = best_state
        return best_bound, points


def exact(objective: Objective, node_limit: int = 200_000, incumbent: np.ndarray | None = None,
          iterations: int = ROOT_ITERATIONS, seconds: float = 60.0) -> SolverResult:
    """The proven optimum, or (past ``node_limit`` nodes or ``seconds``) the best found and a bound."""
    start = time.perf_counter()
    deadline = start + seconds
    feasible_lists(objective)
    n, k = objective.n, objective.k
    best_x = local_search(objective, objective.viterbi() if incumbent is None else incumbent)
    best = objective.value(best_x)
    if len(objective.pairs) * k * k > DUAL_LIMIT:  # the tables would not fit: the local optimum and the static bound
        return SolverResult(best_x, best, "exact", False, root_bound(objective), time.perf_counter() - start, 0)
    dual = _Dual(objective)
    root, points = dual.optimise(best, iterations, deadline)
    for x in points[-5:]:
        polished = local_search(objective, x)
        value = objective.value(polished)
        if value > best + EPS:
            best, best_x = value, polished
    if root - best <= 1e-9 * max(1.0, abs(root)):
        return SolverResult(best_x, best, "exact", True, best, time.perf_counter() - start, 0)
    unary = dual.adjusted_unary()
    v, _, _ = dual.chain(unary)
    suffix = [np.max(dual.pairwise[i] + v[i + 1][None, :], axis=1) for i in range(n - 1)] + [np.zeros(k)]
    tables = dual.tables()
    rowmax = tables.max(axis=2) if len(dual.pairs) else np.zeros((0, k))
    full_max = rowmax.max(axis=1) if len(dual.pairs) else np.zeros(0)
    x = np.zeros(n, dtype=int)
    nodes = 0
    complete = True

    def search(d: int, chain_value: float, pair_value: float) -> None:
        nonlocal best, best_x, nodes, complete
        nodes += 1
        if nodes > node_limit or (nodes % 256 == 0 and time.perf_counter() > deadline):
            complete = False
            return
        child = chain_value + unary[d]
        if d > 0:
            child = child + dual.pairwise[d - 1][x[d - 1]]
        delta = np.zeros(k)
        for p in dual.by_first[d]:
            delta += rowmax[p] - full_max[p]
        for p in dual.by_second[d]:
            j = dual.pairs[p, 0]
            delta += tables[p, x[j]] - rowmax[p, x[j]]
        bound = child + suffix[d] + pair_value + delta
        for c in np.argsort(-bound):
            if not bound[c] > best + EPS:
                break
            x[d] = c
            if d == n - 1:
                value = objective.value(x)
                if value > best + EPS:
                    best, best_x = value, x.copy()
            else:
                search(d + 1, float(child[c]), float(pair_value + delta[c]))
            if not complete:
                return

    search(0, 0.0, float(full_max.sum()))
    upper = best if complete else root
    return SolverResult(best_x, best, "exact", complete, upper, time.perf_counter() - start, nodes)
