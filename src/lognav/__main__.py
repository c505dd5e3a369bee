"""`python -m lognav ...` is the `lognav` command (for machines where the package is on PYTHONPATH only)."""

from lognav.cli import main

raise SystemExit(main())
