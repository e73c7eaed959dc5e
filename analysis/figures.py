"""Figures 1-3 (SPEC numbering), each written as PNG and PDF beside each other."""

from collections import defaultdict
from pathlib import Path
import re

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from diskimpact import models  # noqa: E402
from diskimpact.output_files import staged  # noqa: E402

from . import theory  # noqa: E402
from .summary import is_plastic, role_of, variant_radius  # noqa: E402

STYLE = {"figure.dpi": 110, "font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
         "legend.frameon": False}


def settings_note(rows):
    """One line saying how the time steps of `rows` (table rows) were chosen: per curve
    family, the --tolerance it ran with, or the entry's own settings."""
    by_tolerance = defaultdict(set)
    for row in rows:
        by_tolerance[row.get("tolerance") or ""].add(re.sub(r" network_seed=\d+", "", row["curve"].split(" dt=")[0]))
    parts = [f"{', '.join(sorted(curves))}: --tolerance {tolerance}" if tolerance else
             f"{', '.join(sorted(curves))}: their own settings" for tolerance, curves in sorted(by_tolerance.items())]
    return "time steps: " + "; ".join(parts) + " (results/calibration)"


def save(fig, png_path, rows=None):
    """Write `fig` to png_path and the same name with .pdf; rows: the table rows it shows,
    whose settings_note goes at its foot."""
    if rows:
        fig.text(0.5, -0.02, settings_note(rows), ha="center", va="top", fontsize=7, color="0.3", wrap=True)
    png_path = Path(png_path)
    try:
        for path in (png_path, png_path.with_suffix(".pdf")):
            with staged(path) as temporary:  # whole or not at all: a failed write keeps the figure there was
                fig.savefig(temporary, bbox_inches="tight")
    finally:
        plt.close(fig)


def figure_cor_vs_velocity(rows, png_path):
    """Figure 1: COR against v/c at T = 0, model A and model B for each mode count."""
    curves = defaultdict(list)
    plastic = []
    for row in rows:
        curves[row["label"]].append((row["impact_velocity"], row["cor"]))
        if is_plastic(row):
            plastic.append((row["impact_velocity"], row["cor"]))
    markers = iter("osD^v")
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for label, points in sorted(curves.items()):
            v, e = zip(*sorted(points))
            ax.plot(v, e, marker=next(markers), ms=4, label=label)
        if plastic:
            ax.plot(*zip(*plastic), "o", ms=10, mfc="none", color="k",
                    label="deformed plastically")
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity $v/c$")
        ax.set_ylabel("coefficient of restitution $e$")
        ax.set_title("COR at $T = 0$")
        ax.legend()
        save(fig, png_path, rows)


def figure_force_vs_compression(rows, png_path, static_rows=None):
    """Figure 2: wall force against compression, one panel per (curve, impact velocity), and
    with static_rows (the static contact law's table) two panels of the disk pressed
    quasi-statically onto the wall: h against F beside the two 2D laws, and h's deviation
    from each.

    rows: the force-series table (analysis.series.COLUMNS).
    """
    runs = defaultdict(list)
    for row in rows:
        runs[(row["label"], row["impact_velocity"])].append(row)
    keys = sorted(runs, key=lambda key: (key[0], -key[1]))
    panels = len(keys) + (2 if static_rows else 0)
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, panels, figsize=(5 * panels, 4), squeeze=False, layout="constrained")
        for ax, (label, velocity) in zip(axes[0], keys):
            run = runs[(label, velocity)]
            h = np.array([r["indentation"] for r in run])
            first = run[0]
            ax.plot(h, [r["force"] for r in run], lw=0.8, label=label)
            grid = np.linspace(max(h.min(), 0.0), h.max(), 201)[1:]
            ax.plot(grid, theory.hertz_force(grid), "k-", lw=1.5, label="2D Hertz (seed eq.)")
            qs = theory.quasistatic_impact(velocity, first["quasistatic_damping"])
            ax.plot(qs.compression, qs.force, "k--", lw=1,
                    label=f"quasi-static, $A c/R$ = {qs.damping:.3g}")
            ax.set_xlim(min(0.0, h.min()), 1.15 * h.max())
            ax.set_ylim(0.0, 1.15 * max(r["force"] for r in run))
            ax.set_xlabel("elastic compression $-u_r(R, 0)/R$")
            ax.set_ylabel("wall force $F/(YR)$")
            ax.set_title(f"$v = {velocity:g}\\,c$, $e = {first['cor']:.4f}$")
            ax.legend(fontsize=8)
        if static_rows:
            _static_panels(axes[0][len(keys)], axes[0][len(keys) + 1], static_rows)
        save(fig, png_path, rows)


