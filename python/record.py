"""The impact record: one JSON object per impact, the same schema for both models."""

from dataclasses import asdict, dataclass, field
import json
import math
from pathlib import Path
import platform
import subprocess

from .units import RECORD_UNITS

SCHEMA = "diskimpact.impact/1"
REQUIRED_KEYS = ("model", "params", "cor", "contact_time", "max_compression",
                 "energy_drift", "steps", "wall_seconds", "versions")


@dataclass
class ImpactRecord:
    """What one impact measured; units in `units` (see diskimpact.units)."""

    model: str
    params: dict
    cor: float
    contact_time: float
    contact_time_lattice: float | None
    max_compression: float
    max_force: float
    energy_drift: float
    energy_drift_max: float
    steps: int
    wall_seconds: float
    versions: dict
    commit: str | None
    outputs: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)
    units: dict = field(default_factory=lambda: dict(RECORD_UNITS))
    schema: str = SCHEMA

    def to_dict(self):
        return asdict(self)

    def to_json(self):
        return json.dumps(self.to_dict(), indent=2, sort_keys=True, allow_nan=False)

    def write(self, path):
        Path(path).write_text(self.to_json() + "\n")


def load_record(path):
    """Read a record written by `ImpactRecord.write`."""
    data = json.loads(Path(path).read_text())
    missing = [key for key in REQUIRED_KEYS if key not in data]
    if missing:
        raise ValueError(f"{path}: not an impact record, missing {', '.join(missing)}")
    return ImpactRecord(**data)


def require_finite(**values):
    """Raise InstabilityError if any named value is NaN or infinite."""
    from .errors import InstabilityError

    bad = [name for name, value in values.items() if value is None or not math.isfinite(value)]
    if bad:
        raise InstabilityError(f"non-finite result ({', '.join(bad)}): the run went unstable")


def software_versions(extra=None):
    """Versions of what produced a record."""
    import numpy
    import scipy

    from . import __version__

    versions = {"diskimpact": __version__, "python": platform.python_version(),
                "numpy": numpy.__version__, "scipy": scipy.__version__}
    versions.update(extra or {})
    return versions


def git_commit():
    """The commit of the source tree, with '-dirty' if it has uncommitted changes; None outside git."""
    root = Path(__file__).resolve().parents[1]
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return head + ("-dirty" if dirty else "")
