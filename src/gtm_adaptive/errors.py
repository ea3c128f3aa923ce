"""Errors a user can cause and read: the CLI prints them as one message, never a traceback."""


class UserError(Exception):
    """Bad input from the user: a scenario key, a value, a file, a condition.

    The message must name what was wrong and what is allowed.
    """

    exit_code = 2


class TrimError(UserError):
    """The aircraft cannot be trimmed at the requested flight condition."""


class ScenarioError(UserError):
    """A scenario file or override that does not validate."""
