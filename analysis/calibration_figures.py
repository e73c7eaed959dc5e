"""Figures 8 (cost against COR error: the Pareto front) and 9 (the stability map) from the
calibration table (diskimpact.calibration), and the calibration outputs together (write_outputs):
the figures and analysis.calibration_tables' stability.csv, speedup.csv and paired.csv.

Costs are wall seconds per impact; errors are absolute COR errors. Figure 8's T > 0 panel is a
point's budget instead: the mean of n samples at a step, its total error (the step's bias bound
plus 1.96 standard errors) against its cost, n x wall seconds per impact.
"""

from collections import defaultdict
import math
from pathlib import Path
import textwrap

from matplotlib import colors, ticker

from diskimpact import defaults, models, paths
from diskimpact.calibration import read_table
from diskimpact.csv_files import write_csv

from .calibration_tables import (CONFIDENCE, ERROR_FLOOR, LEVELS, PAIRED_COLUMNS, SPEEDUP_COLUMNS,
                                 STABILITY_COLUMNS, THERMAL_TOLERANCE, budget_points, has_finished, has_stopped,
                                 is_paper_row, least_rms_at_cost, level_text, paired_rows, rms_error,
                                 speedup_rows, stability_rows, step_options, thermal_choice, total_error)
from .figures import STYLE, plt, save

REPRESENTATIVE_VELOCITIES = (0.01, 0.1, 0.3)   # figure 8's T = 0 panels, where present
# Its T > 0 panel: the calibrated (T, v) nearest this, where model A's bias is resolved (31 +- 15 dt^2)
THERMAL_PANEL = (0.03, 0.002)
SAMPLE_COUNTS = (1, 2, 5, 10, 20, 50, 100)      # the samples a point of that panel may average
PAPER, FRONT = "paper settings (model defaults)", "Pareto front"
BOUNDARY, DEFAULT_DT = "largest finishing dt", "the model's default dt (paper)"
OUTPUTS = paths.CALIBRATION_OUTPUTS


def write_outputs(table, outdir):
    """Read the calibration CSV `table`; write OUTPUTS into `outdir`."""
    rows = read_table(table)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    write_csv(outdir / "stability.csv", stability_rows(rows), list(STABILITY_COLUMNS))
    write_csv(outdir / "speedup.csv", speedup_rows(rows), list(SPEEDUP_COLUMNS))
    write_csv(outdir / "paired.csv", paired_rows(rows, table), list(PAIRED_COLUMNS))
    figure_pareto(rows, outdir / "fig8_pareto.png", table)
    figure_stability(rows, outdir / "fig9_stability.png")


# ---- figure 8 --------------------------------------------------------------------------------

def pareto_front(points):
    """The points (cost, error) no other point beats in both (cost <= and error <=, one of them
    strictly): the lower-left envelope, sorted by cost (so errors fall)."""
    front = []
    for cost, error in sorted(set(points)):
        if not front or error < front[-1][1]:
            front.append((cost, error))
    return front


def pareto_panels(rows):
    """[(0, velocity)] of figure 8's T = 0 panels: the representative velocities present (all
    T = 0 velocities if none is)."""
    cold = sorted({r["impact_velocity"] for r in rows if r["temperature"] == 0})
    chosen = [v for v in cold if any(math.isclose(v, x) for x in REPRESENTATIVE_VELOCITIES)] or cold
    return [(0.0, v) for v in chosen]


def thermal_panel(rows):
    """(T, v) of figure 8's T > 0 panel: of the time-step ladders' T > 0 rows the temperature
    nearest THERMAL_PANEL's, at it the velocity nearest its (on a log scale); None without any."""
    warm = [r for r in rows if r["temperature"] > 0 and r["knob"] == "dt"]
    if not warm:
        return None
    wanted_t, wanted_v = THERMAL_PANEL
    temperature = min({r["temperature"] for r in warm}, key=lambda t: abs(math.log(t / wanted_t)))
    velocities = {r["impact_velocity"] for r in warm if r["temperature"] == temperature}
    return temperature, min(velocities, key=lambda v: abs(math.log(v / wanted_v)))


