"""The ``harness`` commands, one module per group; :mod:`harness.cli` dispatches to them."""

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130
