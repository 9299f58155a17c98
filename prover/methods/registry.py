"""The registries: proof methods and necessary conditions, in one ordered table.

A **proof method** turns a problem (scheme, smoothness ``l``, parameter range,
options) into evidence items, each proving ``Cˡ`` on an open region and/or at
isolated values.  A **necessary condition** yields the set of parameter values
where it fails (there ``Cˡ`` by DGL's route — uniform convergence of ``Dˡ S``
— is refuted), and possibly evidence items that let the checker re-derive that
set.  Each entry names:

* ``name``: the evidence kind (methods) or the ``condition`` of refuted pieces
  (conditions), as written in certificates;
* ``label``, ``statement`` (plain text, as the certificate states it),
  ``statement_latex`` (for Markdown/LaTeX), ``theorem`` (the reference);
  the templates take ``{l}`` (smoothness), ``{l1}`` (``l + 1``), in LaTeX
  ``{DlS}`` (``\\Delta D^{l} S``), and the arity's words (:func:`arity_words`:
  ``{m}``, ``{sigma}``, ``{rhos}``, ``{rho_list}``, ``{mats_A}``, ``{mats_C}``, ``{mats_T}``, ``{norms_T}``),
  which for a binary scheme give DGL88's wording;
* ``search``: the function of the search side that computes it;
* ``check``: the checker function that re-verifies it (``module:function``);
* ``section``: the renderer section (``prover/render/templates/sections/``).

The order of the table is the order of the evidence in a certificate and,
among necessary conditions, the order in which a refuted point is charged to
the first condition failing there.  Adding a method or a condition is one
search module, one checker module, one template section and one line here
(docs/design.md walks through it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from prover.methods.dgl import contract, isolated, necessary
from prover.methods.jsr import curve_polytope, decide, extremal_field, family_bracket, holder, products
from prover.methods.plane import polytope as plane_polytope
from prover.methods.plane import quadtree
from prover.methods.plane import refute as plane_refute


@dataclass(frozen=True)
class Entry:
    name: str
    role: str  # "method" or "condition"
    label: str
    statement: str
    statement_latex: str
    theorem: str
    search: Callable
    check: str
    section: str
    kinds: tuple[str, ...] = ()  # evidence kinds this entry writes (default: its name, for methods)

    def evidence_kinds(self) -> tuple[str, ...]:
        return self.kinds or ((self.name,) if self.role == "method" else ())

    def statement_for(self, l: int, arity: int = 2) -> str:
        return _fill(self.statement, l=str(l), l1=str(l + 1), **arity_words(arity, latex=False))

    def statement_latex_for(self, l: int, arity: int = 2) -> str:
        return _fill(self.statement_latex, l=str(l), l1=str(l + 1),
                     DlS="\\Delta D^{%d} S" % l if l else "\\Delta S", **arity_words(arity, latex=True))


def _listing(items: list[str], latex: bool) -> str:
    """``a and b``, ``a, b and c`` (``\\text{ and }`` in LaTeX)."""
    last = " \\text{ and } " if latex else " and "
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + last + items[-1]


def arity_words(m: int, latex: bool = False) -> dict[str, str]:
    """The words of the statements that depend on the arity m (binary: DGL88's)."""
    rho = "\\rho" if latex else "rho"
    norm = (lambda e: f"\\|T_{e}\\|_K < 1") if latex else (lambda e: f"||T_{e}||")
    sigma = "(1+z)" if m == 2 else "(" + "+".join(["1", "z"] + [f"z^{{{k}}}" if latex else f"z^{k}"
                                                               for k in range(2, m)]) + ")"
    return {
        "m": str(m),
        "sigma": sigma,
        "rhos": _listing([f"{rho}(C_{e}) < 1" for e in range(m)], latex),
        "rho_list": ", ".join(f"{rho}(C_{e})" for e in range(m)),
        "mats_A": ", ".join(f"A_{e}" for e in range(m)),
        "mats_C": ", ".join(f"C_{e}" for e in range(m)),
        "mats_T": ", ".join(f"T_{e}" for e in range(m)),
        "norms_T": _listing([norm(e) for e in range(m)], latex) if latex else ", ".join(norm(e) for e in range(m)),
    }


def _fill(template: str, **values: str) -> str:
    """Replace the placeholders ``{name}`` (and nothing else: LaTeX braces stay)."""
    for name, value in values.items():
        template = template.replace("{" + name + "}", value)
    return template


REGISTRY: tuple[Entry, ...] = (
    Entry("consistency", "condition", "consistency",
          "alpha(1) = {m}",
          "\\alpha(1) = {m}",
          "DGL88 Proposition 2.3, (2.21)",
          necessary.consistency_failing, "prover.check.necessary:consistency", "conditions"),
    Entry("sum-rules", "condition", "sum rules",
          "{sigma}^{l1} divides alpha(z), i.e. D^{l} S is consistent",
          "\\alpha(1) = {m} \\text{ and } {sigma}^{{l1}} \\mid \\alpha(z) \\text{, so that } {DlS} \\text{ exists}",
          "DGL88 (2.21), Proposition 4.1, (4.18), Remark 4.4, (4.22)",
          necessary.sum_rules_failing, "prover.check.necessary:sum_rules", "conditions"),
    Entry("contractivity", "method", "L-step contractivity",
          "the L-step operator of Δ^t D^{l} S has infinity norm < 1 (for t >= 2 also {rho_list} < 1 "
          "for Δ D^{l} S)",
          "\\|(\\Delta^t D^{{l}} S)^L\\|_\\infty < 1",
          "DGL88 Theorem 3.4, Corollary 3.4, Theorem 4.1",
          contract.contractivity_evidence, "prover.check.contractivity:verify", "contractivity"),
    Entry("spectral", "condition", "spectral condition",
          "{rhos} for the control-point matrices of ΔD^{l} S, i.e. "
          "{mats_A} have eigenvalues 1, 1/{m}, ..., 1/{m}^{l} and all others of modulus < 1/{m}^{l}",
          "{rhos} \\text{ for the control-point matrices } {mats_C} "
          "\\text{ of } {DlS}",
          "DGL88 Corollary 3.3, Remarks 3.2, 4.2, 4.4",
          necessary.spectral_failing, "prover.check.spectral:verify", "spectral",
          kinds=("spectral", "spectral-point")),
    Entry("spectral-product", "condition", "spectral radius of products",
          "rho(P) < 1 for every product P of the matrices {mats_T} of ΔD^{l} S",
          "\\rho(P) < 1 \\text{ for every product } P = T_{\\varepsilon_1} \\cdots T_{\\varepsilon_k} "
          "\\text{ of the matrices } {mats_T} \\text{ of } {DlS}",
          "the joint spectral radius is at least rho(P)^(1/k) (Rota-Strang 1960); DGL88 Theorem 3.4",
          products.products_failing, "prover.check.products:verify", "products",
          kinds=("spectral-product",)),
    Entry("isolated", "method", "isolated values",
          "at a rational value where {sigma}^{l+t} divides alpha only there, the L-step operator of "
          "Δ^t D^{l} S has infinity norm < 1",
          "\\|(\\Delta^t D^{{l}} S)^L\\|_\\infty < 1 \\text{ at the value}",
          "DGL88 Theorem 3.4, Theorem 4.1",
          isolated.isolated_evidence, "prover.check.isolated:verify", "isolated"),
    Entry("polytope", "method", "invariant polytope",
          "an invariant polytope norm with {norms_T} < 1 for the matrices of ΔD^{l} S",
          "{norms_T} \\text{ for the polytope norm } K "
          "\\text{ of the matrices of } {DlS}",
          "Guglielmi-Protasov, Found. Comput. Math. 13 (2013); JSR < 1 iff contractive (Rota-Strang); "
          "DGL88 Theorems 3.4, 4.1",
          decide.polytope_evidence, "prover.check.polytope:verify", "polytope"),
    Entry("curve-polytope", "method", "invariant polytope on the curve of the eigenvalue",
          "an invariant polytope of the matrices of ΔD^{l} S divided by mu(w), a root of F(w, mu) = 0 with mu^p an "
          "eigenvalue of a product of p of {mats_T}, on a parameter interval: JSR = mu(w) there, and mu(w) < 1",
          "\\mathrm{JSR}(w) = \\mu(w) < 1,\\ F(w, \\mu(w)) = 0 \\text{ for the matrices of } {DlS}",
          "Guglielmi-Protasov, Found. Comput. Math. 13 (2013), with the eigenvalue as a variable (JSR.md §6, §7); "
          "JSR < 1 iff contractive (Rota-Strang); DGL88 Theorems 3.4, 4.1",
          curve_polytope.curve_evidence, "prover.check.curve_polytope:verify", "curve_polytope"),
)


# The two bounds of ``prover regularity`` (``prover-regularity-certificate``; JSR.md §4, §5).  They are
# not proof methods of C^l claims (nothing of ``decide`` runs them), so they have a table of their own.
HOLDER: tuple[Entry, ...] = (
    Entry("holder-polytope", "bound", "Hölder lower end",
          "an invariant polytope norm with {norms_T} <= lambda < 1 for the matrices of ΔD^{l} S on the whole piece: "
          "the scheme is C^{l} and its Hölder regularity is at least min({l} - log_{m} lambda, {l1})",
          "\\rho_{{l}} \\le \\lambda < 1 \\Rightarrow \\text{regularity} \\ge \\min({l} - \\log_{m} \\lambda, {l1})",
          "Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992); "
          "for arity m: Dyn-Levin, Acta Numerica 11 (2002)",
          holder.band, "prover.check.regularity:check_regularity", "regularity"),
    Entry("holder-product", "bound", "Hölder upper end",
          "for an interpolatory scheme (stable integer shifts), with K the exact order of the sum rules at the "
          "value ({sigma}^K divides alpha, {sigma}^(K+1) does not): rho(P) >= mu^k for a product P of k matrices "
          "of ΔD^(K-1) S gives regularity <= K - 1 - log_{m} mu; the matrices of ΔD^j S for j < K - 1 also "
          "carry the eigenvalues 1/{m}, ..., 1/{m}^(K-1-j) of polynomial generation and give no upper end",
          "\\rho(P) \\ge \\mu^k,\\ P \\text{ a product of the matrices of } \\Delta D^{K-1} S "
          "\\Rightarrow \\text{regularity} \\le K - 1 - \\log_{m} \\mu",
          "Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); Rioul, SIAM J. Math. Anal. 23 (1992): for a stable "
          "basic limit function the Hölder regularity is K - 1 - log_m rho_(K-1), K the order of the sum rules; "
          "for arity m: Dyn-Levin, Acta Numerica 11 (2002)",
          holder.upper_end, "prover.check.regularity:check_regularity", "regularity"),
    Entry("holder-field-polytope", "bound", "exact irrational Hölder exponent",
          "at the value, an invariant polytope over Q(mu) with every T_i v_j in mu absco(V) for the matrices of "
          "ΔD^{l} S (rho_{l} <= mu), and chi of a product of the matrices of ΔD^(K-1) S vanishing at "
          "(mu {m}^(K-1-l))^k (rho_(K-1) >= mu {m}^(K-1-l)): with stable shifts the regularity is exactly "
          "{l} - log_{m} mu",
          "\\rho_{{l}} = \\mu \\in \\mathbb{R} \\text{ algebraic} \\Rightarrow \\text{regularity} = {l} - \\log_{m} \\mu",
          "Guglielmi-Protasov, Found. Comput. Math. 13 (2013); Daubechies-Lagarias, SIAM J. Math. Anal. 23 (1992); "
          "Rioul, SIAM J. Math. Anal. 23 (1992)",
          holder.algebraic_exact, "prover.check.regularity:check_regularity", "regularity"),
)


# ``prover jsr`` (``prover-jsr-certificate``): the joint spectral radius of a rational family, exact over Q(mu)
# or a bracket (prover/check/jsr_family.py).  Not proof methods of C^l claims: a table of their own.
JSR: tuple[Entry, ...] = (
    Entry("jsr-polytope", "bound", "invariant polytope over Q(mu)",
          "absco(V) spans and A_i v_j is in lambda absco(V) for every matrix and vertex: JSR <= lambda",
          "A_i \\operatorname{absco} V \\subseteq \\lambda \\operatorname{absco} V \\Rightarrow \\mathrm{JSR} \\le \\lambda",
          "Guglielmi-Protasov, Found. Comput. Math. 13 (2013)",
          extremal_field.field_polytope, "prover.check.jsr_family:check_jsr", "jsr"),
    Entry("jsr-cycle", "bound", "eigenvector of a product",
          "P(w) v = mu^|w| v for a vertex v: JSR >= mu",
          "P(w) v = \\mu^{|w|} v \\Rightarrow \\mathrm{JSR} \\ge \\mu",
          "Rota-Strang (1960)",
          extremal_field.field_polytope, "prover.check.jsr_family:check_jsr", "jsr"),
    Entry("jsr-product", "bound", "spectral radius of a product",
          "rho(P(w)) >= mu^|w| (Schur-Cohn): JSR >= mu",
          "\\rho(P) \\ge \\mu^{k} \\Rightarrow \\mathrm{JSR} \\ge \\mu",
          "Rota-Strang (1960)",
          family_bracket.family_bracket, "prover.check.jsr_family:check_jsr", "jsr"),
)


# The box domain of two free parameters (``prover-region-certificate``, issue 19): the evidence of a proved or
# refuted box of a window, found by :mod:`prover.methods.plane.quadtree` and verified by :mod:`prover.check.region`.
BOX: tuple[Entry, ...] = (
    Entry("box-step-norm", "box-method", "L-step norms on a box",
          "every row of the L-step operator of ΔD^{l} S has, from its tensor Bernstein coefficients on the closed box, "
          "signed sum < 1: the operator has infinity norm < 1 at every point of the box",
          "\\|(\\Delta D^{{l}} S)^L\\|_\\infty < 1 \\text{ on the box}",
          "DGL88 Theorem 3.4, Theorem 4.1; Bernstein bounds: Garloff (1986)",
          quadtree.RegionSearch.proves, "prover.check.region:check_region", "region"),
    Entry("box-polytope", "box-method", "invariant polytope on a box",
          "an invariant polytope norm with ||B|| < 1 for every Bernstein coefficient matrix B of {mats_T} on the box, "
          "so the JSR of the matrices of ΔD^{l} S is < 1 at every point of it",
          "\\|B_{e,k}\\|_K < 1 \\text{ for the Bernstein coefficient matrices on the box}",
          "Guglielmi-Protasov, Found. Comput. Math. 13 (2013); DGL88 Theorems 3.4, 4.1",
          plane_polytope.box_polytope, "prover.check.region:check_region", "region"),
    Entry("box-product", "box-condition", "spectral radius of a product on a box",
          "rho(P) >= 1 where f <= 0 (f = det(I - P), det(I + P), 1 - det P, 1 + det P or, for a complex pair, "
          "det(I - Lambda^2 P)) for a product P of "
          "{mats_T}; a box is refuted when every Bernstein coefficient of f on it is <= 0",
          "\\rho(P) \\ge 1 \\text{ where } f \\le 0",
          "the joint spectral radius is at least rho(P)^(1/k) (Rota-Strang 1960); DGL88 Theorem 3.4",
          plane_refute.condition_polynomial, "prover.check.region:check_region", "region"),
)


def entries(role: str | None = None) -> tuple[Entry, ...]:
    return tuple(e for e in REGISTRY if role is None or e.role == role)


def entry(name: str) -> Entry:
    """The entry named ``name`` (a condition name, a method's evidence kind or a Hölder bound)."""
    for e in REGISTRY + HOLDER + JSR + BOX:
        if e.name == name:
            return e
    raise KeyError(f"no proof method or necessary condition named {name!r}")


def evidence_order() -> tuple[str, ...]:
    """Evidence kinds in the order certificates list them."""
    return tuple(k for e in REGISTRY for k in e.evidence_kinds())
