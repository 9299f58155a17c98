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
  at the depth limit, or at the time limit).

Boxes are visited breadth first in path order, so the result is deterministic (unless the time
limit ends it).  Floats (:class:`FloatGuide` at the box centre) only choose which L and which
conditions to try; every claim is exact.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
from flint import fmpq

from prover.check.limits import MAX_REGION_WORK
from prover.algebra.bernstein2 import bernstein_float, bernstein_grid, bernstein_integers, dense_rows
from prover.methods.plane.family import FloatGuide, PlaneFamily
from prover.methods.plane.refute import MAX_PAIR_DEGREE, TESTS, Condition, condition_polynomial, pair_degree
from prover.methods.jsr.polytope_search import estimate_jsr
from prover.methods.jsr.products import lyndon_words
from prover.methods.plane.ball_polytope import ball_polytope
from prover.methods.plane.polytope import ReuseCache, box_polytope, control_matrices, reuse_polytope

__all__ = ["Leaf", "RegionSearch", "box_of", "search_region"]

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
class _Rows:
    degrees: tuple[int, int]
    dense: object
    rows: list[list[int]]
    dense_float: object = None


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
    conditions: list[Condition] = field(default_factory=list)
    leaves: list[Leaf] = field(default_factory=list)
    stopped: str | None = None
    work: int = 0

    def __post_init__(self):
        self.guide = FloatGuide(self.fam)
        self._rows: dict[int, _Rows] = {}
        self._cond_index: dict[tuple[str, str], int] = {}
        self._cond_cache: dict[tuple[str, str], object] = {}
        self._cond_dense: dict[tuple[str, str], tuple] = {}
        self._cond_float: dict[tuple[str, str], object] = {}
        self._recent: list = []
        self._pair_words: dict[str, bool] = {}
        self.words = lyndon_words(self.max_length, "0123456789"[:self.fam.arity])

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
        if word not in self._pair_words:
            self._pair_words[word] = pair_degree(self.fam, word) <= MAX_PAIR_DEGREE
        return self._pair_words[word]

    def candidates(self, x: float, y: float, mats) -> list[tuple[str, str]]:
        """Conditions whose float value at the centre is ≤ a small margin, most negative first: at most four
        of the real tests, then at most two ``pair product >= 1`` of words no real test flags (short words:
        :data:`~prover.methods.plane.refute.MAX_PAIR_DEGREE`)."""
        out, pairs = [], []
        n = mats[0].shape[0]
        eye = np.eye(n)
        for w in self.words:
            p = mats[int(w[0])]
            for c in w[1:]:
                p = p @ mats[int(c)]
            d = np.linalg.det(p)
            vals = {"eigenvalue >= 1": np.linalg.det(eye - p), "eigenvalue <= -1": np.linalg.det(eye + p),
                    "det >= 1": 1 - d, "det <= -1": 1 + d}
            flagged = [t for t in TESTS[:4] if vals[t] <= 1e-9]
            out += [(vals[t], w, t) for t in flagged]
            if not flagged and self._pair_ok(w):  # a complex pair leaving the disc
                ev = np.linalg.eigvals(p)
                v = float(np.prod([1 - ev[i] * ev[j] for i in range(n) for j in range(i + 1, n)]).real)
                if v <= 1e-9:
                    pairs.append((v, w, "pair product >= 1"))
        out.sort(key=lambda e: (e[0], len(e[1]), e[1], TESTS.index(e[2])))
        pairs.sort(key=lambda e: (e[0], len(e[1]), e[1]))
        return [(w, t) for _, w, t in out[:4] + pairs[:2]]

    # -- the search -------------------------------------------------------------

    def classify(self, path: str) -> Leaf | None:
        box = box_of(self.window, path)
        x, y = float((box[0] + box[1]) / 2), float((box[2] + box[3]) / 2)
        mats = self.guide.at(x, y)
        for key in self.candidates(x, y, mats):
            if self.refutes(box, key):
                if key not in self._cond_index:
                    self._cond_index[key] = len(self.conditions)
                    self.conditions.append(Condition(key[0], key[1], self.condition(*key)))
                    self.work += 4 ** len(key[0]) * self.fam.size ** 3  # the checker's count of a refuted set
                    if key[1] == "pair product >= 1":  # and of its Newton identities (check/region.py pair_work)
                        n = self.fam.size
                        self.work += (n * (n - 1) // 2) ** 2 * (pair_degree(self.fam, key[0]) + 1) ** 2
                return Leaf(path, "refuted", condition=self._cond_index[key])
        norms = FloatGuide.norms(mats, self.max_steps)
        small = [L for L, nv in enumerate(norms, start=1) if nv < 1]
        for L in [L for L in small if L <= 4][:2]:  # short L-step rows first (cheap to check)
            if self.proves(box, L):
                return Leaf(path, "proved", steps=L)
        poly = self.polytope(path, box, mats)  # then a polytope (a few hundred bases) before long rows
        if poly is not None:
            return Leaf(path, "proved", polytope=poly)
        for L in [L for L in small if L > 4][:2]:
            if self.proves(box, L):
                return Leaf(path, "proved", steps=L)
        return None

    def polytope(self, path, box, mats):
        """A polytope of an earlier box (its own bases) or a new one, if the float JSR estimate is < 1."""
        if not self.polytopes or len(path) < 3:
            return None
        est = estimate_jsr(tuple(mats), 6)
        if est.rho >= 1 - 1e-6:
            return None
        controls = None
        for k, prev in enumerate(self._recent):  # a polytope that proved a box before, often a neighbour
            controls = controls or control_matrices(self.fam, box)
            poly = reuse_polytope(prev.poly, controls, prev)
            if poly is not None:
                self._recent.insert(0, self._recent.pop(k))
                return poly
        if self.fam.size < BALL_SIZE:
            poly = box_polytope(self.fam, box, mats, max_vertices=self.max_vertices)
        else:  # from the centre, with a ball inside (large matrices: six-point family)
            poly = ball_polytope(controls or control_matrices(self.fam, box), mats, est=est)
        if poly is not None:
            self._recent = [ReuseCache(poly)] + self._recent[:3]
        return poly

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

    def run(self) -> list[Leaf]:
        t0 = time.monotonic()
        total = Fraction(1)
        undecided = Fraction(1)  # as a fraction of the window
        level = [""]
        depth = 0
        leaves: list[Leaf] = []
        while level:
            nxt: list[str] = []
            for k, path in enumerate(level):
                if undecided <= self.gap:
                    leaves += [Leaf(p, "undecided") for p in level[k:] + nxt]
                    self.stopped = None
                    level, nxt = [], []
                    break
                if self.time_limit is not None and time.monotonic() - t0 > self.time_limit:
                    leaves += [Leaf(p, "undecided") for p in level[k:]] + [Leaf(p, "undecided") for p in nxt]
                    self.stopped = "time limit"
                    level, nxt = [], []
                    break
                leaf = self.classify(path)
                if leaf is not None:
                    self.work += self.leaf_work(leaf)
                    if self.work > MAX_REGION_WORK * 9 // 10:  # the checker's limit, with room for more refuted sets
                        leaves += [Leaf(p, "undecided") for p in [path] + level[k + 1:] + nxt]
                        self.stopped = "work limit"
                        level, nxt = [], []
                        break
                    leaves.append(leaf)
                    undecided -= total / 4 ** depth
                elif depth < self.max_depth:
                    nxt += [path + d for d in "0123"]
                else:
                    leaves.append(Leaf(path, "undecided"))
            else:
                if not nxt and level and undecided > self.gap and depth >= self.max_depth:
                    self.stopped = "depth limit"
            level, depth = nxt, depth + 1
        leaves.sort(key=lambda lf: lf.path)
        self.leaves = leaves
        return leaves


def search_region(fam: PlaneFamily, window, gap: Fraction, **kw) -> RegionSearch:
    s = RegionSearch(fam, tuple(fmpq(v) if not isinstance(v, fmpq) else v for v in window), gap, **kw)
    s.run()
    return s
