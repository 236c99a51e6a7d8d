"""Content built from the package for the book: figures (matplotlib SVG), the explorer's data.

Nothing here imports MkDocs; the site layer in ``scripts/`` calls these functions.
"""
