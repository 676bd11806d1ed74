"""``python -m hodolib.examples``: recompute the reports' worked examples, print JSON."""

import sys

from hodolib.examples.cli import main

sys.exit(main())
