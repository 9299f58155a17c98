"""Two free parameters: proofs on rational boxes and exact refuted sets in the plane (issue 19).

``family``: the Daubechies–Lagarias matrices and the L-step rows of ``ΔD^l S`` over Q[p1, p2];
``refute``: the exact semi-algebraic sets where a product has ρ(P) ≥ 1;
``quadtree``: the adaptive cover of a window by proved, refuted and undecided boxes.
"""
