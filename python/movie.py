"""A movie of one impact, drawn from its record and the trajectory beside it (FILE.dump).

Each frame shows the disk's triangles (the record's trajectory_triangles over the dump's
sites) coloured by one of COLOURINGS:

    strain  area change det F - 1 of each triangle (analysis/strain.py): < 0 compressed,
            > 0 dilated; a diverging colour map, limits +-(the 99.9th percentile of
            |det F - 1| over the movie; beyond them the end colours)
    shear   (lambda_2 - lambda_1) / 2 of each triangle, from 0 to its 99.9th percentile
    speed   |v| / v (site speed over the impact velocity), the mean over a triangle's three
            sites, from 0 to its 99.9th percentile

with the wall (y = 0, hatched below), the time in R / c, and the wall force of the record's
series (Y R against R / c) in an inset, a marker at the frame's time. Lengths are drawn in R
(the model's length unit over the registry's disk_radius), so every model's movie reads the
same; the view is fixed over the whole run. Only the record is read, never a model's
internals: any model whose record carries a trajectory can be drawn.

Figures are drawn on matplotlib's Agg canvas (no pyplot, no global backend): a GIF through
PillowWriter, an MP4 through FFMpegWriter where ffmpeg is on PATH.
"""

from dataclasses import dataclass
from pathlib import Path
import time

import numpy as np

from . import models
from .output_files import staged
from .strain import triangle_strains
from .trajectory import disk_sites as trajectory_disk_sites
from .record import RecordError, load_record
from .record.side_files import read_dump, read_series

SUFFIXES = (".gif", ".mp4")
DEFAULT_FPS = 15
DEFAULT_MAX_FRAMES = 120
DEFAULT_DPI = 80  # 640 x 480 pixels: 120 frames of a model A R = 20 disk stay under ~3 MB
FIGURE_INCHES = (8.0, 6.0)  # inches of a frame
WALL_DEPTH = 0.12  # R of hatched wall drawn below y = 0
TARGET_DEPTH = 1.5  # R of a target block shown below its surface (its waves; the rest is off the view)
VIEW_MARGIN = 0.08  # R of room around the disk's sites over the whole run
VIEW_ASPECT = 1.3  # width over height of the view that fills FIGURE_INCHES beside the colour bar
MAX_DPI, MAX_FPS = 300, 60
PALETTE_SAMPLE = 12  # frames a GIF's one palette is made from
FFMPEG_MISSING = "MP4 needs ffmpeg on PATH, which was not found: write --out impact.gif, or install ffmpeg"


class MovieError(models.SceneError):
    """A movie that cannot be drawn as asked; the message says why in one line."""


@dataclass(frozen=True)
class Colouring:
    """How triangles are coloured: label (of the colour bar), cmap, diverging (symmetric
    limits about 0, else 0 .. max), and measure(frames) -> (F, K) values per triangle."""

    label: str
    cmap: str
    diverging: bool
    measure: object


@dataclass
class ImpactFrames:
    """The frames of a movie, lengths in R and velocities in c (c = 1 in every model's units).

    positions, velocities: (F, N, 2); times: (F,) in R / c; reference: (N, 2) rest sites in
    R; triangles: (K, 3); series_time (R / c) and series_force (Y R): the record's series.
    """

    record: object
    radius: float
    length_unit: str
    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    reference: np.ndarray
    triangles: np.ndarray
    series_time: np.ndarray
    series_force: np.ndarray


@dataclass(frozen=True)
class MovieSummary:
    """What render wrote: path, frames drawn, seconds it took (wall clock), bytes of the file."""

    path: Path
    frames: int
    seconds: float
    bytes: int


def area_change(frames):
    """det F - 1 of each triangle in each frame, (F, K), dimensionless."""
    return np.stack([triangle_strains(frames.reference, frames.triangles, positions)["area_change"]
                     for positions in frames.positions])


