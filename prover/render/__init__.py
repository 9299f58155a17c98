"""Renderers of certificates (placeholder until the jinja2 templates land)."""

import json


def render_markdown(cert: dict) -> str:
    return "```json\n" + json.dumps(cert["claim"], indent=1, sort_keys=True) + "\n```\n"


def render_latex(cert: dict) -> str:
    return "\\documentclass{article}\\begin{document}certificate\\end{document}\n"
