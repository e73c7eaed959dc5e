"""What a run's trajectory shows, frame by frame: the local strain of every triangle, the
kinetic energy by ring, and the contact's width (an MDAnalysis AnalysisBase: prepare, one
call per frame, conclude; the table lands in `results`).

The dump is read by MDAnalysis' LAMMPS dump reader, the same for every model (its layout:
diskimpact.trajectory); the rest configuration, triangles and masses of its sites come from
the record's .npz (on a target block the disk's, its first n_points sites: the block's are in the
dump for the movie). MDAnalysis keeps positions in single precision, so strains are good to
about 1e-6 of a site's distance from the box origin (a few 1e-6 for the lattice).

One row per frame (units in COLUMN_UNITS):
    frame, step, time            the frame's time in R/c
    wall_force_share             the wall's push on the disk over its largest in the run
    contact_sites, contact_width sites pushed by more than CONTACT_FORCE_FRACTION of the
                                 largest push any site feels in the run, and their x extent (R)
    min_strain, max_strain       smallest and largest principal strain of any triangle
    max_shear, min_area_change, max_area_change, inverted_triangles
    max_edge_strain              largest |l / l0 - 1| of a triangle edge (the lattice: a bond)
    kinetic_internal             kinetic energy in the centre-of-mass frame, of M v^2 / 2
    kinetic_ring_0 ...           the same, of the sites whose rest distance from the centre is
                                 in [k, k + 1) R / RINGS (ring 0 the core, the last the rim)
"""

from dataclasses import dataclass
from pathlib import Path
import warnings

from MDAnalysis.analysis.base import AnalysisBase
import numpy as np

from diskimpact import models
from diskimpact.contact import CONTACT_FORCE_FRACTION
from diskimpact.record.side_files import read_dump, read_series, side_path
from diskimpact.trajectory import RERUN, WALL_FORCE_COLUMN, disk_sites

from .base import UnreadableRecord, read_record
from diskimpact.strain import edge_strains, triangle_edges, triangle_strains

RINGS = 10
STRAIN_COLUMNS = ("min_strain", "max_strain", "max_shear", "min_area_change", "max_area_change",
                  "inverted_triangles", "max_edge_strain")
COLUMN_UNITS = {"frame": "1", "step": "time steps", "time": "R / c", "wall_force_share": "of its largest",
                "contact_sites": "sites", "contact_width": "R", **{name: "1" for name in STRAIN_COLUMNS},
                "inverted_triangles": "triangles", "kinetic_internal": "M v^2 / 2",
                **{f"kinetic_ring_{k}": "M v^2 / 2" for k in range(RINGS)}}
COLUMNS = tuple(COLUMN_UNITS)


@dataclass
class RunTrajectory:
    """A record with its trajectory: the record, the dump's path and the .npz arrays of its sites
    (reference (N, 2), triangles (K, 3), masses (N,)), and the disk radius in the model's unit."""

    record: object
    dump: Path
    reference: np.ndarray
    triangles: np.ndarray
    masses: np.ndarray
    radius: float
    dumped: int          # sites in the dump: more than the disk's on a target block (its sites follow the disk's)

    def universe(self):
        """The dump as an MDAnalysis Universe (positions sorted by id, time in the model's unit)."""
        import MDAnalysis

        with warnings.catch_warnings():  # it guesses masses and elements it cannot know
            warnings.simplefilter("ignore")
            return MDAnalysis.Universe(str(self.dump), topology_format="LAMMPSDUMP", format="LAMMPSDUMP",
                                       additional_columns=[WALL_FORCE_COLUMN], dt=self.record.params["dt"])


def open_trajectory(record_path):
    """RunTrajectory of the record at `record_path`, its .npz and dump checked first
    (diskimpact.record.side_files: the dump's frames and sites those the run wrote); a
    RecordError in one line naming the file and the field if the record is bad, has no
    trajectory, or a file beside it is bad."""
    record_path = Path(record_path)
    record = read_record(record_path)
    arrays = read_series(record_path, record)
    read_dump(record_path, record, arrays)
    radius = models.get(record.model).disk_radius(record.params)
    reference, triangles, masses = (arrays[f"trajectory_{k}"] for k in ("reference", "triangles", "masses"))
    dumped, disk = len(reference), disk_sites(record, len(reference))   # the table is the disk's alone
    if disk < dumped:
        reference, masses = reference[:disk], masses[:disk]
        triangles = triangles[np.all(triangles < disk, axis=1)]
    return RunTrajectory(record, side_path(record_path, record, "trajectory", RERUN), reference, triangles, masses,
                         radius, dumped)


