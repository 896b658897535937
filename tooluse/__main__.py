"""``python -m tooluse`` is the ``tooluse`` command."""

from tooluse.cli import main

raise SystemExit(main())