def _static_panels(ax_law, ax_deviation, rows):
    """The static contact law: h/R against F/(YR) (log-log) with both 2D laws, and h / h_law - 1."""
    by_run = defaultdict(list)
    for row in rows:
        by_run[(row["model"], int(row["radius"]))].append(row)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    radii = sorted({radius for _, radius in by_run})
    loads = np.array(sorted({r["load"] for r in rows}))
    grid = np.geomspace(loads.min(), loads.max(), 100)
    ax_law.plot(grid, theory.hertz_compression(grid), "k-", lw=1.2, label="2D Hertz (seed eq.)")
    ax_law.plot(grid, theory.gerl_zippelius_compression(grid), "k--", lw=1.2,
                label=r"Gerl-Zippelius: $\frac{F}{\pi Y}[\ln\frac{4\pi YR}{F} - 1 - \sigma]$")
    for (model, radius), run in sorted(by_run.items()):
        run.sort(key=lambda r: r["load"])
        colour = colours[radii.index(radius) % len(colours)]
        marker, line = ("o", "-") if models.get(model).role == "lattice" else ("^", ":")
        f = [r["load"] for r in run]
        label = f"{models.get(model).label}, R = {radius}"
        ax_law.plot(f, [r["compression"] for r in run], marker + line, color=colour, ms=4, lw=0.8, label=label)
        ax_deviation.plot(f, [r["deviation_hertz"] for r in run], marker + line, color=colour, ms=4, lw=0.8,
                          label=f"{label}: against Hertz")
        ax_deviation.plot(f, [r["deviation_gerl_zippelius"] for r in run], marker + line, color=colour, ms=4,
                          lw=0.8, mfc="none", label=f"{label}: against Gerl-Zippelius (open)")
    static_axes(ax_law, ax_deviation, "static load $F/(YR)$ (a body force balanced by the wall)", "static contact law",
                r"$h / h_{\mathrm{law}} - 1$", "lattice against the laws (filled: Hertz, open: G-Z)", 7)
    handles, labels = ax_deviation.get_legend_handles_labels()
    keep = [k for k, text in enumerate(labels) if text.endswith("Hertz")]
    ax_deviation.legend([handles[k] for k in keep], [labels[k].replace(": against Hertz", "") for k in keep], fontsize=7)


def static_axes(ax_law, ax_deviation, law_xlabel, law_title, deviation_ylabel, deviation_title, fontsize):
    """The axes of a static law's two panels: h/R against the load (log-log, its legend) and the
    deviation from a law against the load (log), with their labels and titles."""
    ax_law.set_xscale("log")
    ax_law.set_yscale("log")
    ax_law.set_xlabel(law_xlabel)
    ax_law.set_ylabel("compression $h/R$")
    ax_law.set_title(law_title)
    ax_law.legend(fontsize=fontsize)
    ax_deviation.axhline(0.0, color="k", lw=0.8)
    ax_deviation.set_xscale("log")
    ax_deviation.set_xlabel("static load $F/(YR)$")
    ax_deviation.set_ylabel(deviation_ylabel)
    ax_deviation.set_title(deviation_title)