def shear_strain(frames):
    """(lambda_2 - lambda_1) / 2 of each triangle in each frame, (F, K), dimensionless."""
    return np.stack([triangle_strains(frames.reference, frames.triangles, positions)["shear"]
                     for positions in frames.positions])


def relative_speed(frames):
    """|v| / v of each site averaged over each triangle's three sites, (F, K)."""
    speeds = np.linalg.norm(frames.velocities, axis=2) / frames.record.params["impact_velocity"]
    return speeds[:, frames.triangles].mean(axis=2)


COLOURINGS = {
    "strain": Colouring("area change det F - 1 (< 0: compressed)", "RdBu_r", True, area_change),
    "shear": Colouring("shear strain (lambda_2 - lambda_1) / 2", "viridis", False, shear_strain),
    "speed": Colouring("speed |v| / v (v: impact velocity)", "magma", False, relative_speed),
}


def gif_writer(fps):
    """A PillowWriter whose frames share one palette, made from a sample of them (Pillow's
    default, a palette per frame, changes every pixel between frames and so defeats the GIF's
    frame-difference compression: one palette makes our movies 1.6 to 2.4 times smaller).
    It reads the frames PillowWriter kept (its _frames, matplotlib 3.11 as pinned)."""
    from matplotlib import animation
    from PIL import Image

    class SharedPaletteWriter(animation.PillowWriter):
        def finish(self):
            palette = shared_palette(self._frames)
            frames = [frame.quantize(palette=palette, dither=Image.Dither.NONE) for frame in self._frames]
            frames[0].save(self.outfile, save_all=True, append_images=frames[1:],
                           duration=int(1000 / self.fps), loop=0)

    return SharedPaletteWriter(fps=fps)


def shared_palette(frames, sample=PALETTE_SAMPLE):
    """A 256-colour palette image (mode P) for RGB `frames`, from `sample` of them evenly chosen."""
    from PIL import Image

    chosen = [frames[k] for k in chosen_frames(len(frames), sample)]
    width, height = chosen[0].size
    strip = Image.new("RGB", (width, height * len(chosen)))
    for k, frame in enumerate(chosen):
        strip.paste(frame, (0, k * height))
    return strip.quantize(colors=256, dither=Image.Dither.NONE)


def ffmpeg_available():
    """Whether matplotlib finds ffmpeg (on PATH) to write an MP4."""
    from matplotlib import animation

    return animation.writers.is_available("ffmpeg")


def movie_writer(out, fps):
    """The matplotlib writer for `out` by its suffix; MovieError for any other suffix, or an
    MP4 where ffmpeg is missing (asked before anything is read or drawn)."""
    from matplotlib import animation

    suffix = Path(out).suffix.lower()
    if suffix not in SUFFIXES:
        raise MovieError(f"--out must end in .gif or .mp4, got {out}")
    if suffix == ".gif":
        return gif_writer(fps)
    if not ffmpeg_available():
        raise MovieError(FFMPEG_MISSING)
    return animation.FFMpegWriter(fps=fps)


def check_options(color, fps, max_frames, dpi):
    """MovieError naming the first option out of its range."""
    if color not in COLOURINGS:
        raise MovieError(f"--color must be one of {', '.join(COLOURINGS)}, got {color!r}")
    for name, value, low, high in (("--fps", fps, 1, MAX_FPS), ("--max-frames", max_frames, 2, None),
                                   ("--dpi", dpi, 10, MAX_DPI)):
        if not (isinstance(value, int) and not isinstance(value, bool) and value >= low
                and (high is None or value <= high)):
            bound = f"an integer >= {low}" if high is None else f"an integer in [{low}, {high}]"
            raise MovieError(f"{name} must be {bound}, got {value!r}")


def chosen_frames(count, max_frames):
    """Indices of at most max_frames of `count` frames, evenly spread, first and last kept."""
    if count <= max_frames:
        return np.arange(count)
    return np.unique(np.round(np.linspace(0, count - 1, max_frames)).astype(int))


