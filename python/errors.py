"""Errors a run can end with. Neither ever comes with a COR."""


class InstabilityError(RuntimeError):
    """The run went unstable: NaN, energy drift beyond its bound, a point through the wall."""


class ContactNotOverError(RuntimeError):
    """The disk was still touching the wall when the step budget ran out."""
