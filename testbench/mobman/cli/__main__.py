"""``python -m mobman.cli``: the ``mobman`` command."""

import sys

from mobman.cli.main import main

sys.exit(main())
