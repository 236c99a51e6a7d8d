"""Issue 22: site-layer survivors of the mutation sample, helper siteA.

Kills, in ``scripts/site/fourbar_site``:

* ``downloads.x_blocks__mutmut_13`` (the page title taken for a section),
* ``downloads.x_lecture_script__mutmut_16`` (the page's path not passed to the example parser),
* ``downloads.x_build_wheel__mutmut_3`` (an output directory whose parent does not exist yet),
* ``downloads.x_build_wheel__mutmut_80`` (``python -M pip``: a real build of a tiny package),
* ``pack.x__plain__mutmut_22`` (tags left in a summary's visible text).

The equivalent survivors of the same list are explained in ``/work/wt/notes-siteA.toml``.
Every test calls the functions directly (no site build); the one real wheel build uses a
three-file package so that it stays fast.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import subprocess
import zipfile
from datetime import UTC, datetime
from pathlib import Path

import pytest
from site_fixtures import pack

# importing site_fixtures put the site layer on the path
downloads = importlib.import_module("fourbar_site.downloads")

#: A package built by a minimal in-tree PEP 517 backend (``backend-path``), so that a real pip
#: build takes about a second (setuptools' would take two): the wheel holds ``__init__.py``,
#: the metadata, and ``EPOCH``, the ``SOURCE_DATE_EPOCH`` the build saw.
TINY_PYPROJECT = """\
[build-system]
requires = []
build-backend = "_backend"
backend-path = ["fourbar"]
"""
TINY_BACKEND = """\
import os
import zipfile
from pathlib import Path

INFO = "fourbar-9.8.7.dist-info"


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    files = {
        "fourbar/__init__.py": Path(__file__).with_name("__init__.py").read_bytes(),
        "fourbar/EPOCH": os.environ.get("SOURCE_DATE_EPOCH", "unset").encode(),
        INFO + "/METADATA": b"Metadata-Version: 2.1\\nName: fourbar\\nVersion: 9.8.7\\n",
        INFO + "/WHEEL": b"Wheel-Version: 1.0\\nRoot-Is-Purelib: true\\nTag: py3-none-any\\n",
    }
    name = "fourbar-9.8.7-py3-none-any.whl"
    with zipfile.ZipFile(Path(wheel_directory) / name, "w") as zf:
        for arc, data in files.items():
            zf.writestr(arc, data)
        zf.writestr(INFO + "/RECORD", "".join(a + ",,\\n" for a in [*files, INFO + "/RECORD"]))
    return name
"""


def _tiny_root(root: Path) -> Path:
    """A source tree with exactly ``downloads.WHEEL_SOURCES``: a one-module package."""
    (root / "fourbar").mkdir(parents=True)
    (root / "fourbar" / "__init__.py").write_text("ANSWER = 42\n", encoding="utf-8")
    (root / "fourbar" / "_backend.py").write_text(TINY_BACKEND, encoding="utf-8")
    (root / "README.md").write_text("tiny\n", encoding="utf-8")
    (root / "pyproject.toml").write_text(TINY_PYPROJECT, encoding="utf-8")
    return root


# --- downloads.blocks / lecture_script / lecture_notebook ------------------------------------


def test_examples_under_the_page_title_belong_to_no_section():
    """The level-1 heading is the lecture's title (the notebook's first cell already shows it
    as ``# TITLE``); a block before the first ``##`` heading sits in no section, so the
    script's cell marker is a bare ``# %%`` and the notebook has no ``## TITLE`` cell."""
    md = ("# Velocity\n\nIntro.\n\n```pycon\n>>> 1 + 1\n2\n```\n\n"
          "## Ratios\n\n```pycon\n>>> 2 * 3\n6\n```\n")
    assert [b.section for b in downloads.blocks(md, "lectures/03-v.md")] == ["", "Ratios"]
    script = downloads.lecture_script(md, "lectures/03-v.md").split("\n")
    assert [ln for ln in script if ln.startswith("# %%")] == ["# %%", "# %% Ratios"]
    nb = json.loads(downloads.lecture_notebook(md, "lectures/03-v.md"))
    headings = ["".join(c["source"]).split("\n")[0] for c in nb["cells"]
                if c["cell_type"] == "markdown"]
    assert headings == ["# Velocity", "## Ratios"]