def _curve_styles(rows):
    """{(base, ladder): (colour, marker)}: a marker per base, a colour per curve."""
    keys = sorted({(r["base"], r["ladder"]) for r in rows})
    bases = sorted({base for base, _ in keys})
    markers = dict(zip(bases, "osD^v<>"))
    colours = plt.get_cmap("tab10" if len(keys) <= 10 else "tab20").colors
    return {key: (colours[i % len(colours)], markers.get(key[0], "o")) for i, key in enumerate(keys)}


def figure_pareto(rows, png_path, table=None):
    """Figure 8: COR error against wall seconds per impact, log-log, one panel per pareto_panels
    entry, a curve per (base, ladder), the paper settings circled and the Pareto front drawn;
    then, with T > 0 rows, the thermal_panel (the step --tolerance chooses marked when `table`,
    the calibration table's path, is given)."""
    panels = pareto_panels(rows)
    warm = thermal_panel(rows)
    styles = _curve_styles(rows)
    count = max(len(panels) + (warm is not None), 1)
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, count, figsize=(4.3 * count + 3.0 * (warm is not None), 4.6), squeeze=False,
                                 layout="constrained",
                                 width_ratios=[1] * len(panels) + [1.7] * (warm is not None) or None)
        cold = list(axes[0][:len(panels)])
        for ax in cold[1:]:
            ax.sharex(cold[0])
            ax.sharey(cold[0])
        any_zero = False
        for ax, (_, velocity) in zip(cold, panels):
            any_zero |= _pareto_panel(ax, rows, velocity, styles)
        for ax in cold:
            for level in LEVELS:
                ax.axhline(level, color="0.35", lw=0.8, ls=":")
                ax.annotate(level_text(level), (1, level), xycoords=("axes fraction", "data"), xytext=(-2, 2),
                            textcoords="offset points", ha="right", va="bottom", fontsize=7, color="0.35")
            ax.set_xscale("log")
            ax.set_yscale("log")
            _plain_log_ticks(ax.xaxis, [r["wall_seconds"] for r in rows])
            ax.set_xlabel("wall seconds per impact")
            if ax is not cold[0]:
                ax.tick_params(labelleft=False)
        if cold:
            cold[0].set_ylabel("COR error $|e - e_{ref}|$")
        if warm is not None:
            _thermal_budget_panel(axes[0][-1], rows, *warm, styles, table)
        if not panels and warm is None:
            axes[0][0].text(0.5, 0.5, "no calibration rows", transform=axes[0][0].transAxes, ha="center")
        handles, labels = _unique_legend(cold, last=(PAPER, FRONT))
        if handles:
            fig.legend(handles, labels, loc="outside lower center", ncol=min(4, len(handles)), fontsize=8)
        caption = ("Figure 8: cost against COR error of every calibrated setting at T = 0, a curve per ladder; "
                   "each ladder's error is against that ladder's reference (a ladder run at a fixed dt is "
                   "compared at that dt). Dashed: the Pareto front over the time-step ladders of a panel (the "
                   "ladders --tolerance chooses from, each against the converged reference); dotted: the 1e-3 "
                   "and 1e-5 levels. Stopped runs are not shown.")
        if any_zero:
            caption += f" Errors of 0 (bit-identical to the reference) are drawn at {ERROR_FLOOR:g}."
        if warm is not None:
            caption += (f" Right, T > 0: a point that is the mean of n = {', '.join(map(str, SAMPLE_COUNTS))} "
                        "samples at each finished step of a base's time-step ladders (and the thermal reference "
                        "step), its total error (the step's bias bound, tolerance.bias_bound without the safety "
                        f"factor, plus {CONFIDENCE:g} sigma/sqrt(n), sigma the calibrated spread of one COR) "
                        "against its cost, n x wall seconds per impact; a Pareto front per base. Square: the step "
                        f"--tolerance {THERMAL_TOLERANCE} chooses for a mean of "
                        f"{defaults.SAMPLES_PER_STATE} samples; star: the least rms error sqrt(bias^2 + "
                        "sigma^2/n) at the square's cost (at each step the most samples it buys).")
        fig.suptitle(textwrap.fill(caption, width=int(16 * fig.get_figwidth())), fontsize=8)
        save(fig, png_path)


