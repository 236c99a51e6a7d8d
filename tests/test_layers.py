"""The layers' import rule (issue 10): the book's content layer reaches the kinematics only
through the kernel API, the package ``fourbar.kinematics`` (its ``__init__`` names each
concept's one home), never a submodule of it; the assignments go through
``fourbar/assign/kernel.py`` (checked in ``test_assign_safety``)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _imports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.append(node.module)
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names]
    return out


def test_content_uses_the_kernel_api_not_kinematics_submodules() -> None:
    files = sorted((ROOT / "fourbar" / "content").rglob("*.py"))
    assert len(files) > 10
    bad = [f"{p.relative_to(ROOT)}: {m}" for p in files for m in _imports(p)
           if m.startswith("fourbar.kinematics.")]
    assert bad == []


def test_the_rule_sees_a_submodule_import(tmp_path: Path) -> None:
    probe = tmp_path / "probe.py"
    probe.write_text("from fourbar.kinematics.state import FLAG_DOC\n", encoding="utf-8")
    assert _imports(probe) == ["fourbar.kinematics.state"]
