"""The README's Python structure example prints what the README shows.

The example is the ```python block that starts with the line `MARKER`; the fenced block
right after it holds its output, compared line by line (trailing blanks ignored)."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

MARKER = "# Structure files (python/tests/test_readme.py runs this block)"


def _blocks(text: str):
    """The fenced blocks of a markdown text: (info string, body)."""
    return [(m.group(1).strip(), m.group(2)) for m in re.finditer(r"^```([^\n]*)\n(.*?)^```\s*$", text, re.M | re.S)]


def test_readme_structure_example_prints_what_it_shows():
    pytest.importorskip("scipy.sparse")  # the example shows matrices()
    blocks = _blocks((REPO / "README.md").read_text())
    found = [i for i, (info, body) in enumerate(blocks) if info == "python" and body.startswith(MARKER)]
    assert len(found) == 1, "the README has one structure example"
    code, expected = blocks[found[0]][1], blocks[found[0] + 1][1]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    got = [line.rstrip() for line in out.getvalue().splitlines()]
    want = [line.rstrip() for line in expected.splitlines()]
    assert got == want
