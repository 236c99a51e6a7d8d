"""The IO equations' coefficients as data (issue 10): labels as printed in the paper, values
from the factors A1..D2 of Eq. (5) computed here by hand."""

from __future__ import annotations

import pytest

from fourbar import Linkage
from fourbar.algebraic import IO_EQUATIONS, IO_TERMS, Factors, LinkPair, Zero, io_coefficients

# Eqs. (5)-(10) of Hayes et al. (2021) as printed: (P, Q, R, S, T)
PRINTED = {
    (1, 4): (5, ("A", "B", "C", "-8a1a3", "D")),
    (1, 2): (6, ("A1B1", "A2B2", "C1D2", "+8a2a4", "C2D1")),
    (1, 3): (7, ("A2B1", "A1B2", "C1D1", "0", "C2D2")),
    (2, 3): (8, ("B1C1", "A1D2", "A2D1", "-8a1a3", "B2C2")),
    (2, 4): (9, ("A1C1", "B1D2", "A2C2", "0", "B2D1")),
    (3, 4): (10, ("A2C1", "B1D1", "A1C2", "-8a2a4", "B2D2")),
}


def test_labels_are_the_printed_ones():
    assert IO_EQUATIONS == PRINTED


def test_terms_are_typed_data():
    for _, terms in IO_TERMS.values():
        assert all(isinstance(t, (Factors, LinkPair, Zero)) for t in terms)
    assert IO_TERMS[(1, 4)][1][3] == LinkPair(-1, 1, 3)


@pytest.mark.parametrize("a", [(5, 6, 8, 2), (7, 13, 8, 16), (2.5, 3.25, 4.0, 1.5)])
def test_values_from_the_factors(a):
    a1, a2, a3, a4 = a
    f = {"A1": a1 - a2 - a3 + a4, "A2": a1 + a2 - a3 + a4, "B1": a1 - a2 + a3 + a4,
         "B2": a1 + a2 + a3 + a4, "C1": a1 - a2 + a3 - a4, "C2": a1 + a2 + a3 - a4,
         "D1": a1 + a2 - a3 - a4, "D2": a1 - a2 - a3 - a4}
    for p in "ABCD":
        f[p] = f[p + "1"] * f[p + "2"]
    links = {"a1": a1, "a2": a2, "a3": a3, "a4": a4}
    lk = Linkage(*a)
    for pair, (_, names) in PRINTED.items():
        want = []
        for n in names:
            if n == "0":
                want.append(0.0)
            elif n[0] in "+-":
                want.append((1 if n[0] == "+" else -1) * 8 * links[n[2:4]] * links[n[4:6]])
            elif n in f:
                want.append(f[n])
            else:
                want.append(f[n[:2]] * f[n[2:]])
        assert io_coefficients(lk, *pair) == pytest.approx(want, rel=1e-14)
