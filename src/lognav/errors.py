"""The base class of every error lognav reports to a user as one clear message (the CLI prints it, exit 2)."""


class LognavError(Exception):
    """A problem with the user's input or run (a bad file, a missing checkpoint, a diverged run)."""