def figure_contact_time(rows, theory_rows, fit, png_path):
    """Figure 3: contact time against v for each radius, with the Gerl-Zippelius law and its fit."""
    by_radius = defaultdict(list)
    plastic = []
    for row in rows:
        by_radius[(row["disk_radius"], row["label"])].append((row["impact_velocity"], row["contact_time"]))
        if is_plastic(row):
            plastic.append((row["impact_velocity"], row["contact_time"]))
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for ((_, label), points), marker in zip(sorted(by_radius.items()), "osD^v<>"):
            v, tau = zip(*sorted(points))
            ax.plot(v, tau, marker, ms=5, label=label)
        if plastic:
            ax.plot(*zip(*plastic), "o", ms=11, mfc="none", color="tab:red",
                    label="plastic (left out of the fit)")
        v = np.array(sorted(r["impact_velocity"] for r in theory_rows))
        v_grid = np.geomspace(v.min(), v.max(), 100)
        formula = theory.gerl_zippelius_contact_time(v_grid)
        ax.plot(v_grid, formula, "k-", lw=1, label=r"$\pi\sqrt{\ln(4c/v)}$")
        ax.plot(v_grid, fit["alpha"] * formula, "k:", lw=1.5,
                label=rf"fit: {fit['alpha']:.3f} $\pi\sqrt{{\ln(4c/v)}}$")
        hertz = sorted((r["impact_velocity"], r["hertz_contact_time"]) for r in theory_rows)
        ax.plot(*zip(*hertz), "x", color="0.4", label="2D Hertz, integrated")
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity $v/c$")
        ax.set_ylabel(r"contact time $\tau c/R$")
        ax.legend(fontsize=8)
        save(fig, png_path, rows)


def figure_cor_vs_scaled_velocity(rows, critical_rows, png_path):
    """Figure 4: sample-mean COR, log-log, one panel per model and one curve per T: against
    v/v_cr(T) where the model has a critical velocity (only those T), else against v (all T,
    the T = 0 reference included)."""
    v_cr = {(r["model"], r["temperature"]): r["v_cr"] for r in critical_rows}
    groups = defaultdict(lambda: defaultdict(list))
    labels = {}
    for row in rows:
        groups[(row["model"], row["temperature"])][row["impact_velocity"]].append(row["cor"])
        labels[row["model"]] = row["label"]
    names = sorted(labels)
    scaled = {m: any(np.isfinite(v_cr.get((m, t), np.nan)) for (mm, t) in groups if mm == m) for m in names}
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 4.4), squeeze=False, layout="constrained")
        panels = dict(zip(names, axes[0]))
        for (model, temperature), by_v in sorted(groups.items()):
            v = np.array(sorted(by_v))
            mean = np.array([np.mean(by_v[x]) for x in v])
            error = np.array([np.std(by_v[x], ddof=1) / np.sqrt(len(by_v[x])) if len(by_v[x]) > 1 else 0
                              for x in v])
            label = f"$T/T_0$ = {temperature:g}" if temperature > 0 else "$T = 0$"
            critical_v = v_cr.get((model, temperature), np.nan)
            if scaled[model] and temperature > 0 and np.isfinite(critical_v):
                panels[model].errorbar(v / critical_v, mean, yerr=error, marker="o", ms=3, capsize=2,
                                       lw=0.8, label=label)
            elif not scaled[model]:
                panels[model].errorbar(v, mean, yerr=error, marker="o", ms=3, capsize=2, lw=0.8, label=label)
        for number, (model, ax) in enumerate(panels.items()):
            ax.set_xscale("log")
            ax.set_yscale("log")
            # plain numbers on the COR axis: a narrow log range otherwise gets long 'a x 10^-1' labels
            ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.2g"))
            ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%.2g"))
            ax.tick_params(axis="y", which="minor", labelsize=7)
            if number == 0:
                ax.set_ylabel("coefficient of restitution $e$ (sample mean)")
            if ax.has_data():
                ax.legend(fontsize=8)
            else:
                ax.text(0.5, 0.5, "no samples", transform=ax.transAxes, ha="center", va="center")
            if scaled[model]:
                ax.set_xlabel(r"$v / v_{cr}(T)$")
                ax.set_title(f"{labels[model]}: collapse on the critical velocity")
            else:
                ax.set_xlabel("impact velocity $v/c$")
                ax.set_title(f"{labels[model]} (no critical velocity)")
        save(fig, png_path, rows)


