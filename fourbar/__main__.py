"""``python -m fourbar`` runs the command line."""

import sys

from fourbar.cli import main

sys.exit(main())
