import sys

from taskdecomp.cli import main

sys.exit(main())