def figure_critical_velocity(critical_rows, fits, png_path):
    """Figure 5: v_cr against T/T0 for each model that has one, with its linear fit (fits: {model: fit})."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for model in sorted({r["model"] for r in critical_rows}):
            rows = sorted((r for r in critical_rows if r["model"] == model and np.isfinite(r["v_cr"])),
                          key=lambda r: r["temperature"])
            if not rows:
                continue
            t = np.array([r["temperature"] for r in rows])
            v = np.array([r["v_cr"] for r in rows])
            low = np.array([r["low"] for r in rows])
            high = np.array([r["high"] for r in rows])
            ax.errorbar(t, v, yerr=[v - low, high - v], fmt="o", capsize=3,
                        label=f"model {model}, bootstrap 68 %")
            fit = fits.get(model)
            if fit:
                grid = np.linspace(0, max(t) * 1.05, 50)
                ax.plot(grid, fit["a"] * grid + fit["b"], "k--",
                        label=(f"$v_{{cr}}/c$ = {fit['a']:.2f} $T/T_0$ + {fit['b']:.3f}\n"
                               f"a in [{fit['a_95'][0]:.2f}, {fit['a_95'][1]:.2f}], "
                               f"b in [{fit['b_95'][0]:.3f}, {fit['b_95'][1]:.3f}] (95 %)"))
                ax.axvspan(*fit["fit_range"], color="0.9", zorder=0, label="fit range")
        ax.set_xlabel("temperature $T/T_0$")
        ax.set_ylabel(r"critical velocity $v_{cr}/c$")
        ax.legend(fontsize=8)
        save(fig, png_path)


def figure_deformed_disk(final_positions, initial_positions, radius, inverted_points, title, png_path,
                         length_unit="$d_0$"):
    """Figure 6: the initial circle and the final mass points after a plastic impact.

    The final points are where the run ended (the disk has left the wall). The circle of
    radius R is aligned with the top of the disk, which the impact leaves undeformed, so the
    flattened and dented bottom shows as the space between points and circle.
    """
    centre = np.array([final_positions[:, 0].mean(), final_positions[:, 1].max() - radius])
    with plt.rc_context(STYLE | {"axes.grid": False}):
        fig, ax = plt.subplots(figsize=(5.5, 5.8))
        phi = np.linspace(0, 2 * np.pi, 400)
        ax.plot(centre[0] + radius * np.cos(phi), centre[1] + radius * np.sin(phi), "k-", lw=1,
                label="initial circle, aligned at the top")
        ax.plot(final_positions[:, 0], final_positions[:, 1], "+", ms=3, color="tab:blue",
                label="mass points after the impact")
        if len(inverted_points):
            pts = final_positions[inverted_points]
            ax.plot(pts[:, 0], pts[:, 1], "o", ms=3, mfc="none", color="tab:red",
                    label="corners of inverted triangles")
        ax.set_aspect("equal")
        ax.set_xlabel(f"$x$ ({length_unit})")
        ax.set_ylabel(f"$y$ ({length_unit})")
        ax.set_title(title, fontsize=8)
        ax.legend(fontsize=8, loc="lower center")
        save(fig, png_path)


def figure_a_vs_b(rows, png_path, decomposition=None):
    """Figure 7: the lattice model's COR against each knob that separates it from the continuum
    model, per velocity. Runs are picked by their tags (series knob and value). With
    `decomposition` (summary.json's), a fourth panel: A - B = (A - L) + (L - B) against v."""
    velocities = sorted({r["impact_velocity"] for r in rows})
    colours = dict(zip(velocities, plt.rcParams["axes.prop_cycle"].by_key()["color"]))
    reference = variant_radius(rows)
    labels = {r["model"]: models.get(r["model"]).label for r in rows}
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 4 if decomposition else 3, figsize=(18.5 if decomposition else 14, 4.2),
                                 layout="constrained")
        ax_r, ax_w, ax_t = axes[:3]
        for v in velocities:
            colour = colours[v]
            at_v = [r for r in rows if r["impact_velocity"] == v]
            by_radius = sorted((r for r in at_v if r["tag_knob"] == "radius"), key=lambda r: r["disk_radius"])
            for model, marker, line in zip(sorted({r["model"] for r in by_radius}), "o^sD", ("--", ":", "-.", "-")):
                series = [r for r in by_radius if r["model"] == model]
                inverse = np.array([1 / r["disk_radius"] for r in series])
                cors = np.array([r["cor"] for r in series])
                ax_r.plot(inverse, cors, marker, color=colour, label=f"{labels[model]}, v = {v:g} c")
                if len(series) >= 2:
                    slope, limit = np.polyfit(inverse, cors, 1)
                    grid = np.linspace(0, inverse.max(), 20)
                    ax_r.plot(grid, slope * grid + limit, line, color=colour, lw=0.8)
            for r in (r for r in at_v if r["tag_knob"] == "none" and role_of(r) == "continuum"):
                ax_r.plot(0, r["cor"], "*", ms=11, color=colour, label=r["label"] if v == velocities[0] else None)
            for model in sorted({r["model"] for r in at_v if r["tag_knob"] == "wall_decay"}):
                walls = sorted((r["wall_decay"] * r["disk_radius"], r["cor"]) for r in at_v
                               if r["tag_knob"] == "wall_decay" and r["model"] == model)
                lattice = reference is not None and any(r["model"] == model for r in by_radius)
                ax_w.plot(*zip(*walls), "o-" if lattice else "*--", ms=6 if lattice else 10, color=colour,
                          label=(f"{labels[model]}, R = {reference}, v = {v:g} c" if lattice
                                 else f"{labels[model]}, v = {v:g} c"))
            angles = sorted((r["lattice_angle"], r["cor"]) for r in at_v if r["tag_knob"] == "lattice_angle")
            if angles:
                ax_t.plot(*zip(*angles), "o-", color=colour, label=f"v = {v:g} c")
        ax_r.set_xlabel("1 / R (lattice size; the continuum model at 0)")
        ax_r.set_title("lattice size (lines: linear in 1/R)")
        ax_w.set_xscale("log")
        ax_w.set_xlabel("wall stiffness $a R$")
        ax_w.set_title("wall stiffness")
        ax_t.set_xlabel("lattice angle (degrees; 0: a bond along the wall)")
        ax_t.set_title(f"faceted rim: orientation, R = {reference}")
        ax_w.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())  # 2e3, 3e3, 4e3 ran together
        for ax in (ax_r, ax_w, ax_t):
            ax.set_ylabel("COR $e$")
            ax.legend(fontsize=7)
        if decomposition:
            _decomposition_panel(axes[3], decomposition)
        save(fig, png_path, rows)


