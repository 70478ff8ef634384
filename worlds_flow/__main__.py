import sys

from worlds_flow.cli import main

sys.exit(main())
