"""A stand-in for the run: a test that a command's checks let an input through ends there."""


class WouldRun(Exception):
    """Raised by the stub that stands in for a run (conftest's stubbed_runs): the input was valid."""


def would_run(*args, **kwargs):
    raise WouldRun