def _decomposition_panel(ax, decomposition):
    """lattice - continuum, lattice - linearised (the springs' nonlinearity) and linearised -
    continuum (the lattice's discreteness) against v, each model by its registry name."""
    first, linear, second = decomposition["curves"]
    a, l, b = (decomposition["models"][role] for role in ("lattice", "linearised", "continuum"))
    table = {float(v): entry for v, entry in decomposition["by_velocity"].items()}
    plastic = sorted(x for x in table if table[x]["lattice_plastic"])
    v = np.array(sorted(x for x in table if x not in plastic))   # a plastic lattice is off any elastic scale
    for key, style, label in (("lattice_minus_continuum", "ko-", f"{a} - {b} ({first} - {second})"),
                              ("lattice_minus_linearised", "s--", f"{a} - {l}: the springs' nonlinearity ({linear})"),
                              ("linearised_minus_continuum", "^:", f"{l} - {b}: the lattice's discreteness")):
        ax.plot(v, [table[x][key] for x in v], style, ms=4, lw=1, label=label)
    if plastic:
        ax.text(0.02, 0.02, f"left out, {a} plastic: " + ", ".join(f"{x:g} c" for x in plastic),
                transform=ax.transAxes, fontsize=7, color="tab:red")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("impact velocity $v/c$ (figure 1's runs)")
    ax.set_ylabel("COR difference")
    ax.set_title(f"{a} - {b} = ({a} - {l}) + ({l} - {b})")
    ax.legend(fontsize=7)