def load_frames(record_path, max_frames):
    """ImpactFrames of at most max_frames frames of the record at `record_path`; MovieError (one
    line naming the file and the field) if the record, its .npz or its dump will not do
    (diskimpact.record.side_files checks each)."""
    try:
        record = load_record(record_path)
        series = read_series(record_path, record)
        steps, table = read_dump(record_path, record, series)
    except RecordError as error:
        raise MovieError(str(error)) from None
    if len(series["trajectory_triangles"]) == 0:
        raise MovieError(f"{record_path}: the trajectory has no triangles to draw")
    spec = models.get(record.model)
    radius = spec.disk_radius(record.params)
    keep = chosen_frames(len(steps), max_frames)
    return ImpactFrames(record=record, radius=radius, length_unit=spec.length_unit,
                        times=steps[keep] * record.params["dt"] / radius,
                        positions=table[keep][:, :, 2:4] / radius, velocities=table[keep][:, :, 5:7],
                        reference=series["trajectory_reference"] / radius,
                        triangles=series["trajectory_triangles"],
                        series_time=series["time"], series_force=series["force"])


CLIP_PERCENTILE = 99.9  # the colour scale ends here: a few crushed triangles would wash out the rest


def colour_limits(values, colouring):
    """(low, high) fixed over the movie: +-top (diverging) or 0 .. top, top the 99.9th
    percentile of |value| over every triangle of every frame (the few beyond it take the end
    colour: a plastic run's crushed triangles would otherwise wash out the elastic field)."""
    top = float(np.percentile(np.abs(values), CLIP_PERCENTILE)) if values.size else 0.0
    top = top if top > 0 else 1e-6  # a disk at rest: a colour bar still needs a range
    return (-top, top) if colouring.diverging else (0.0, top)


def disk_sites(frames):
    """How many of the frames' sites are the disk's (diskimpact.trajectory.disk_sites)."""
    return trajectory_disk_sites(frames.record, frames.positions.shape[1])


def on_target(frames):
    return disk_sites(frames) < frames.positions.shape[1]


def view_limits(frames):
    """((xlo, xhi), (ylo, yhi)) in R holding every site of the disk in every frame and the wall
    below (on a target block: the disk during its contact with 1R around it, and TARGET_DEPTH of
    the block: a grazing disk glides far), widened to VIEW_ASPECT (the frame's free width:
    room for the force inset beside the disk)."""
    disk = frames.positions[:, :disk_sites(frames)]
    if on_target(frames):   # a long glide: the view holds the contact (the force above 1e-3 of its peak) and 1R
        force = np.interp(frames.times, frames.series_time, frames.series_force)
        touching = force > 1e-3 * frames.series_force.max()
        disk = disk[touching] if touching.any() else disk
        low = disk.min(axis=(0, 1)) - np.array([1.0, VIEW_MARGIN])
        high = disk.max(axis=(0, 1)) + np.array([1.0, 1.0])
    else:
        low = disk.min(axis=(0, 1)) - VIEW_MARGIN
        high = disk.max(axis=(0, 1)) + VIEW_MARGIN
    ylo, yhi = -(TARGET_DEPTH if on_target(frames) else WALL_DEPTH), float(high[1])
    centre = 0.5 * float(low[0] + high[0])
    half_width = max(0.5 * float(high[0] - low[0]), 0.5 * VIEW_ASPECT * (yhi - ylo))
    return (centre - half_width, centre + half_width), (ylo, yhi)


def title(record, radius, length_unit):
    """'model A (A 20): R = 20 d0, v = 0.1 c, T = 0 T0'."""
    spec = models.get(record.model)
    params = record.params
    angle = float(params.get("angle", 0.0))
    label = spec.curve_label(params)
    return (f"{record.model_label} ({label}):" + ("\n" if len(label) > 40 else " ") + f"R = {radius:g} {length_unit}, "
            f"v = {params['impact_velocity']:g} c" + (f" at {angle:.3g} deg" if angle else "")
            + f", T = {params['temperature']:g} T0")


