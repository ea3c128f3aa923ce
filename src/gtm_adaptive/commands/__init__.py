"""One module per ``gtm-adaptive`` subcommand (see :mod:`gtm_adaptive.cli`)."""