def _pareto_panel(ax, rows, velocity, styles):
    """Draw one T = 0 panel; return whether an error was floored."""
    here = [r for r in rows if r["temperature"] == 0 and r["impact_velocity"] == velocity
            and has_finished(r) and r["cor_error"] is not None and r["wall_seconds"] is not None]
    curves = defaultdict(list)
    for row in here:
        curves[(row["base"], row["ladder"])].append(row)
    for key, curve in sorted(curves.items()):
        curve.sort(key=lambda r: r["value"] if models.is_number(r["value"]) else 0)
        colour, marker = styles[key]
        cost = [r["wall_seconds"] for r in curve]
        error = [max(r["cor_error"], ERROR_FLOOR) for r in curve]
        ax.plot(cost, error, "-", color=colour, lw=1, marker=marker, ms=4, label=f"{key[0]}: {key[1]}")
    paper = [(r["wall_seconds"], max(r["cor_error"], ERROR_FLOOR)) for r in here if is_paper_row(r)]
    if paper:
        ax.plot(*zip(*paper), "o", ms=11, mfc="none", mec="k", mew=1.3, label=PAPER)
    # the front over the tunable (time-step) ladders: their reference is the converged one, while
    # a ladder at a fixed step (table points, quadrature, modes) leaves that step's error out
    front = pareto_front([(r["wall_seconds"], max(r["cor_error"], ERROR_FLOOR)) for r in here if r["tunable"]])
    if front:
        cost, error = zip(*front)
        ax.step(cost, error, where="post", color="k", ls="--", lw=1, label=FRONT)
    ax.set_title(f"$v = {velocity:g}\\,c$, $T = 0$", fontsize=9)
    if not here:
        ax.text(0.5, 0.5, "no finished rows", transform=ax.transAxes, ha="center", va="center")
    return any(r["cor_error"] < ERROR_FLOOR for r in here)


def _thermal_budget_panel(ax, rows, temperature, velocity, styles, table):
    """Draw figure 8's T > 0 panel: per base, every (step, n) of SAMPLE_COUNTS as (cost in
    core-seconds, total error), its Pareto front, the step --tolerance chooses (table given) and the
    least rms error at that choice's cost; its legend to its right."""
    bases = sorted({r["base"] for r in rows if (r["temperature"], r["impact_velocity"]) == (temperature, velocity)
                    and r["knob"] == "dt"})
    drawn = []
    for base in bases:
        options, spread = step_options(rows, base, temperature, velocity)
        if options and spread:
            drawn.append(base)
            _thermal_base(ax, rows, (base, temperature, velocity), options, spread, styles, table)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("core-seconds per point ($n$ x wall seconds per impact)")
    ax.set_ylabel(f"a point's COR error: bias + {CONFIDENCE:g}$\\,\\sigma/\\sqrt{{n}}$", fontsize=9)
    ax.set_title(f"$v = {velocity:g}\\,c$, $T/T_0$ = {temperature:g}: the mean of $n$ samples", fontsize=9)
    _plain_log_ticks(ax.yaxis, [y for line in ax.get_lines() for y in line.get_ydata()])
    if not drawn:
        ax.text(0.5, 0.5, "no bias bound (fewer than two finished steps with a standard error)",
                transform=ax.transAxes, ha="center", va="center", fontsize=8)
        return
    marks = [plt.Line2D([], [], ls="none", marker="o", ms=3, color="0.5", alpha=0.6, label="(dt, n), n = "
                        + ", ".join(map(str, SAMPLE_COUNTS))),
             plt.Line2D([], [], ls="none", marker="s", ms=9, mfc="none", mec="k", mew=1.4,
                        label=f"--tolerance {THERMAL_TOLERANCE},\nn = {defaults.SAMPLES_PER_STATE}"),
             plt.Line2D([], [], ls="none", marker="*", ms=12, color="0.6", mec="k", mew=0.6,
                        label="least rms error at\nthe square's cost")]
    handles = [h for h, label in zip(*ax.get_legend_handles_labels()) if label.endswith("front")]
    ax.legend(handles=handles + marks, loc="upper left", bbox_to_anchor=(1.02, 1), fontsize=7, borderaxespad=0)


