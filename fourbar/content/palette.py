"""The colours of every drawing: book figures, student sheets, explorer (one figure style).

Plain data, no imports, so that the assignments can draw sheets without loading matplotlib.
Each text colour is at least 4.5:1 against the figures' white panel, also through the dark
palette's inverting filter (tests/test_svg_readability.py measures it).
"""

INK = "#2f3338"
"""Text and outlines."""
MUTED = "#8d929a"
"""Muted ink for grids and construction lines only (never text)."""
BLUE = "#2b6cb0"
"""Series colours, deep enough for text: >= 4.79:1 on the panel and >= 5.18:1 inverted."""
ORANGE = "#b35a12"
GREEN = "#2e7d42"
RED = "#c0334a"
PURPLE = "#7b4fb5"
TEAL = "#177a7a"
GOLD = "#8a6d10"
