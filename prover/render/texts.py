"""Escaping for the two output languages.

* LaTeX (pdflatex, OT1 fonts, no inputenc tricks): :func:`tex_text` escapes
  the ten special characters and turns every non-ASCII character into ASCII
  LaTeX (``Δ`` -> ``$\\Delta$``, ``²`` -> ``$^{2}$``, ``é`` -> ``\\'{e}``, an
  unknown one -> ``[U+XXXX]``), so the ``.tex`` file is pure ASCII.
  :func:`tex_math` does the same for text that is already math.
* Markdown (GitHub): :func:`md_text` escapes the Markdown specials,
  :func:`md_math` rewrites math so that GitHub's Markdown pass leaves it
  alone (``<`` -> ``\\lt``, ``|`` -> ``\\vert``, no backslash before
  punctuation, which Markdown would eat).
"""

from __future__ import annotations

import re
import unicodedata

from prover.render.expr import GREEK_CHARS

__all__ = ["tex_text", "tex_math", "tex_code", "md_text", "md_math", "md_code"]

_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁱⁿ", "0123456789+-=()in"))
_SUBSCRIPTS = dict(zip("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎", "0123456789+-=()"))

# Non-ASCII characters with a math-mode meaning.
_MATH_CHARS = {
    "−": "-", "±": "\\pm", "∓": "\\mp", "×": "\\times", "·": "\\cdot", "÷": "\\div",
    "≈": "\\approx", "≤": "\\le", "≥": "\\ge", "≠": "\\ne", "∞": "\\infty", "∪": "\\cup",
    "∩": "\\cap", "∈": "\\in", "∉": "\\notin", "→": "\\to", "←": "\\leftarrow", "⇒": "\\Rightarrow",
    "⇔": "\\Leftrightarrow", "√": "\\surd", "∑": "\\sum", "∏": "\\prod", "∂": "\\partial",
    "∇": "\\nabla", "∅": "\\emptyset", "⊂": "\\subset", "⊆": "\\subseteq", "∣": "\\mid",
    "‖": "\\Vert", "∘": "\\circ", "′": "'", "ℓ": "\\ell", "∼": "\\sim", "≡": "\\equiv",
}
_MATH_CHARS.update({c: "\\" + n for c, n in GREEK_CHARS.items()})
_MATH_CHARS["ς"] = "\\varsigma"

# Non-ASCII characters with a text-mode ASCII spelling.
_TEXT_CHARS = {
    "–": "--", "—": "---", "‘": "`", "’": "'", "‚": ",", "“": "``", "”": "''", "„": ",,",
    "…": "\\ldots{}", "\u00a0": "~", "\u2009": "\\,", "\u202f": "\\,", "•": "$\\bullet$",
    "°": "$^{\\circ}$", "§": "\\S{}", "¶": "\\P{}", "©": "\\copyright{}", "ß": "\\ss{}",
    "æ": "\\ae{}", "Æ": "\\AE{}", "œ": "\\oe{}", "Œ": "\\OE{}", "ø": "\\o{}", "Ø": "\\O{}",
    "å": "\\aa{}", "Å": "\\AA{}", "ł": "\\l{}", "Ł": "\\L{}", "ı": "\\i{}", "¡": "!`", "¿": "?`",
    "«": "$\\ll$", "»": "$\\gg$",
}

_ACCENTS = {"\u0301": "'", "\u0300": "`", "\u0302": "^", "\u0308": '"', "\u0303": "~", "\u0304": "=",
            "\u0307": ".", "\u0327": "c", "\u030c": "v", "\u0306": "u", "\u030b": "H", "\u0328": "k"}

_TEX_SPECIAL = {
    "\\": "\\textbackslash{}", "{": "\\{", "}": "\\}", "#": "\\#", "$": "\\$", "%": "\\%",
    "&": "\\&", "_": "\\_", "^": "\\textasciicircum{}", "~": "\\textasciitilde{}",
    "<": "\\textless{}", ">": "\\textgreater{}", "|": "\\textbar{}", '"': "''",
}


def _unknown(ch: str) -> str:
    return f"[U+{ord(ch):04X}]"


def _accented(ch: str) -> str | None:
    """``é`` -> ``\\'{e}`` when the character is an ASCII letter with one accent."""
    d = unicodedata.normalize("NFD", ch)
    if len(d) == 2 and d[0].isascii() and d[0].isalpha() and d[1] in _ACCENTS:
        cmd = _ACCENTS[d[1]]
        base = "\\i" if d[0] == "i" and cmd not in ("c", "k") else d[0]
        return f"\\{cmd}{{{base}}}"
    return None


