"""Errors every front end shares."""


class UsageError(Exception):
    """Bad arguments or unreadable input: the CLI exits with code 2."""
