"""What every layer of the test-bench shares: the parameter descriptions of the docstrings and
the :class:`~mobman.core.outcome.Outcome` a command hands back."""
