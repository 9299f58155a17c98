"""Citation: CITATION.cff (CFF 1.2.0), the BibTeX entry in the README, and the package and version
named by every certificate's "How to check" (the git commit never goes into a file)."""

import json
import re
import tomllib
from pathlib import Path

from prover.certificates.dgl import build_certificate
from prover.input.spec import load_scheme
from prover.methods.dgl.smoothness import analyse_smoothness
from prover.render import render_documents
from prover.render.fourier import render_fourier_markdown
from prover.render.provenance import git_commit
from prover.workflows.fourier import FourierOptions, run_fourier

ROOT = Path(__file__).resolve().parent.parent
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
# The top-level keys of the CFF 1.2.0 schema (https://github.com/citation-file-format/citation-file-format).
CFF_KEYS = {"abstract", "authors", "cff-version", "commit", "contact", "date-released", "doi", "identifiers",
            "keywords", "license", "license-url", "message", "preferred-citation", "references", "repository",
            "repository-artifact", "repository-code", "title", "type", "url", "version"}


def cff_top_level() -> dict[str, str]:
    """``{key: the rest of its line}`` for the unindented keys of CITATION.cff."""
    out = {}
    for line in (ROOT / "CITATION.cff").read_text(encoding="utf-8").splitlines():
        if line and not line.startswith(("#", " ", "-")):
            key, _, rest = line.partition(":")
            assert key not in out, f"duplicate key {key}"
            out[key] = rest.strip()
    return out


def test_citation_cff():
    text = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert "\t" not in text
    top = cff_top_level()
    assert top["cff-version"] == "1.2.0"
    assert {"cff-version", "message", "title", "authors"} <= set(top)  # required by CFF 1.2.0
    assert set(top) <= CFF_KEYS, set(top) - CFF_KEYS
    assert top["version"] == VERSION and top["type"] == "software"
    assert "commit" not in top  # the commit changes on every commit; it is shown on the terminal only
    for ref in ("Dyn", "Kobbelt", "Conti", "Guglielmi"):
        assert f"family-names: {ref}" in text


def test_readme_bibtex():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## How to cite prover", 1)[1].split("\n## ", 1)[0]
    entry = re.search(r"```bibtex\n(@software\{.*?\n\})\n```", section, re.S)
    assert entry, "no @software BibTeX entry in 'How to cite prover'"
    fields = dict(re.findall(r"^\s*(\w+)\s*=\s*\{(.*)\},?$", entry.group(1), re.M))
    assert fields["version"] == VERSION and "subdivision-prover" in fields["note"]
    assert entry.group(1).count("{") == entry.group(1).count("}")
    assert "### The papers whose theorems it implements" in section  # the papers stay beside it


def test_how_to_check_names_the_package_not_an_unverified_version():
    # the certificate's generator field is not verified, so no document shows its version
    # (docs/certificate-format.md, "Provenance"); the package is named without one
    spec = load_scheme("four-point")
    cert = build_certificate(spec, analyse_smoothness(spec.scheme, 0, 2))
    docs = render_documents(cert)
    assert ("`prover check four-point-C0-L2.json` (the command of the Python package subdivision-prover, "
            "`pip install subdivision-prover`)") in docs["md"]
    assert "subdivision-prover" in docs["tex"]
    assert VERSION not in docs["md"] and VERSION not in docs["tex"]
    commit = git_commit()
    if commit is not None:
        assert commit not in docs["md"] + docs["tex"]


def test_fourier_markdown_names_package(tmp_path):
    run = run_fourier(FourierOptions("bspline-3", steps=2, cells=256, out=str(tmp_path)))
    cert = json.loads(Path(run.path).read_text())
    md = render_fourier_markdown(cert)
    assert "(the command of the Python package subdivision-prover, `pip install subdivision-prover`)" in md
    assert VERSION not in md
