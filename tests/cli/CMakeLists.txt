# Command-line and cross-reader tests (see tests/cli/*.sh).
