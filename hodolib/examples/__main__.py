"""``python -m hodolib.examples``: run a report's worked example, print JSON."""

import sys

from hodolib.examples import main

sys.exit(main())
