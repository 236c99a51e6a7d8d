"""Subcommands of the ``fourbar`` CLI, one module each; every module defines ``register``."""