def tex_text(s) -> str:
    """Any string as LaTeX text mode, pure ASCII."""
    out: list[str] = []
    math: list[str] = []  # a pending run of math-mode pieces

    def flush():
        if math:
            body = math[0]
            for piece in math[1:]:
                # keep a control word apart from a following letter: \Delta w, not \Deltaw
                body += (" " if re.search(r"\\[A-Za-z]+$", body) and piece[:1].isalpha() else "") + piece
            out.append("$" + body + "$")
            math.clear()

    for ch in str(s):
        if ch in _SUPERSCRIPTS:
            # a run of superscripts becomes one ^{...}
            if math and math[-1].startswith("^{") and math[-1].endswith("}"):
                math[-1] = math[-1][:-1] + _SUPERSCRIPTS[ch] + "}"
            else:
                math.append("^{" + _SUPERSCRIPTS[ch] + "}")
            continue
        if ch in _SUBSCRIPTS:
            if math and math[-1].startswith("_{") and math[-1].endswith("}"):
                math[-1] = math[-1][:-1] + _SUBSCRIPTS[ch] + "}"
            else:
                math.append("_{" + _SUBSCRIPTS[ch] + "}")
            continue
        if ch in _MATH_CHARS:
            math.append(_MATH_CHARS[ch])
            continue
        flush()
        if ch in _TEX_SPECIAL:
            out.append(_TEX_SPECIAL[ch])
        elif ch in "\n\r\t":
            out.append(" ")
        elif ch.isascii():
            out.append(ch if ch.isprintable() else " ")
        elif ch in _TEXT_CHARS:
            out.append(_TEXT_CHARS[ch])
        else:
            acc = _accented(ch)
            out.append(acc if acc is not None else _unknown(ch))
    flush()
    return "".join(out)


def tex_code(s) -> str:
    """A file name or source string in typewriter type, with break points after ``/`` and ``_``
    (a long path must not run into the margin)."""
    return "\\texttt{" + tex_text(s).replace("/", "/\\allowbreak{}").replace("\\_", "\\_\\allowbreak{}") + "}"


def tex_math(s) -> str:
    """Math text (e.g. a certificate's ``latex`` field) made pure ASCII for pdflatex."""
    out = []
    for ch in str(s):
        if ch.isascii():
            out.append(" " if ch in "\n\r\t" else ch)
        elif ch in _MATH_CHARS:
            cmd = _MATH_CHARS[ch]
            out.append(cmd + (" " if cmd[-1:].isalpha() else ""))
        elif ch in _SUPERSCRIPTS:
            out.append("^{" + _SUPERSCRIPTS[ch] + "}")
        elif ch in _SUBSCRIPTS:
            out.append("_{" + _SUBSCRIPTS[ch] + "}")
        else:
            out.append("\\text{" + tex_text(ch) + "}")
    return "".join(out)


# -- Markdown --------------------------------------------------------------

_MD_ESCAPE = re.compile(r"([\\`*_\[\]#|$~!])")


def md_text(s) -> str:
    """Plain text for a Markdown paragraph, heading or table cell."""
    s = " ".join(str(s).split())
    s = _MD_ESCAPE.sub(r"\\\1", s)
    s = s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    # a leading list/heading marker would change the block type
    s = re.sub(r"^([-+=])", r"\\\1", s)
    s = re.sub(r"^(\d+)([.)])", r"\1\\\2", s)
    return s


def md_code(s) -> str:
    """Inline code; the fence is longer than any backtick run inside."""
    s = " ".join(str(s).split())
    longest = max((len(m) for m in re.findall(r"`+", s)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if s.startswith("`") or s.endswith("`") else ""
    return f"{fence}{pad}{s}{pad}{fence}"


_MD_MATH_FIX = [
    (re.compile(r"\\\{"), r"\\lbrace "),
    (re.compile(r"\\\}"), r"\\rbrace "),
    (re.compile(r"\\\|"), r"\\Vert "),
    (re.compile(r"\\\\"), " "),
    (re.compile(r"\\[,:;>]"), r"\\ "),
    (re.compile(r"\\!"), ""),
    (re.compile(r"\\([#$%&_])"), r"\\text{\1}"),
    (re.compile(r"\|"), r"\\vert "),
    (re.compile(r"<"), r"\\lt "),
    (re.compile(r">"), r"\\gt "),
    (re.compile(r"\*"), r"\\ast "),
    (re.compile(r"&"), r"\\text{and}"),
]


def md_math(s) -> str:
    """Math for GitHub's ``$...$``: nothing that Markdown would reinterpret."""
    s = " ".join(str(s).split())
    for pat, rep in _MD_MATH_FIX:
        s = pat.sub(rep, s)
    s = re.sub(r" +", " ", s).strip()
    return s
