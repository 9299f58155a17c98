"""The wheel holds every file of the package, data included (issue 17: the Jinja templates
under prover/render/templates/sections/ were left out, and a `pip install .` failed with
TemplateNotFound).  The installed wheel itself is run by .ci/wheel_smoke.sh."""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent


def package_files() -> set[str]:
    """Every file under prover/ that is not a compiled cache."""
    return {p.relative_to(ROOT).as_posix() for p in (ROOT / "prover").rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc"}


@pytest.mark.slow
def test_the_wheel_contains_every_package_file(tmp_path):
    # built from a clean copy (a stale build/ in the tree could fill a gap in the package data)
    src = tmp_path / "src"
    shutil.copytree(ROOT / "prover", src / "prover", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    p = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(tmp_path / "dist"),
                        str(src)], capture_output=True, text=True, timeout=600)  # timeout: a hang guard only
    assert p.returncode == 0, p.stderr[-2000:]
    (wheel,) = (tmp_path / "dist").glob("*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    on_disk = package_files()
    data = {f for f in on_disk if not f.endswith(".py")}
    # the data the package reads at run time: templates (also in sections/) and the registries
    assert {"prover/render/templates/sections/conditions.md.j2", "prover/render/templates/certificate.tex.j2",
            "prover/published/dgl88.toml"} <= data
    assert sorted(on_disk - names) == []