def _thermal_base(ax, rows, where, options, spread, styles, table):
    """One base of the T > 0 panel at where = (base, T, v) (see _thermal_budget_panel)."""
    base = where[0]
    points = budget_points(options, spread, SAMPLE_COUNTS)
    for ladder in sorted({o.ladder for o in options}):
        colour, marker = styles[(base, ladder)]
        mine = [(c, e) for c, e, o, _ in points if o.ladder == ladder]
        ax.plot(*zip(*mine), marker, ls="none", ms=3, color=colour, alpha=0.45)
    colour, _ = styles[(base, min(o.ladder for o in options))]
    front = pareto_front([(c, e) for c, e, _, _ in points])
    ax.step(*zip(*front), where="post", color=colour, lw=1.4, label=f"{base}: front")
    row = next(r for r in rows if (r["base"], r["temperature"], r["impact_velocity"]) == where)
    choice = thermal_choice(row, table) if table else None
    chosen = next((o for o in options if choice and not choice.fallback and o.settings == choice.settings), None)
    if chosen is None:
        return
    samples = defaults.SAMPLES_PER_STATE
    square = (samples * chosen.seconds, total_error(chosen, spread, samples))
    best, n, rms = least_rms_at_cost(options, spread, square[0])
    star = (n * best.seconds, total_error(best, spread, n))
    ax.plot(*square, "s", ms=10, mfc="none", mec=colour, mew=1.6)
    ax.plot(*star, "*", ms=13, color=colour, mec="k", mew=0.6)
    text = {"fontsize": 7, "textcoords": "offset points", "color": tuple(0.6 * c for c in colors.to_rgb(colour)),
            "bbox": {"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.75}}  # readable over lines
    if (best, n) == (chosen, samples):
        ax.annotate(f"{_step_text(best, n)}: rms {rms:.2g} (both)", square, xytext=(8, 4), **text)
        return
    for point, option, count, offset in ((square, chosen, samples, (8, 4)), (star, best, n, (8, -10))):
        ax.annotate(f"{_step_text(option, count)}: rms {rms_error(option, spread, count):.2g}", point,
                    xytext=offset, **text)


def _step_text(option, samples):
    """'dt 0.0128, n = 15', any other setting's value after the step ('dt 0.02 strang, n = 10')."""
    others = " ".join(str(v) for k, v in sorted(option.settings.items()) if k != "dt")
    return f"dt {option.dt:g}{' ' + others if others else ''}, n = {samples}"


def _plain_log_ticks(axis, values):
    """Labels at powers of ten (1, 2, 5 times them where `values` span two decades or less),
    written plainly, none at the other minor ticks: the default labels every minor tick of an
    axis under a decade, and they run together."""
    values = [v for v in values if v and v > 0]
    narrow = not values or max(values) / min(values) <= 100
    axis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0) if narrow else (1.0,)))
    axis.set_major_formatter(ticker.FuncFormatter(lambda x, _: f"{x:g}"))
    axis.set_minor_formatter(ticker.NullFormatter())


def _unique_legend(axes, first=(), last=()):
    """One (handle, label) per label over `axes`: `first` in its order, the rest sorted, `last`."""
    seen = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, handle)
    middle = sorted(k for k in seen if k not in first and k not in last)
    order = [k for k in first if k in seen] + middle + [k for k in last if k in seen]
    return [seen[k] for k in order], order


# ---- figure 9 --------------------------------------------------------------------------------

CLASSES = (("within 1e-3 of the reference", "o", "tab:green"),
           ("finished, COR error > 1e-3", "s", "tab:orange"),
           ("stopped (unstable / contact not over)", "X", "tab:red"),
           ("reference failed (no error)", "+", "0.5"))


def stability_class(row):
    """Index into CLASSES of a dt-ladder row."""
    if has_stopped(row):
        return 2
    if row["cor_error"] is None:
        return 3
    return 0 if row["cor_error"] <= LEVELS[0] else 1


