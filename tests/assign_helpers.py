"""Helpers shared by the assignment tests: fixed strong seeds and running the CLI."""

from __future__ import annotations

import hashlib

from fourbar.assign.safety import SEED_PREFIX


def strong(label: str) -> str:
    """A fixed seed of the generated format (256 bits, derived from ``label`` so tests are
    reproducible): what ``--new-secret`` would write, without its randomness."""
    return SEED_PREFIX + hashlib.sha256(label.encode("utf-8")).hexdigest()
