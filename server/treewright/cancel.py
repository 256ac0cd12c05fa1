class Cancelled(Exception):
    """Raised when a long operation sees its cancel event set."""
