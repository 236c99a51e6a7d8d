"""Human labels for the verification report's items, and plain-text math for its evidence.

``label("eq30.thd3_thd2")`` is ``"Eq. (30): thetadot3/thetadot2"``, never an internal key;
`plain` turns sympy's string syntax (``a1**2*a3``) into plain math (``a1^2 a3``).
"""

from __future__ import annotations

import re

_ROMAN = {"1": "I", "2": "II", "3": "III", "4": "IV"}
_TABLE_CELLS = {
    "theta2": "theta2", "theta3": "theta3", "theta4": "theta4",
    "condition1": "condition 1 (coupler parallel to x0, Eq. 34)",
    "condition2": "condition 2 (coupler parallel to x0, Eq. 38)",
}


def _dist(name: str) -> str:
    m = re.fullmatch(r"d_(P\d\d)(P\d\d)", name)
    return f"d({m[1]}, {m[2]})" if m else name


def _table_cell(table: str, cell: str) -> str:
    if cell in _TABLE_CELLS:
        return _TABLE_CELLS[cell]
    if cell.startswith("d_"):
        return "directed distance " + _dist(cell)
    m = re.fullmatch(r"(theta1crit|P13_|ratio_|thetadot4_|thetaddot4_)(\d)", cell)
    if m:
        what = {"theta1crit": "critical theta1", "P13_": "P13",
                "ratio_": "thetadot4/thetadot1", "thetadot4_": "thetadot4",
                "thetaddot4_": "thetaddot4"}[m[1]]
        return f"row {m[2]}, {what}"
    return cell


def label(item_id: str, titles: dict[str, str] | None = None) -> str:
    """A reader's heading for a report item: ``"Eq. (18): ..."``, ``"Table III, row 1, P13"``.

    Parameters
    ----------
    item_id : str
        The item's id (``"eq18"``, ``"eq29.2"``, ``"eq30.thd3_thd2"``, ``"table1.d_P13P12"``).
    titles : dict, optional
        {equation id: title} from [`fourbar.symbolic.equations`][fourbar.symbolic.equations], used
        for whole equations.
    """
    titles = titles or {}
    if item_id == "coef":
        return "Eq. (5): " + titles.get("coef", "Coefficients A..D2")
    m = re.fullmatch(r"eq(\d+)(?:\.(.+))?", item_id)
    if m:
        head = f"Eq. ({m[1]})"
        sub = m[2]
        if item_id in titles:
            return f"{head}{', line ' + sub if sub and sub.isdigit() else ''}: {titles[item_id]}"
        if sub is None:
            return head
        r = re.fullmatch(r"thd(\d)_thd(\d)", sub)
        if r:
            return f"{head}: thetadot{r[1]}/thetadot{r[2]}"
        if sub.isdigit():
            return f"{head}, line {sub}: an Aronhold-Kennedy ratio"
        return f"{head}: {sub}"
    m = re.fullmatch(r"table(\d)\.(.+)", item_id)
    if m:
        return f"Table {_ROMAN[m[1]]}, {_table_cell(m[1], m[2])}"
    return item_id


def plain(text: str) -> str:
    """Plain-text math: ``**`` becomes ``^`` and ``*`` a space (sympy string syntax removed)."""
    text = text.replace("**", "^")
    return re.sub(r"\s*\*\s*", " ", text)


__all__ = ["label", "plain"]
