"""``python -m lognav.deploy export|ros-node|ros-sim|bench ...`` (the same commands as ``lognav``)."""

import sys

from lognav.deploy.commands import main

sys.exit(main())