def test_a_malformed_example_is_reported_with_its_page():
    """doctest's parser names the document it was given in its error ("line 1 of the
    docstring for NAME lacks blank after >>>"): the script of a page must name that page,
    not the placeholder ``<lecture>``, so the writer can find the broken example."""
    md = "# T\n\n## S\n\n```pycon\n>>>1 + 1\n2\n```\n"
    with pytest.raises(ValueError, match=r"docstring for lectures/01-a\.md lacks blank after"):
        downloads.lecture_script(md, "lectures/01-a.md")


# --- downloads.build_wheel -------------------------------------------------------------------


def test_build_wheel_creates_a_nested_output_directory(tmp_path, monkeypatch):
    """``out_dir`` is made with its parents (``downloads/`` inside a site directory that may
    not exist yet). pip is replaced by a stand-in that writes a known wheel into ``-w``; the
    ``.sha256`` line is checked against hashlib on those bytes (the sha256sum format)."""
    payload = b"not really a zip, but bytes with a known digest"

    def fake_pip(cmd, **kw):
        dist = Path(cmd[cmd.index("-w") + 1])
        dist.mkdir(parents=True, exist_ok=True)
        (dist / "fourbar-9.8.7-py3-none-any.whl").write_bytes(payload)
        return subprocess.CompletedProcess(cmd, 0, "", "")

    monkeypatch.setattr(downloads.subprocess, "run", fake_pip)
    out = tmp_path / "site" / "downloads"
    wheel = downloads.build_wheel(_tiny_root(tmp_path / "root"), out)
    assert wheel == out / "fourbar-9.8.7-py3-none-any.whl"
    assert wheel.read_bytes() == payload
    digest = hashlib.sha256(payload).hexdigest()
    assert (out / f"{wheel.name}.sha256").read_text(encoding="ascii") == (
        f"{digest}  fourbar-9.8.7-py3-none-any.whl\n")


def test_build_wheel_really_builds_a_tiny_package(tmp_path, monkeypatch):
    """A real pip build (no index, no isolation) of a one-module package: the wheel is a zip
    whose module has the source's bytes, the build saw the default ``SOURCE_DATE_EPOCH``
    (1 Jan 1980 00:00 UTC, the earliest zip timestamp), and the ``.sha256`` line is the
    digest of the file written."""
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    out = tmp_path / "out"
    wheel = downloads.build_wheel(_tiny_root(tmp_path / "root"), out)
    assert wheel.name == "fourbar-9.8.7-py3-none-any.whl" and wheel.parent == out
    epoch = datetime(1980, 1, 1, tzinfo=UTC).timestamp()
    with zipfile.ZipFile(wheel) as zf:
        assert zf.read("fourbar/__init__.py") == b"ANSWER = 42\n"
        assert zf.read("fourbar/EPOCH") == str(int(epoch)).encode()
    digest = hashlib.sha256(wheel.read_bytes()).hexdigest()
    assert (out / f"{wheel.name}.sha256").read_text(encoding="ascii") == (
        f"{digest}  {wheel.name}\n")


# --- pack._plain -----------------------------------------------------------------------------


def test_plain_text_drops_tags_and_headerlinks_and_unescapes():
    """The visible text of a fragment: tags removed, a headerlink's pilcrow removed with its
    element, entities decoded, whitespace collapsed (what a reader sees)."""
    frag = ('<span class="x">Worked</span>\n  <em>solution</em> <code>a&amp;b</code>'
            '<a class="headerlink" href="#s">&para;</a>')
    assert pack._plain(frag) == "Worked solution a&b"


def test_a_summary_with_markup_still_moves_its_answer_to_the_appendix():
    """A folded block whose summary reads "Worked solution" (here with inline markup) is an
    answer: it leaves the body for the appendix and the body keeps a plain-text link."""
    body = ('<h3 id="e1">Exercise 1</h3><details class="success"><summary>'
            '<span class="x">Worked</span> solution</summary><p>42</p></details>')
    out, answers = pack.extract_answers(body, "03")
    assert [(a.id, a.exercise, a.html) for a in answers] == [
        ("answers-1", "Exercise 1", "<p>42</p>")]
    assert "<details" not in out
    assert ('<p class="fb-answer-ref" id="03--answer-1-ref">Worked solution: '
            '<a href="#answers-1">Answers, 1</a></p>') in out
