import sys

from gtm_adaptive.cli import main

sys.exit(main())
