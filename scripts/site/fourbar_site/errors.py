"""The one exception type of the site layer."""

from __future__ import annotations


class SiteError(Exception):
    """A computed block could not be produced; the message names the page and line.

    The MkDocs hook turns it into a ``PluginError`` so that every build (strict or not) stops.
    """
