"""Resource limits: one table that the prover and the checker both read.

The checker refuses a certificate beyond any of these limits before doing any
work (the message names the limit, e.g. ``above the limit MAX_STEPS = 20``),
and the prover refuses input or options that would produce such a certificate,
so the prover never writes a certificate its own checker rejects.  This module
is data only: it imports nothing.
"""

# Reading a certificate file.
MAX_CERTIFICATE_BYTES = 256 * 2**20   # bytes read from one file (more: rejected unread)
MAX_JSON_DEPTH = 64                   # nesting of JSON arrays and objects (certificates use <= 10)
MAX_RATIONAL_LENGTH = 4000            # characters of one rational or decimal string in a certificate

# Scheme coefficients (the grammar of prover.input and of the checker's parser).
MAX_EXPRESSION_LENGTH = 1000   # characters of one coefficient expression
MAX_EXPONENT = 64              # largest literal exponent in x^k
MAX_DEGREE = 64                # degree of a coefficient in the parameter
MAX_BITS = 10_000              # bits of one integer literal or intermediate coefficient
MAX_DECIMAL_EXPONENT = 1000    # |e| in a decimal literal such as 1e-5 (and in certificate decimals)
MAX_NESTING = 250              # nesting depth of an expression (parentheses, operators)
MAX_RULE_LENGTH = 64           # entries of one rule list even/odd (dd-64 has 64): DGL's matrices are M x M, M <= 130
MAX_COEFFICIENTS = 256         # entries of any other coefficient list (implicit, lambda_N, a polynomial, ...)
MAX_PARAMS = 8                 # declared parameters of a scheme
MAX_ARITY = 10                 # m of an m-ary scheme (its m rules; words of products are digit strings)

# Claims.
MAX_SMOOTHNESS = 64            # l of C^l (DGL) and K of C^K (K98 ranges)

# Limit and derivative stencils at a vertex (prover-properties-certificate).
MAX_EXPANSION_DIGITS = 256     # digits (prefix + period) of the vertex's parameter t in base m: the period
                               # product multiplies that many control matrices (t = 1/p with ord_p(2) huge
                               # would loop ord_p(2) times)

# Real algebraic numbers {minpoly, isolating} in certificates.
MAX_MINPOLY_DEGREE = 512       # degree of a minimal polynomial
MAX_MINPOLY_BITS = 20_000      # bits of one coefficient of a minimal polynomial
MAX_DISCRIMINANT_BITS = 160    # a quadratic's closed form needs its discriminant factored

# DGL L-step operators, spectral conditions and rational covers.
MAX_STEPS = 20                 # L: 2^L rows (L = 20: about 4 GB for the prover, 2^20 residues listed)
MAX_RESIDUES = 2**MAX_STEPS    # m^L rows of an m-ary L-step operator (ternary: L <= 12, quaternary: L <= 10)
MAX_MATRIX_WORK = 2 * 10**9    # determinants in 64-bit words: evaluations x (order^3 + evaluations) x words
                               # of a value (its bits from the entries' degrees and coefficient sizes), for the
                               # characteristic polynomials (n d + 1 evaluations), the critical ones (2 n^2 d + 1,
                               # order 2n) and the pair determinants of products; about 3 ns a word (6 s)
MAX_POLYTOPE_WORK = 10**7       # invariant polytopes (polytope, holder-polytope items; summed over a certificate):
                               # (N^2 + 16) x (vertices + pairs + bases) x (degree + 1), plus len(word) x N^3 x
                               # (degree + 1) for a holder-product; about 3 us a unit (30 s)
MAX_COVER_DEPTH = 8            # 2^depth pieces per cover interval (the search uses at most 8)
MAX_COVER_INTERVALS = 64       # intervals of one cover
MAX_COVER_PIECES_PER_ROW = 16  # per item: sum over covered rows of (cover intervals x 2^depth) <= this x 2^L
MAX_COVER_PIECES = 2**25       # the same sum over the whole certificate

# Kobbelt (K98) criteria.
MAX_FOURIER_STEPS = 200        # r of Theorem 7 / criterion (18)
MAX_FOURIER_CELLS = 2**16      # cells of a covering of [0, 1] (the search refines up to this)
MAX_FOURIER_WORK = MAX_FOURIER_CELLS * (MAX_FOURIER_STEPS + 64)  # cells x (steps + 64): the recursions
                               # and enclosures of a Fourier certificate (about 30 s)
MAX_RANGE_WORK = 2**28         # the same summed over the proved pieces of a range certificate (a few minutes)
MAX_RANGE_STEPS = 64           # r on a parameter interval
MAX_RANGE_PIECES = 2**16       # pieces of a parameter interval

# Numerical estimates and pictures (never in a certificate; only the prover reads these).
MAX_NUMERIC_STEPS = 30         # L of a float L-step cascade (sweep --numeric, bracket --steps)
MAX_GRID_POINTS = 10_001       # --points of a float parameter grid
MAX_PRODUCT_LENGTH = 16        # --length: 2^ℓ products of control-point matrices per grid point
MAX_PRODUCT_WORDS = 2**MAX_PRODUCT_LENGTH  # m^ℓ words of length ℓ over the m matrices of an m-ary scheme
MAX_REFINE_LEVELS = 16         # --levels of refine: n·2^K points per polygon

# Joint spectral radius of a rational family (prover-jsr-certificate).
MAX_JSR_SIZE = 32              # N of the matrices
MAX_JSR_VERTICES = 1000        # vertices of one polytope
MAX_JSR_WORD = 256             # letters of a word (the product, the cycle)
MAX_JSR_WORK = 2 * 10**7       # (pairs + vertices) x N^2 x (field degree + 1)^2 x (1 + longest coefficient / 64)
                               # + letters of the words x N^3 x matrices (honest: Sage's case 1e5, dd-10 2e6)

# Two-parameter regions (prover-region-certificate): quadtree leaves of a window.
MAX_REGION_BOXES = 2**17       # leaves listed (proved + refuted + undecided)
MAX_REGION_DEPTH = 24          # length of a leaf's path (box side = window side / 2^depth)
MAX_REGION_STEPS = 10          # L of a proved box (m^L rows of the L-step operator)
MAX_REGION_WORD = 12           # length of a product word of a refuted set
MAX_REGION_MATRIX = 16         # order of the matrices whose products are expanded (Laplace determinants)
MAX_REGION_WORK = 4 * 10**8    # sum over boxes of (Bernstein coefficients computed): for a proved box the
                               # L-step entries x (L dx + 1)(L dy + 1) (a polytope box: bases x (2 N^2 + 16) + distinct
                               # bases x N^3), for a refuted one (deg_x f + 1)(deg_y f + 1), for a complex-pair set
                               # pairs^2 (degree + 1)^2; about 1.5 us a unit for rows, 0.15 us for polytope boxes
                               # (six-point-family C1: 1390 polytope boxes of 8 x 8 checked in 30 CPU s); raised
                               # from 4e7 for that family; the search stops ("work limit") before its boxes would exceed it
