"""``python -m prover`` is the ``prover`` command."""

import sys

from prover.cli import main

sys.exit(main())
