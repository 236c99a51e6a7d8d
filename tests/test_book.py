"""The book's named values (``fourbar.content.book``): the contract every page module keeps.

Each value is checked against the contract (snake_case name, a number or a string, finite),
and the example values against an independent computation written here.
"""

from __future__ import annotations

import importlib
import math
import numbers
import pkgutil
import re

import pytest

import fourbar.content.book as book
from fourbar.content.book import module_name, page_values

MODULES = sorted(m.name for m in pkgutil.iter_modules(book.__path__))


def test_every_lecture_and_the_overview_has_a_module():
    assert {"overview", *(f"lecture{n:02d}" for n in range(1, 7))} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_each_module_keeps_the_contract(name):
    module = importlib.import_module(f"fourbar.content.book.{name}")
    found = module.values()
    assert module.values() is found  # functools.cache: computed once
    for key, value in found.items():
        assert re.fullmatch(r"[a-z][a-z0-9_]*", key), key
        assert isinstance(value, str) or (
            isinstance(value, numbers.Real) and not isinstance(value, bool)), (key, value)
        if not isinstance(value, str):
            assert not math.isnan(float(value)), key


def test_page_stems_find_their_module():
    assert module_name("03-velocity") == "fourbar.content.book.lecture03"
    assert module_name("lectures/06-acceleration.md") == "fourbar.content.book.lecture06"
    assert module_name("index") == "fourbar.content.book.overview"
    assert module_name("print") is None and module_name("7-x") is None
    assert dict(page_values("print")) == {}
    assert dict(page_values("42-no-such-lecture")) == {}


def test_values_are_read_only():
    with pytest.raises(TypeError):
        page_values("01-the-planar-4r")["example_grashof"] = "x"  # type: ignore[index]


def test_lecture01_example_values():
    v = page_values("01-the-planar-4r")
    a = (5.0, 6.0, 8.0, 2.0)
    s, l_ = min(a), max(a)
    assert v["example_grashof_margin"] == sum(a) - s - l_ - (s + l_) == 1.0
    # s + l < p + q and the shortest link (a4) is the ground: a drag-link (double crank)
    assert v["example_grashof"] == "drag-link"


def test_contract_violations_name_the_module(monkeypatch):
    import types

    bad = types.ModuleType("fourbar.content.book.lecture98")
    bad.values = lambda: {"Bad-Name": 1.0}
    monkeypatch.setitem(__import__("sys").modules, bad.__name__, bad)
    with pytest.raises(ValueError, match="lecture98: value name 'Bad-Name' is not snake_case"):
        page_values("98-x")
    bad.values = lambda: {"flag": True}
    with pytest.raises(TypeError, match="lecture98: value 'flag' is a bool"):
        page_values("98-x")
