"""The adaptive cover of a window in the plane by proved, refuted and undecided boxes.

A box is a path over ``"0123"`` from the window (quadrant ``d``: x-half ``d & 1``, y-half
``d >> 1``), so the leaves tile the window exactly and their areas are ``area / 4^depth``.
Each leaf is

* **proved** with an ``L``: every L-step row of ``ΔD^l S`` (:meth:`PlaneFamily.rows`) has, on
  the closed box, ``Σ_j |Γ_j| < 1``, decided by tensor Bernstein coefficients
  (:mod:`prover.algebra.bernstein2`): an entry whose coefficients are all ≥ 0 (all ≤ 0) counts
  with sign +1 (−1) in a signed sum whose largest coefficient bounds it; an entry of unfixed sign
  counts with the largest absolute coefficient.  The bound < 1 gives the L-step operator ∞-norm
  < 1 at every point of the box: ``ΔD^l S`` is contractive, ``C^l`` (DGL88 Theorems 3.4, 4.1);
* **proved** with an invariant polytope (:mod:`prover.methods.plane.polytope`) where no L-step
  norm at the centre is < 1 but the float JSR estimate is;
* **refuted** by a condition ``f ≤ 0`` of :mod:`prover.methods.plane.refute` (all Bernstein
  coefficients of f on the box ≤ 0);
* **undecided** otherwise (left when the undecided area is at most ``gap`` times the window's,
  at the depth limit, at ``max_boxes`` boxes classified, or at the time limit).

Floats only choose what to try (every claim is exact): the products of length ≤ ``max_length`` at the
centre and the four corners (:meth:`RegionSearch.float_tests`).  Where one looks refuting at a point of
the closed box no proof can hold there (ρ(P) ≥ 1 at that point); the box is refuted if one condition
looks refuting at every corner and its Bernstein coefficients are ≤ 0, else split at once.  Otherwise
L-step rows (L ≤ 4), an invariant polytope (nearby proved boxes' polytopes and the parent's vertices first,
see :meth:`RegionSearch.polytope`), L = 5…8.

Boxes are visited breadth first in path order, in blocks of :data:`BLOCK`; a box's outcome is a function
of its path and its :class:`Hints`, which come from the blocks before, so the boxes of a block may run in
parallel (any ``concurrent.futures.Executor``: ``--jobs``, dask) and the leaves are the same for every
executor and on every run — unless the time limit ends the search (``max_boxes`` is the deterministic
budget).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
from flint import fmpq, fmpq_mpoly_ctx

from prover.check.limits import MAX_REGION_WORK
from prover.algebra.bernstein2 import bernstein_float, bernstein_grid, bernstein_integers, dense_rows
from prover.methods.plane.family import FloatGuide, PlaneFamily
from prover.methods.plane import refute
from prover.methods.plane.refute import MAX_PAIR_DEGREE, TESTS, Condition, condition_polynomial, pair_degree
from prover.methods.jsr.polytope_search import estimate_jsr
from prover.methods.jsr.products import lyndon_words
from prover.methods.jsr.matrices import float_matrix
from prover.methods.plane.ball_polytope import ball_polytope
from prover.methods.plane.polytope import (BoxPolytope, ReuseCache, box_polytope, box_polytope_small, control_matrices,
                                           fit_small, mixed_estimate, reuse_polytope, small_order)

__all__ = ["Hints", "Leaf", "Outcome", "RegionSearch", "box_of", "classify_boxes", "search_region"]

BALL_SIZE = 5
"""For matrices of this order and above a new polytope is built at the box centre with a ball inside
(:mod:`prover.methods.plane.ball_polytope`); below it from the box's coefficient matrices
(:func:`box_polytope`, corner cutting's 2 × 2).  The six-point family's 8 × 8 coefficient-matrix polytopes
did not close on any box (24 vertices; 400 on a box of side 10⁻³)."""


def exact_rows_bound(dense, degrees, rows, box) -> bool:
    """Exactly: every row ``ids`` of entries (rows of ``dense``) has bound < 1 on ``box``."""
    num, q = bernstein_integers(dense, degrees, box)
    lo = [min(b) for b in num]
    hi = [max(b) for b in num]
    for ids in rows:
        fixed_pos = [i for i in ids if lo[i] >= 0]
        fixed_neg = [i for i in ids if lo[i] < 0 and hi[i] <= 0]
        loose = sum(max(-lo[i], hi[i]) for i in ids if lo[i] < 0 < hi[i])
        if fixed_pos or fixed_neg:
            cols = zip(*([num[i] for i in fixed_pos] + [[-v for v in num[i]] for i in fixed_neg]))
            best = max(sum(c) for c in cols)
        else:
            best = 0
        if best + loose >= q:
            return False
    return True


FLOAT_TESTS = {
    "eigenvalue >= 1": lambda P, det, eye: np.linalg.det(eye - P),
    "eigenvalue <= -1": lambda P, det, eye: np.linalg.det(eye + P),
    "det >= 1": lambda P, det, eye: 1 - det,
    "det <= -1": lambda P, det, eye: 1 + det,
}
"""The float value of each test's ``f`` on a stack of products (search only: which conditions to try);
``pair product >= 1`` comes from the eigenvalues :meth:`RegionSearch.float_tests` computes anyway.  Another
test of :data:`prover.methods.plane.refute.TESTS` not listed here is tried when the refute module offers
``float_values(test, P)`` (an array, one value per product; ``f <= 0`` refutes), else never."""


def _pair_products(ev: np.ndarray) -> np.ndarray:
    """``Π_{i<j} (1 − λ_iλ_j)`` from the eigenvalues (rows) of a stack of matrices: the float value of
    ``det(I − Λ²P)`` (the test ``pair product >= 1``, computed in :meth:`RegionSearch.float_tests`)."""
    i, j = np.triu_indices(ev.shape[-1], 1)
    return np.prod(1 - ev[:, i] * ev[:, j], axis=1).real


def _float_test(test: str):
    if test in FLOAT_TESTS:
        return FLOAT_TESTS[test]
    hook = getattr(refute, "float_values", None)
    if hook is None:
        return None
    return lambda P, det, eye: hook(test, P)


def spectral_radii(P: np.ndarray, det: np.ndarray, ev: np.ndarray | None = None) -> np.ndarray:
    """``ρ`` of each matrix of the stack ``P`` (floats; 2 × 2 in closed form; ``ev``: the eigenvalues,
    if computed already)."""
    if P.shape[-1] == 2:
        half = (P[:, 0, 0] + P[:, 1, 1]) / 2
        disc = half * half - det
        return np.where(disc >= 0, np.abs(half) + np.sqrt(np.abs(disc)), np.sqrt(np.abs(det)))
    return np.abs(np.linalg.eigvals(P) if ev is None else ev).max(axis=1)


def box_of(window, path: str):
    """The closed box of ``path`` inside ``window = (x0, x1, y0, y1)`` (fmpq or Fraction): digit d takes
    the x-half ``d & 1`` and the y-half ``d >> 1``."""
    x0, x1, y0, y1 = window
    for d in path:
        k = int(d)
        xm, ym = (x0 + x1) / 2, (y0 + y1) / 2
        x0, x1 = (xm, x1) if k & 1 else (x0, xm)
        y0, y1 = (ym, y1) if k >> 1 else (y0, ym)
    return (x0, x1, y0, y1)


@dataclass
class Leaf:
    path: str
    status: str            # "proved", "refuted", "undecided"
    steps: int | None = None       # L of a proved box
    polytope: object = None        # or its BoxPolytope
    condition: int | None = None   # index of the refuting condition


@dataclass
class Outcome:
    """What :meth:`RegionSearch.classify` found for one box (plain data, picklable): ``status`` ``"proved"``,
    ``"refuted"`` or ``"split"`` (nothing proved: refine), with the L, the polytope (``BoxPolytope``) or the
    refuting ``(word, test)``; ``tried`` is a rational vertex set the search built for a split box (a hint
    for its children)."""

    path: str
    status: str
    steps: int | None = None
    polytope: object = None
    key: tuple[str, str] | None = None
    tried: list | None = None


@dataclass(frozen=True)
class Hints:
    """What a box may reuse, fixed before its block runs (so the result does not depend on the order or
    the number of workers): the polytopes of the nearest proved boxes, and the parent's tried vertices."""

    near: tuple = ()
    parent: list | None = None


@dataclass
class _Rows:
    degrees: tuple[int, int]
    dense: object
    rows: list[list[int]]
    dense_float: object = None


BLOCK = 64
"""Boxes per block: the boxes of a block are classified independently (in parallel with an executor) with
the hints of the blocks before it, then taken in path order."""
CHUNK = 4
"""Boxes per task sent to an executor."""
NEAR = 3
"""Polytopes of nearby proved boxes tried before a new search."""


@dataclass
class RegionSearch:
    """The search (see module docstring); ``conditions`` in the order first used."""

    fam: PlaneFamily
    window: tuple
    gap: Fraction
    max_steps: int = 10
    max_length: int = 6
    max_depth: int = 12
    time_limit: float | None = None
    polytopes: bool = True
    max_vertices: int = 24
    max_boxes: int | None = None
    conditions: list[Condition] = field(default_factory=list)
    leaves: list[Leaf] = field(default_factory=list)
    stopped: str | None = None
    work: int = 0
    boxes: int = 0

    def __post_init__(self):
        self.guide = FloatGuide(self.fam)
        self._rows: dict[int, _Rows] = {}
        self._cond_index: dict[tuple[str, str], int] = {}
        self._cond_cache: dict[tuple[str, str], object] = {}
        self._cond_dense: dict[tuple[str, str], tuple] = {}
        self._cond_float: dict[tuple[str, str], object] = {}
        self._pair_words: dict[str, bool] = {}
        self._reuse: dict[int, ReuseCache] = {}  # id(polytope) -> its cache (speed only: results do not depend on it)
        self.words = lyndon_words(self.max_length, "0123456789"[:self.fam.arity])
        self._small = small_order(self.max_vertices, self.fam.size)

    # -- proofs ---------------------------------------------------------------

    def rows(self, L: int) -> _Rows:
        if L not in self._rows:
            rows = self.fam.rows(L)
            index: dict = {}
            entries: list = []
            idx_rows = []
            for row in rows:
                ids = []
                for c in row:
                    key = tuple(sorted(c.to_dict().items()))
                    if key not in index:
                        index[key] = len(entries)
                        entries.append(c.to_dict())
                    ids.append(index[key])
                idx_rows.append(ids)
            dx, dy = self.fam.degrees()
            degs = (L * dx, L * dy)
            dense = dense_rows(entries, degs)
            dense_float = np.array([[float(v) for v in row] for row in dense.tolist()]) if entries else np.zeros((0, 1))
            self._rows[L] = _Rows(degs, dense, idx_rows, dense_float)
        return self._rows[L]

    def proves(self, box, L: int) -> bool:
        """Every row's bound < 1 on the box (module docstring): a float filter, then exact."""
        r = self.rows(L)
        fb = bernstein_float(r.dense_float, r.degrees, box)
        lo, hi = fb.min(axis=1), fb.max(axis=1)
        tol = 1e-12
        signs = np.where(lo >= tol, 1, np.where(hi <= -tol, -1, 0))
        for ids in r.rows:
            fixed = [(signs[i], i) for i in ids if signs[i]]
            loose = sum(max(-lo[i], hi[i]) for i in ids if not signs[i])
            best = max(sum(s * fb[i] for s, i in fixed)) if fixed else 0.0
            if best + loose >= 1 - 1e-9:
                return False
        return exact_rows_bound(r.dense, r.degrees, r.rows, box)

    # -- refutations ----------------------------------------------------------

    def condition(self, word: str, test: str):
        key = (word, test)
        if key not in self._cond_cache:
            f = condition_polynomial(self.fam, word, test)
            self._cond_cache[key] = f
            degs = tuple(f.degrees()) if not f.is_zero() else (0, 0)
            self._cond_dense[key] = (degs, dense_rows([f.to_dict()], degs))
        return self._cond_cache[key]

    def refutes(self, box, key) -> bool:
        f = self.condition(*key)
        if f.is_zero():
            return True
        degs, dense = self._cond_dense[key]
        if key not in self._cond_float:
            row = np.array([float(v) for v in dense.entries()])
            self._cond_float[key] = (row / max(1.0, float(np.max(np.abs(row)))))[None, :]
        if float(np.max(bernstein_float(self._cond_float[key], degs, box))) > 1e-9:  # a float filter
            return False
        return all(c <= 0 for c in bernstein_grid(dense, degs, box))

    def _pair_ok(self, word: str) -> bool:
        """Whether ``pair product >= 1`` is tried for ``word``: short words (:data:`MAX_PAIR_DEGREE`) of
        matrices larger than 2 × 2 (for 2 × 2 it is ``det >= 1``)."""
        if word not in self._pair_words:
            self._pair_words[word] = self.fam.size > 2 and pair_degree(self.fam, word) <= MAX_PAIR_DEGREE
        return self._pair_words[word]

    def float_tests(self, points) -> tuple[np.ndarray, np.ndarray]:
        """At each point (floats): the value of every (word, test) of :meth:`keys` (``f``; ≤ 0 refutes) and
        the largest ``ρ(P)^{1/k}`` over the words (search only)."""
        mats = self.guide.at_many([p[0] for p in points], [p[1] for p in points])  # (m, points, n, n)
        n = mats.shape[-1]
        eye = np.eye(n)
        tests = [(t, _float_test(t)) for t in TESTS]
        vals = np.full((len(points), len(self.words) * len(tests)), np.inf)
        rho = np.zeros(len(points))
        prods: dict[str, np.ndarray] = {}

        def prod(w: str) -> np.ndarray:
            if w not in prods:
                prods[w] = mats[int(w)] if len(w) == 1 else prod(w[:-1]) @ mats[int(w[-1])]
            return prods[w]
        for k, w in enumerate(self.words):
            P = prod(w)
            d = np.linalg.det(P)
            ev = np.linalg.eigvals(P) if n > 2 else None  # once, for ρ and the pair test
            for j, (t, fn) in enumerate(tests):
                if t == "pair product >= 1":
                    if self._pair_ok(w):
                        vals[:, len(tests) * k + j] = _pair_products(ev)
                elif fn is not None:
                    vals[:, len(tests) * k + j] = fn(P, d, eye)
            rho = np.maximum(rho, spectral_radii(P, d, ev) ** (1 / len(w)))
        return vals, rho

    def keys(self) -> list[tuple[str, str]]:
        return [(w, t) for w in self.words for t in TESTS]

    # -- one box --------------------------------------------------------------------

    def _points(self, path: str) -> list[tuple[float, float]]:
        """The centre and the four corners of the box (floats)."""
        box = box_of(self.window, path)
        xs, ys = (float(box[0]), float(box[1])), (float(box[2]), float(box[3]))
        return [(float((box[0] + box[1]) / 2), float((box[2] + box[3]) / 2))] + [(u, v) for u in xs for v in ys]

    def classify_chunk(self, items: list[tuple[str, Hints]]) -> list[Outcome]:
        """:meth:`classify` of each ``(path, hints)``, the float tests of all their points in one batch."""
        points = [pt for p, _ in items for pt in self._points(p)]
        vals, rho = self.float_tests(points)
        return [self.classify(p, h, (vals[5 * k:5 * k + 5], rho[5 * k:5 * k + 5])) for k, (p, h) in enumerate(items)]

    def classify(self, path: str, hints: Hints = Hints(), tests=None) -> Outcome:
        """The box of ``path``: refuted, proved or split; a function of ``path`` and ``hints`` only (``tests``:
        :meth:`float_tests` of its :meth:`_points`, if computed already)."""
        box = box_of(self.window, path)
        points = self._points(path)
        x, y = points[0]
        vals, rho = self.float_tests(points) if tests is None else tests
        low = vals <= 1e-9
        if low.any():
            # a point of the closed box where a product looks refuting: no proof is possible; a refutation
            # needs one condition at every corner (f <= 0 on the whole box)
            common = np.nonzero(low.all(axis=0))[0]
            keys = self.keys()
            for k in sorted(common, key=lambda k: (round(vals[0, k] * 2**20), k))[:4]:  # most negative at the centre
                # first, on a 2^-20 grid (float noise does not reorder exact ties)
                if self.refutes(box, keys[k]):
                    return Outcome(path, "refuted", key=keys[k])
            return Outcome(path, "split")
        if rho.max() >= 1 - 1e-12:
            return Outcome(path, "split")
        mats = self.guide.at(x, y)
        norms = FloatGuide.norms(mats, self.max_steps)
        small = [L for L, nv in enumerate(norms, start=1) if nv < 1]
        for L in [L for L in small if L <= 4][:2]:  # short L-step rows first (cheap to check)
            if self.proves(box, L):
                return Outcome(path, "proved", steps=L)
        poly, tried = self.polytope(path, box, mats, hints)  # then a polytope before long rows
        if poly is not None:
            return Outcome(path, "proved", polytope=poly)
        for L in [L for L in small if L > 4][:2]:
            if self.proves(box, L):
                return Outcome(path, "proved", steps=L)
        return Outcome(path, "split", tried=tried)

    def polytope(self, path, box, mats, hints: Hints):
        """``(polytope or None, vertices tried)``: a nearby box's polytope with its own bases (no search), the
        parent's tried vertices with new bases (small orders), then a new search.  (Re-fitting the nearby
        boxes' vertices with new bases was measured: it succeeded 13 times in 5722 at the gap 1/100 and cost
        about 10 % of the run, so it is not tried.)"""
        if not self.polytopes or len(path) < 3:
            return None, None
        controls = control_matrices(self.fam, box)
        for prev in hints.near:
            poly = reuse_polytope(prev, controls, self._reuse_cache(prev))
            if poly is not None:
                return poly, None
        if self._small:
            if hints.parent:  # the parent's tried vertices with new bases (no search)
                poly = fit_small(hints.parent, controls)
                if poly is not None:
                    return poly, None
            return box_polytope_small(self.fam, box, mats, controls, max_vertices=max(self.max_vertices, 40))
        if self.fam.size >= BALL_SIZE:  # from the centre, with a ball inside (large matrices: six-point family)
            est = estimate_jsr(tuple(mats), 6)
            if est.rho >= 1 - 1e-6:
                return None, None
            return ball_polytope(controls, mats, est=est), None
        if mixed_estimate([float_matrix(m) for tup in controls for m in tup]) >= 1 - 1e-9:
            return None, None  # products of the Bernstein coefficient matrices reach 1: no polytope can close
        return box_polytope(self.fam, box, mats, max_vertices=self.max_vertices), None

    def _reuse_cache(self, poly) -> ReuseCache:
        """The :class:`ReuseCache` of a proved polytope (the last 64 kept; a cache only saves work)."""
        key = id(poly)
        cache = self._reuse.get(key)
        if cache is None or cache.poly is not poly:
            cache = self._reuse[key] = ReuseCache(poly)
            if len(self._reuse) > 64:
                del self._reuse[next(iter(self._reuse))]
        return cache

    def leaf_work(self, leaf: Leaf) -> int:
        """The checker's work count of a leaf (prover/check/limits.py MAX_REGION_WORK)."""
        n, m = self.fam.size, self.fam.arity
        dx, dy = self.fam.degrees()
        if leaf.status == "proved" and leaf.polytope is not None:
            return len(leaf.polytope.bases) * (2 * n * n + 16) + len(set(leaf.polytope.bases)) * n ** 3
        if leaf.status == "proved":
            L = leaf.steps
            return (1 + n * (m ** L - 1) // (m - 1)) * (L * dx + 1) * (L * dy + 1)
        if leaf.status == "refuted":
            fx, fy = self.conditions[leaf.condition].f.degrees()
            return (fx + 1) * (fy + 1)
        return 0

    # -- the search ---------------------------------------------------------------

    def _leaf(self, out: Outcome) -> Leaf:
        if out.status == "refuted":
            if out.key not in self._cond_index:
                self._cond_index[out.key] = len(self.conditions)
                self.conditions.append(Condition(out.key[0], out.key[1], self.condition(*out.key)))
                self.work += 4 ** len(out.key[0]) * self.fam.size ** 3  # the checker's count of a refuted set
                if out.key[1] == "pair product >= 1":  # and of its Newton identities (check/region.py pair_work)
                    n = self.fam.size
                    self.work += (n * (n - 1) // 2) ** 2 * (pair_degree(self.fam, out.key[0]) + 1) ** 2
            return Leaf(out.path, "refuted", condition=self._cond_index[out.key])
        return Leaf(out.path, "proved", steps=out.steps, polytope=out.polytope)

    def _centre(self, path: str) -> tuple[float, float]:
        b = box_of(self.window, path)
        return float((b[0] + b[1]) / 2), float((b[2] + b[3]) / 2)

    def _hints(self, path: str, proved: list, tried: dict) -> Hints:
        """The polytopes of the ``NEAR`` proved boxes nearest to the box's centre (ties: the earlier), and the
        parent's tried vertices."""
        near = ()
        if proved:
            x, y = self._centre(path)
            pts = np.array([c for c, _ in proved[-512:]])
            d = (pts[:, 0] - x) ** 2 + (pts[:, 1] - y) ** 2
            order = np.argsort(d, kind="stable")[:NEAR]
            near = tuple(proved[-512:][int(k)][1] for k in order)
        return Hints(near, tried.get(path[:-1]))

    def _classify_block(self, items: list[tuple[str, Hints]], executor, deadline: float | None) -> list[Outcome]:
        """The outcomes of the block's boxes in path order; at the deadline (a time limit) only the first ones."""
        def late() -> bool:
            return deadline is not None and time.monotonic() > deadline
        out: list[Outcome] = []
        chunks = [items[k:k + CHUNK] for k in range(0, len(items), CHUNK)]
        if executor is None:
            for chunk in chunks:
                if out and late():
                    break
                out += self.classify_chunk(chunk)
            return out
        spec = self.plain()
        futures = [executor.submit(classify_boxes, spec, plain_items(c)) for c in chunks]
        for k, fut in enumerate(futures):
            if out and late():
                for f in futures[k:]:
                    f.cancel()
                break
            out += [outcome_from_plain(o) for o in fut.result()]
        return out

    def plain(self) -> dict:
        """The search's settings as plain data (workers rebuild it: flint polynomials do not pickle)."""
        return {"params": list(self.fam.params), "arity": self.fam.arity, "l": self.fam.l,
                "g": [[[int(i), int(j), int(c.p), int(c.q)] for (i, j), c in sorted(e.to_dict().items())]
                      for e in self.fam.g],
                "window": [[int(v.p), int(v.q)] for v in self.window],
                "max_steps": self.max_steps, "max_length": self.max_length, "polytopes": self.polytopes,
                "max_vertices": self.max_vertices}

    def run(self, executor=None) -> list[Leaf]:
        """Breadth first, each level in path order, in blocks of :data:`BLOCK` boxes (in parallel with an
        ``executor``; the leaves are the same for every executor); stops when the undecided area is at most
        ``gap`` of the window, at ``max_boxes`` boxes classified, at the time limit or the depth limit."""
        t0 = time.monotonic()
        undecided = Fraction(1)  # as a fraction of the window
        level = [""]
        depth = 0
        leaves: list[Leaf] = []
        proved: list = []      # (centre, polytope) of the polytope boxes, in order
        tried: dict = {}       # path -> the vertex set its search tried (hints for the children)
        while level:
            nxt: list[str] = []
            new_tried: dict = {}
            stop = None
            k = 0
            while k < len(level) and stop is None:
                if undecided <= self.gap:
                    stop = "gap"
                    break
                if self.time_limit is not None and time.monotonic() - t0 > self.time_limit:
                    stop = "time limit"
                    break
                if self.max_boxes is not None and self.boxes >= self.max_boxes:
                    stop = "box limit"
                    break
                size = BLOCK if self.max_boxes is None else min(BLOCK, self.max_boxes - self.boxes)
                block = level[k:k + size]
                deadline = None if self.time_limit is None else t0 + self.time_limit
                results = self._classify_block([(p, self._hints(p, proved, tried)) for p in block], executor, deadline)
                for out in results:  # in path order: the first box past the gap stops, as one by one
                    if undecided <= self.gap:
                        stop = "gap"
                        break
                    self.boxes += 1
                    k += 1
                    if out.status == "split":
                        if depth < self.max_depth:
                            nxt += [out.path + d for d in "0123"]
                            if out.tried:
                                new_tried[out.path] = out.tried
                        else:
                            leaves.append(Leaf(out.path, "undecided"))
                        continue
                    leaf = self._leaf(out)
                    work = self.leaf_work(leaf)
                    if self.work + work > MAX_REGION_WORK * 9 // 10:  # the checker's limit, with room for products
                        stop = "work limit"
                        k -= 1
                        self.boxes -= 1
                        break
                    self.work += work
                    leaves.append(leaf)
                    undecided -= Fraction(1, 4 ** depth)
                    if leaf.polytope is not None:
                        proved.append((self._centre(out.path), leaf.polytope))
                if stop is None and len(results) < len(block):  # the deadline cut the block short
                    stop = "time limit"
            if stop is not None:
                leaves += [Leaf(p, "undecided") for p in level[k:] + nxt]
                self.stopped = None if stop == "gap" else stop
                break
            if not nxt and undecided > self.gap and depth >= self.max_depth:
                self.stopped = "depth limit"
            tried = new_tried
            level, depth = nxt, depth + 1
        leaves.sort(key=lambda lf: lf.path)
        self.leaves = leaves
        return leaves


# -- workers (an executor's processes, or dask's machines) ---------------------------------------------------

_SEARCHES: dict = {}


def search_from_plain(spec: dict) -> RegionSearch:
    """The :class:`RegionSearch` of :meth:`RegionSearch.plain` (memoised per process)."""
    key = json.dumps(spec, sort_keys=True)
    s = _SEARCHES.get(key)
    if s is None:
        ctx = fmpq_mpoly_ctx.get(tuple(spec["params"]), "lex")
        g = [ctx.from_dict({(i, j): fmpq(p, q) for i, j, p, q in e}) for e in spec["g"]]
        fam = PlaneFamily(tuple(spec["params"]), spec["arity"], spec["l"], g)
        window = tuple(fmpq(p, q) for p, q in spec["window"])
        s = RegionSearch(fam, window, Fraction(1, 2), max_steps=spec["max_steps"], max_length=spec["max_length"],
                         polytopes=spec["polytopes"], max_vertices=spec["max_vertices"])
        _SEARCHES.clear()
        _SEARCHES[key] = s
    return s


def _plain_poly(p):
    return None if p is None else ([[(int(x.p), int(x.q)) for x in v] for v in p.vertices], [list(b) for b in p.bases])


def _poly_from_plain(p):
    return None if p is None else BoxPolytope([[fmpq(a, b) for a, b in v] for v in p[0]], [tuple(b) for b in p[1]])


def _plain_verts(vs):
    return None if vs is None else [[(int(x.p), int(x.q)) for x in v] for v in vs]


def _verts_from_plain(vs):
    return None if vs is None else [[fmpq(a, b) for a, b in v] for v in vs]


def plain_items(items: list[tuple[str, Hints]]) -> list:
    return [(p, [_plain_poly(q) for q in h.near], _plain_verts(h.parent)) for p, h in items]


def outcome_from_plain(o) -> Outcome:
    path, status, steps, poly, key, tried = o
    return Outcome(path, status, steps, _poly_from_plain(poly), None if key is None else tuple(key), _verts_from_plain(tried))


def classify_boxes(spec: dict, items: list) -> list:
    """A worker's task: :meth:`RegionSearch.classify` of each ``(path, near, parent)`` (plain data in and out)."""
    s = search_from_plain(spec)
    got = s.classify_chunk([(path, Hints(tuple(_poly_from_plain(q) for q in near), _verts_from_plain(parent)))
                            for path, near, parent in items])
    return [(o.path, o.status, o.steps, _plain_poly(o.polytope), o.key, _plain_verts(o.tried)) for o in got]


def search_region(fam: PlaneFamily, window, gap: Fraction, executor=None, **kw) -> RegionSearch:
    s = RegionSearch(fam, tuple(fmpq(v) if not isinstance(v, fmpq) else v for v in window), gap, **kw)
    s.run(executor)
    return s
