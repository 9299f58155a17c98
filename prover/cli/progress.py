"""A minimal progress bar on stderr: ``[#####.....] 3/10 rows  1.2 s``, or
``17 parameter pieces  1.2 s`` when the total is not known in advance.

Silent unless stderr is a terminal, and only shown once a run has taken
longer than :data:`DELAY` seconds (short runs print nothing).
"""

from __future__ import annotations

import sys
import time

DELAY = 1.0
"""Seconds before the bar first appears."""

REDRAW = 0.1
"""Seconds between redraws (steps in between only count)."""


class Progress:
    def __init__(self, total: int | None, label: str = "rows", *, enabled: bool | None = None, stream=None,
                 width: int = 24):
        self.stream = sys.stderr if stream is None else stream
        if enabled is None:
            isatty = getattr(self.stream, "isatty", None)
            enabled = bool(isatty and isatty())
        self.enabled = enabled
        self.total = None if total is None else max(int(total), 0)
        self.label = label
        self.width = width
        self.done = 0
        self.start = time.monotonic()
        self.shown = False
        self.drawn = 0.0

    def text(self) -> str:
        if self.total is None:  # nothing counted yet: the label alone ("searching")
            what = f"{self.done} {self.label}" if self.done else self.label
            return f"{what}  {time.monotonic() - self.start:.1f} s"
        frac = self.done / self.total if self.total else 1.0
        n = int(round(frac * self.width))
        return (f"[{'#' * n}{'.' * (self.width - n)}] {self.done}/{self.total} {self.label}  "
                f"{time.monotonic() - self.start:.1f} s")

    def step(self, k: int = 1) -> None:
        self.done += k
        if not self.enabled:
            return
        now = time.monotonic()
        if (not self.shown and now - self.start < DELAY) or (self.shown and now - self.drawn < REDRAW):
            return
        self.shown, self.drawn = True, now
        self.stream.write("\r" + self.text())
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and self.shown:
            self.stream.write("\r" + self.text() + "\n")
            self.stream.flush()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
