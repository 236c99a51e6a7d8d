"""Session fixtures for the site and browser tests: the site is built once per test run.

Under pytest-xdist every worker has its own session, so the first worker to arrive builds the
site into the run's shared temporary directory under a file lock and the others reuse it.
The build is the README's: ``mkdocs build --strict`` from the repository root, with a fixed
``SOURCE_DATE_EPOCH``, the computed-block cache bypassed (a cold build) and nothing else.
"""

from __future__ import annotations

import fcntl
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCE_DATE_EPOCH = "1700000000"
sys.path.insert(0, str(ROOT / "scripts"))
# The site layer is found in scripts/site unless it is importable already: the mutation run
# (scripts/mutation.py) puts its mutated copy first on the path, and it must stay first.
if importlib.util.find_spec("fourbar_site") is None:
    sys.path.insert(0, str(ROOT / "scripts" / "site"))

# The site layer and the checker live in scripts/ (not a package): re-exported for the tests.
from check_site import check_site  # noqa: E402
from fourbar_site import (  # noqa: E402
    cache,
    directives,
    pack,
    providers,
    registry,
    render,
    text,
    values,
)
from fourbar_site.errors import SiteError  # noqa: E402
from fourbar_site.tables import Cell, Table, directed_distance  # noqa: E402

__all__ = ["Cell", "SiteError", "Table", "cache", "check_site", "directed_distance",
           "directives", "pack", "providers", "registry", "render", "text", "values"]


@dataclass(frozen=True)
class BuiltSite:
    path: Path
    log: str


def build_site(dest: Path, root: Path = ROOT, **env: str) -> subprocess.CompletedProcess[str]:
    """Run the strict build of the book at ``root`` into ``dest`` (extra environment
    variables in ``env``)."""
    full_env = {**os.environ, "SOURCE_DATE_EPOCH": SOURCE_DATE_EPOCH,
                "NO_MKDOCS_2_WARNING": "1", **env}
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(dest)],
        cwd=root, env=full_env, capture_output=True, text=True, timeout=600, check=False,
    )


#: What a build reads: the configuration, the pages, the site layer and the package.
BOOK_SOURCES = ("mkdocs.yml", "docs", "lectures", "scripts/site", "fourbar",
                "pyproject.toml", "README.md")


def snapshot_book(dest: Path) -> Path:
    """A private copy of everything the build reads, so that builds compared with each other
    see the same sources even while the checkout is being edited (and share no directory or
    cache with any other build of the run). Returns ``dest``."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".cache")
    for name in BOOK_SOURCES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        else:
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    return dest


@contextmanager
def _locked(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def shared_build(tmp_path_factory: pytest.TempPathFactory, name: str, **env: str) -> BuiltSite:
    """Build once per test run (across xdist workers) and return the site, or fail."""
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    dest, record = shared / name, shared / f"{name}.json"
    with _locked(shared / f"{name}.lock"):
        if not record.exists():
            proc = build_site(dest, **env)
            record.write_text(json.dumps({"rc": proc.returncode, "log": proc.stderr + proc.stdout}))
        data = json.loads(record.read_text())
    if data["rc"] != 0:
        pytest.fail(f"mkdocs build --strict failed:\n{data['log'][-4000:]}")
    return BuiltSite(dest, data["log"])


def cold_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    """The site, built cold (cache bypassed) once per test run.

    Test modules wrap it in their own session fixture ``built_site`` (a fixture imported from
    another module would shadow-redefine the name, which linters reject)."""
    return shared_build(tmp_path_factory, "site-cold", FOURBAR_SITE_CACHE="0")


def lecture_pages(site: Path) -> list[Path]:
    """The built HTML page of every lecture source file."""
    pages = []
    for md in sorted((ROOT / "lectures").rglob("*.md")):
        rel = md.relative_to(ROOT / "lectures").with_suffix("")
        sub = rel.parent if rel.name == "index" else rel
        html = site / "lectures" / sub / "index.html"
        pages.append(html)
    return pages
