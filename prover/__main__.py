"""``python -m prover`` is the ``prover`` command."""

import sys

from .cli import main

sys.exit(main())
