"""The static contact law: h(F) of a disk pressed quasi-statically onto the wall, for every model
that has one (Model.press; `diskimpact press` runs it).

    diskimpact press --model L --radius 40 --loads 1e-4 1e-2 9 --out L_R40.csv

Each row is one load F/(Y R): the model's compression h/R and its own measures (Model.press),
and h against the seed's 2D Hertz law and against Gerl and Zippelius' form, with the effective
constant C of h = (F / (pi Y)) [ln(4 pi Y R / F) - C] (Hertz: 1 + ln(1 - sigma^2) = 0.882,
Gerl-Zippelius: 1 + sigma = 1.333 at sigma = 1/3).
"""

import json
import math
from pathlib import Path
import time

import numpy as np

from . import defaults
from .csv_files import write_csv
from .hertz import gerl_zippelius_compression, hertz_compression
from .record import git_commit, software_versions

COLUMNS = ("model", "radius", "lattice_angle", "wall_decay", "load", "compression", "hertz", "gerl_zippelius",
           "deviation_hertz", "deviation_gerl_zippelius", "log_constant", "contact_sites", "contact_width",
           "facet_width", "hertz_contact_width", "iterations", "residual", "wall_force_error", "seconds")
UNITS = {"load": "F/(Y R)", "compression": "h/R", "hertz": "h/R", "gerl_zippelius": "h/R",
         "deviation_hertz": "h / h_Hertz - 1", "deviation_gerl_zippelius": "h / h_GZ - 1",
         "log_constant": "C in h = F/(pi Y) [ln(4 pi Y R/F) - C]", "contact_sites": "sites",
         "contact_width": "d0", "facet_width": "d0", "hertz_contact_width": "d0 (2b of the 2D Hertz contact)",
         "residual": "kappa d0 (largest force imbalance)", "wall_force_error": "|F_wall / F - 1|"}
WHICH_DISK = ("lattice", "network_seed", "rim_gap")   # columns of a disk other than the triangular lattice
HERTZ_CONSTANT = 1.0 + math.log(1.0 - defaults.POISSON_RATIO ** 2)
GERL_ZIPPELIUS_CONSTANT = 1.0 + defaults.POISSON_RATIO


def log_constant(load, compression):
    """C of h = (F/(pi Y)) [ln(4 pi Y R/F) - C], reduced (R = Y = 1)."""
    return math.log(4.0 * math.pi / load) - math.pi * compression / load


# The loads a static law may ask for, as the config's schema bounds them (static_contact.loads):
# at F/(YR) = 1 model L reports h/R = 0.47, at 1e3 h/R = 0.87 with its wall overflowing, and
# model A's points go through the wall; the paper's law stops at 1e-2.
MAX_LOAD = 0.1
MAX_LOAD_COUNT = 100


def log_spaced(first, last, count):
    """`count` loads from `first` to `last`, log-spaced; ValueError unless 0 < first <= last <=
    MAX_LOAD and count is a whole number in 1 .. MAX_LOAD_COUNT."""
    if not all(math.isfinite(value) for value in (first, last, count)) or not 0 < first <= last:
        raise ValueError(f"loads: need 0 < first <= last, got {first:g}, {last:g}")
    if last > MAX_LOAD:
        raise ValueError(f"loads: F/(YR) = {last:g} is past the static law's range (at most {MAX_LOAD:g}: "
                         "beyond, the disk is crushed, h/R > 0.1)")
    if count != int(count) or not 1 <= count <= MAX_LOAD_COUNT:
        raise ValueError(f"loads: the count must be a whole number in 1 .. {MAX_LOAD_COUNT}, got {count:g}")
    return [float(x) for x in np.geomspace(first, last, int(count))]


def measure(model, settings, loads, progress=None):
    """One row (COLUMNS) per load F/(Y R) of `model` (a registered Model that presses) with
    `settings` (its knobs and wall_decay); progress(row) after each."""
    radius = model.disk_radius(settings)
    sigma = model.poisson_ratio(settings)   # the disk's own (a random network: 0.2886)
    rows = []
    pressed = iter(model.press(settings, loads))
    for load in loads:
        start = time.perf_counter()
        own = next(pressed)
        seconds = time.perf_counter() - start
        compression = own["compression"]
        hertz, gz = hertz_compression(load, sigma), gerl_zippelius_compression(load, sigma)
        rows.append({"model": model.name, **own, "load": load, "hertz": hertz, "gerl_zippelius": gz,
                     "deviation_hertz": compression / hertz - 1.0, "deviation_gerl_zippelius": compression / gz - 1.0,
                     "log_constant": log_constant(load, compression),
                     "hertz_contact_width": 2.0 * radius * math.sqrt(4.0 * load / math.pi), "seconds": seconds})
        if progress:
            progress(rows[-1])
    return rows


def write_law(path, model, settings, loads, rows):
    """The rows as CSV at `path` and their provenance beside it (path with .json); a disk other
    than the triangular lattice's (a random network, a circular rim) adds the columns that say so."""
    path = Path(path)
    columns = COLUMNS + tuple(name for name in WHICH_DISK if rows and name in rows[0])
    write_csv(path, rows, columns)
    meta = {"model": model.name, "radius": settings.get("radius"), "loads": loads, "columns": list(columns),
            "settings": settings, "poisson_ratio": model.poisson_ratio(settings),
            "units": UNITS, "commit": git_commit(), "versions": software_versions(), **model.press_provenance()}
    path.with_suffix(".json").write_text(json.dumps(meta, indent=1) + "\n")
