"""The site layer of the fourbar textbook: the only code that knows about MkDocs pages.

`fourbar` (the package) computes; this package turns its results into Markdown/HTML blocks
that MkDocs renders. The MkDocs entry point is ``scripts/site/hooks.py``.

Modules
-------
directives  the ``<!-- fourbar:KIND ARGS -->`` syntax: finding, checking and expanding it
registry    the one table of directive kinds: each kind's parser and renderer
providers   every call into ``fourbar`` (one adapter per kind of computed content)
render      HTML for equations, tables, figures, CLI help
tables      the paper's Tables I-IV as lists of (label, computed, printed) cells
values      the safe evaluator behind inline ``fourbar:value`` expressions
cache       the on-disk cache of computed blocks (keyed on the sources that produce them,
            every entry verified by its content hash)
text        the one number formatter and the escapers (HTML, Markdown)
"""