def figure_stability(rows, png_path):
    """Figure 9: per (base, dt ladder) a row of panels, one per temperature: each calibrated
    (v, dt) classed by CLASSES, the largest finishing dt per velocity drawn as the boundary."""
    dt_rows = [r for r in rows if r["knob"] == "dt"]
    ladders = sorted({(r["base"], r["ladder"]) for r in dt_rows})
    temperatures = sorted({r["temperature"] for r in dt_rows})
    nrows, ncols = max(len(ladders), 1), max(len(temperatures), 1)
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.0 * nrows + 0.6), squeeze=False,
                                 layout="constrained")
        units = {}
        for i, (base, ladder) in enumerate(ladders):
            for j, temperature in enumerate(temperatures):
                here = [r for r in dt_rows
                        if (r["base"], r["ladder"], r["temperature"]) == (base, ladder, temperature)]
                if here:
                    units[i, j] = models.get(here[0]["model"]).time_unit
                    steps = [r["value"] for r in dt_rows if (r["base"], r["ladder"]) == (base, ladder)]
                    velocities = [r["impact_velocity"] for r in dt_rows]
                    _stability_panel(axes[i][j], here)
                    axes[i][j].set_ylim(*_log_limits(steps))
                    axes[i][j].set_xlim(*_log_limits(velocities))
                    _plain_log_ticks(axes[i][j].yaxis, steps)
                    _plain_log_ticks(axes[i][j].xaxis, velocities)
                else:
                    axes[i][j].set_axis_off()
        _label_outer(axes, units, "impact velocity $v/c$", "time step dt")
        if not ladders:
            axes[0][0].text(0.5, 0.5, "no dt ladders", transform=axes[0][0].transAxes, ha="center")
        handles, labels = _unique_legend(axes.ravel(), first=[c[0] for c in CLASSES] + [BOUNDARY, DEFAULT_DT])
        if handles:
            fig.legend(handles, labels, loc="outside lower center", ncol=min(3, len(handles)), fontsize=8)
        fig.suptitle("Figure 9: stability map, each calibrated (v, dt) against the ladder's reference "
                     "(T > 0: COR error of sample means)", fontsize=9)
        save(fig, png_path)


def _log_limits(values, margin=1.4):
    values = [v for v in values if v and v > 0]
    return (min(values) / margin, max(values) * margin) if values else (None, None)


def _label_outer(axes, units, xlabel, ylabel):
    """An x label under the lowest drawn panel of each column, a y label (in the model's time
    unit) left of the first drawn panel of each row; units: {(row, column): time unit}."""
    for (i, j), unit in units.items():
        if not any((k, j) in units for k in range(i + 1, len(axes))):
            axes[i][j].set_xlabel(xlabel)
        if not any((i, k) in units for k in range(j)):
            axes[i][j].set_ylabel(f"{ylabel} ({unit})")


def _stability_panel(ax, rows):
    first = rows[0]
    spec = models.get(first["model"])
    by_class = defaultdict(list)
    for row in rows:
        by_class[stability_class(row)].append((row["impact_velocity"], row["value"]))
    for index, points in sorted(by_class.items()):
        label, marker, colour = CLASSES[index]
        ax.plot(*zip(*points), marker, ls="none", color=colour, ms=6 if marker != "+" else 8, label=label)
    boundary = stability_boundary(rows)
    if boundary:
        ax.plot(*zip(*boundary), "k-", lw=1, label=BOUNDARY)
    ax.axhline(spec.default_dt, color="0.4", ls=":", lw=1, label=DEFAULT_DT)
    ax.set_xscale("log")
    ax.set_yscale("log")
    where = "$T = 0$" if first["temperature"] == 0 else f"$T/T_0$ = {first['temperature']:g}"
    ax.set_title(f"{first['base']}: {first['ladder']}, {where}", fontsize=9)


def stability_boundary(rows):
    """[(v, largest dt that finished at v)] over the velocities where one did."""
    largest = {}
    for row in rows:
        if has_finished(row):
            v = row["impact_velocity"]
            largest[v] = max(largest.get(v, row["value"]), row["value"])
    return sorted(largest.items())
