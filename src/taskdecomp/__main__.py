"""``python -m taskdecomp``: the ``taskdecomp`` command line."""

import sys

from taskdecomp.cli import main

sys.exit(main())