def draw_scene(frames, values, colouring, limits, dpi=DEFAULT_DPI):
    """(figure, update) : the first frame drawn, and update(k) drawing frame k in place."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import PolyCollection
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    figure = Figure(figsize=FIGURE_INCHES, dpi=dpi, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    (xlo, xhi), (ylo, yhi) = view_limits(frames)
    axes.set_xlim(xlo, xhi)
    axes.set_ylim(ylo, yhi)
    axes.set_aspect("equal")
    axes.set_xlabel("x / R")
    axes.set_ylabel("y / R")
    if not on_target(frames):   # a block is drawn as its triangles
        axes.add_patch(Rectangle((xlo, ylo), xhi - xlo, -ylo, facecolor="0.92", edgecolor="0.45",
                                 hatch="///", linewidth=0))
    axes.axhline(0.0, color="k", linewidth=1.2)
    heading = title(frames.record, frames.radius, frames.length_unit)
    axes.set_title(heading, fontsize=10 if max(map(len, heading.splitlines())) <= 70 else 7.5)   # a long label still fits
    triangles = PolyCollection(frames.positions[0][frames.triangles], array=values[0], cmap=colouring.cmap,
                               clim=limits, edgecolors="face", linewidths=0.2, antialiased=False)
    axes.add_collection(triangles)
    figure.colorbar(triangles, ax=axes, label=colouring.label, shrink=0.8)
    clock = axes.text(0.02, 0.97, "", transform=axes.transAxes, va="top", fontsize=11)
    marker = _force_inset(axes, frames)

    def update(k):
        triangles.set_verts(frames.positions[k][frames.triangles])
        triangles.set_array(values[k])
        clock.set_text(f"t = {frames.times[k]:.2f} R/c")
        marker.set_data([frames.times[k]], [np.interp(frames.times[k], frames.series_time, frames.series_force)])

    update(0)
    figure.canvas.draw()
    figure.set_layout_engine("none")  # laid out once: the view is fixed, and a layout per frame doubles its cost
    return figure, update


def _force_inset(axes, frames):
    """The wall force against time in the upper right of `axes`; returns its moving marker."""
    inset = axes.inset_axes([0.70, 0.70, 0.29, 0.28])
    inset.plot(frames.series_time, frames.series_force, color="0.25", linewidth=0.8)
    (marker,) = inset.plot([], [], "o", color="tab:red", markersize=4)
    inset.set_xlabel("t / (R/c)", fontsize=7, labelpad=1)
    inset.set_ylabel("force / (Y R)", fontsize=7, labelpad=1)
    inset.tick_params(labelsize=6, pad=1)
    inset.patch.set_alpha(0.8)
    return marker


def render(record_path, out, color="strain", fps=DEFAULT_FPS, max_frames=DEFAULT_MAX_FRAMES, dpi=DEFAULT_DPI):
    """Write a movie of the record at `record_path` to `out` (.gif, or .mp4 with ffmpeg);
    returns a MovieSummary. MovieError (one line) before anything is drawn if the options,
    the suffix or the record's trajectory will not do; `out` appears only when complete
    (diskimpact.output_files.staged: a failed write, an OSError naming `out`, keeps what was there)."""
    check_options(color, fps, max_frames, dpi)
    out = Path(out)
    writer = movie_writer(out, fps)
    start = time.perf_counter()
    frames = load_frames(record_path, max_frames)
    colouring = COLOURINGS[color]
    values = colouring.measure(frames)
    figure, update = draw_scene(frames, values, colouring, colour_limits(values, colouring), dpi)
    with staged(out) as temporary, writer.saving(figure, temporary, dpi):
        for k in range(len(frames.times)):
            update(k)
            writer.grab_frame()
    return MovieSummary(path=out, frames=len(frames.times), seconds=time.perf_counter() - start,
                        bytes=out.stat().st_size)