class TrajectoryStrain(AnalysisBase):
    """The per-frame table of a RunTrajectory: `run()` fills results["rows"] (one dict per frame,
    COLUMNS) and results["summary"] (the run's extremes)."""

    def __init__(self, trajectory, rings=RINGS, contact_fraction=CONTACT_FORCE_FRACTION, **kwargs):
        self.universe = trajectory.universe()
        super().__init__(self.universe.trajectory, **kwargs)
        if self.universe.atoms.n_atoms != trajectory.dumped:
            raise UnreadableRecord(f"{trajectory.dump}: {self.universe.atoms.n_atoms} sites, its record's .npz "
                                   f"has {trajectory.dumped}")
        self.trajectory, self.rings, self.contact_fraction = trajectory, rings, contact_fraction

    def _prepare(self):
        run, owner = self.trajectory, self
        self.record = run.record
        self.edges = triangle_edges(run.triangles)
        centre = np.average(run.reference, axis=0, weights=run.masses)
        distance = np.linalg.norm(run.reference - centre, axis=1) / run.radius
        self.ring = np.minimum((distance * owner.rings).astype(int), owner.rings - 1)
        self.impact_energy = 0.5 * float(run.masses.sum()) * self.record.params["impact_velocity"] ** 2
        self.rows, self.pushes, self.x = [], [], []

    def _single_frame(self):
        run, ts = self.trajectory, self._ts
        disk = len(run.reference)
        positions = self.universe.atoms.positions[:disk, :2].astype(float)
        velocities = self.universe.atoms.velocities[:disk, :2].astype(float)
        strains = triangle_strains(run.reference, run.triangles, positions)
        relative = velocities - np.average(velocities, axis=0, weights=run.masses)
        kinetic = 0.5 * run.masses * np.sum(relative ** 2, axis=1) / self.impact_energy
        rings = np.bincount(self.ring, weights=kinetic, minlength=self.rings)
        self.pushes.append(np.asarray(ts.data[WALL_FORCE_COLUMN], dtype=float)[:disk])
        self.x.append(positions[:, 0])
        self.rows.append({
            "frame": ts.frame, "step": int(ts.data["step"]),
            "time": float(ts.data["step"]) * self.record.params["dt"] / run.radius,
            "min_strain": float(strains["min_strain"].min()), "max_strain": float(strains["max_strain"].max()),
            "max_shear": float(strains["shear"].max()),
            "min_area_change": float(strains["area_change"].min()),
            "max_area_change": float(strains["area_change"].max()),
            "inverted_triangles": int(strains["inverted"].sum()),
            "max_edge_strain": float(edge_strains(run.reference, self.edges, positions).max()),
            "kinetic_internal": float(kinetic.sum()),
            **{f"kinetic_ring_{k}": float(value) for k, value in enumerate(rings)},
        })
        self._min_strain_site(strains)

    def _min_strain_site(self, strains):
        """Where and when the largest compression happened so far (the triangle's rest centroid)."""
        k = int(np.argmin(strains["min_strain"]))
        if not hasattr(self, "compression") or strains["min_strain"][k] < self.compression["min_strain"]:
            run = self.trajectory
            centroid = run.reference[run.triangles[k]].mean(axis=0) - np.average(run.reference, axis=0,
                                                                                  weights=run.masses)
            self.compression = {"min_strain": float(strains["min_strain"][k]), "frame": self._ts.frame,
                                "rest_position": (centroid / run.radius).tolist()}

    def _conclude(self):
        run = self.trajectory
        pushes, x = np.array(self.pushes), np.array(self.x)
        totals = pushes.sum(axis=1)
        level = self.contact_fraction * pushes.max()
        for row, push, xs, total in zip(self.rows, pushes, x, totals):
            touching = push > level if level > 0 else np.zeros(len(push), bool)
            row["wall_force_share"] = float(total / totals.max()) if totals.max() > 0 else 0.0
            row["contact_sites"] = int(touching.sum())
            row["contact_width"] = float(np.ptp(xs[touching]) / run.radius) if touching.any() else 0.0
        self.results["rows"] = [{name: row[name] for name in COLUMNS} for row in self.rows]
        self.results["summary"] = _summary(self.record, self.results["rows"], self.compression)


def _summary(record, rows, compression):
    """The run's extremes and what the record itself says about its bonds."""
    column = lambda name: np.array([row[name] for row in rows])  # noqa: E731
    strongest = int(np.argmax(column("wall_force_share")))
    results = record.results
    return {
        "model": record.model, "params": record.params, "frames": len(rows),
        "every": rows[1]["step"] - rows[0]["step"] if len(rows) > 1 else None,
        "largest_compression": compression | {"time": rows[compression["frame"]]["time"]},
        "largest_tension": float(column("max_strain").max()),
        "largest_shear": float(column("max_shear").max()),
        "smallest_area_change": float(column("min_area_change").min()),
        "largest_edge_strain": float(column("max_edge_strain").max()),
        "final_edge_strain": float(rows[-1]["max_edge_strain"]),
        "record_max_bond_strain": results.get("max_bond_strain"),
        "record_inverted_triangles": results.get("inverted_triangles"),
        "largest_inverted_triangles": int(column("inverted_triangles").max()),
        "widest_contact": float(column("contact_width").max()),
        "at_largest_force": {name: rows[strongest][name] for name in
                             ("time", "contact_sites", "contact_width", "min_strain", "kinetic_internal")},
        "units": COLUMN_UNITS,
    }


def trajectory_table(record_path, rings=RINGS):
    """(rows, summary) of the record at `record_path` (see the module docstring)."""
    results = TrajectoryStrain(open_trajectory(record_path), rings).run().results
    return results["rows"], results["summary"]
