"""The dispatch tables: certificate ``format`` -> walker, evidence ``kind`` -> verifier.

An unknown format or evidence kind is rejected by name.

Extension contract (a new proof method for ``prover-certificate``, e.g. ``polytope``
with its necessary condition ``spectral-product``):

1. Write one module with ``verify(claim, items, conditions)``:
   ``claim`` is the :class:`~prover.check.evidence.Claim` the walk re-derived,
   ``items`` maps each evidence kind the module owns (table ``EVIDENCE`` below) to its
   list of ``(index, item)``, ``conditions`` maps the names of the necessary conditions
   verified so far to their :class:`~prover.check.evidence.FailingSet`.
   The module decides which items the claim needs (``contractivity``: exactly one per
   applicable ``(t, L)``) and rejects a missing, extra or wrong one, naming the field.
2. A *proof method* returns :class:`~prover.check.evidence.Proved`: the open region and
   the rational points its items prove.  ``claim.region`` must equal the union of the
   regions of all proof methods, ``claim.points`` the proved points outside it.
3. A *necessary condition* returns :class:`~prover.check.evidence.FailingSet`: the
   verified set where the condition fails (``fails_on(piece)``), where it is not known
   to fail (``clear_on(piece)``), and the open region where it holds if known
   (``holds``, used by later verifiers, e.g. P(l) for ``t >= 2``).  Each refuted piece
   must lie in the failing set of the condition it names, and its ``statement`` and
   ``theorem`` must be the entry of :mod:`prover.check.conditions` (add one there);
   no condition may be known to fail on an undecided piece.
4. Add one line to ``EVIDENCE`` per new evidence kind, and one to ``NECESSARY`` or
   ``METHODS``; a verifier whose work can be large adds ``limits(claim, items)`` to
   ``LIMITS``: the cheap work limits, run on every item before anything is evaluated.  Verifiers run in table order: all necessary conditions, then all
   proof methods.
"""

from typing import Callable, NamedTuple

from prover.check import (contractivity, curve_polytope, fourier, fourier_range, isolated, jsr_family, jsr_range,
                          necessary,
                          polytope, products, properties, region, regularity, spectral, variety, walk)


class Kinds(NamedTuple):
    evidence: dict       # evidence kind -> the name of the verifier that owns it
    necessary: dict      # condition name -> verify(claim, items, conditions) -> FailingSet
    methods: dict        # proof method -> verify(claim, items, conditions) -> Proved
    limits: dict = {}    # verifier name -> limits(claim, items): the cheap work limits, run before any evaluation


class Format(NamedTuple):
    version: int
    walker: Callable     # walker(cert, version, kinds) -> lines
    kinds: object
    retired: dict = {}   # older version -> why it is no longer accepted
    older: tuple = ()    # older versions still accepted (the walker receives the version and reads it)


DGL = Kinds(
    evidence={
        "spectral": "spectral",
        "spectral-point": "spectral",
        "contractivity": "contractivity",
        "isolated": "isolated",
        "spectral-product": "spectral-product",
        "polytope": "polytope",
        "curve-polytope": "curve-polytope",
    },
    necessary={  # in the order a point is charged to the first failing condition
        "consistency": necessary.consistency,
        "sum-rules": necessary.sum_rules,
        "spectral": spectral.verify,
        "spectral-product": products.verify,
    },
    methods={
        "contractivity": contractivity.verify,
        "isolated": isolated.verify,
        "polytope": polytope.verify,
        "curve-polytope": curve_polytope.verify,
    },
    limits={
        "spectral": spectral.limits,
        "spectral-product": products.limits,
        "polytope": polytope.limits,
        "curve-polytope": curve_polytope.limits,
    },
)

FORMATS = {
    walk.FORMAT: Format(walk.VERSION, walk.check, DGL),
    fourier.FORMAT: Format(fourier.VERSION, fourier.check_fourier, None),
    fourier_range.FORMAT: Format(fourier_range.VERSION, fourier_range.check_fourier_range, None),
    regularity.FORMAT: Format(regularity.VERSION, regularity.check_regularity, None, regularity.RETIRED,
                               regularity.OLDER),
    properties.FORMAT: Format(properties.VERSION, properties.check_properties, None),
    variety.FORMAT: Format(variety.VERSION, variety.check_variety, None, variety.RETIRED),
    jsr_family.FORMAT: Format(jsr_family.VERSION, jsr_family.check_jsr, None),
    jsr_range.FORMAT: Format(jsr_range.VERSION, jsr_range.check_jsr_range, None),
    region.FORMAT: Format(region.VERSION, region.check_region, None),
}
