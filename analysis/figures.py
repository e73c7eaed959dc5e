"""Figures 1-3 (SPEC numbering), each written as PNG and PDF beside each other."""

from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import theory  # noqa: E402

STYLE = {"figure.dpi": 110, "font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
         "legend.frameon": False}


def save(fig, png_path):
    """Write `fig` to png_path and the same name with .pdf."""
    png_path = Path(png_path)
    png_path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png_path, bbox_inches="tight")
    fig.savefig(png_path.with_suffix(".pdf"), bbox_inches="tight")
    plt.close(fig)


def figure_cor_vs_velocity(rows, png_path):
    """Figure 1: COR against v/c at T = 0, model A and model B for each mode count."""
    curves = defaultdict(list)
    for row in rows:
        label = (f"model A, R = {row['radius']} d0" if row["model"] == "A"
                 else f"model B, {row['modes']} modes")
        curves[label].append((row["impact_velocity"], row["cor"]))
    markers = iter("osD^v")
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for label, points in sorted(curves.items()):
            v, e = zip(*sorted(points))
            ax.plot(v, e, marker=next(markers), ms=4, label=label)
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity $v/c$")
        ax.set_ylabel("coefficient of restitution $e$")
        ax.set_title("COR at $T = 0$")
        ax.legend()
        save(fig, png_path)


def figure_force_vs_compression(rows, png_path):
    """Figure 2: wall force against compression, one panel per (mode count, impact velocity).

    rows: the force-series table (analysis.series.COLUMNS).
    """
    runs = defaultdict(list)
    for row in rows:
        runs[(row["modes"], row["impact_velocity"])].append(row)
    keys = sorted(runs, key=lambda key: (key[0], -key[1]))
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(keys), figsize=(5 * len(keys), 4), squeeze=False)
        for ax, (modes, velocity) in zip(axes[0], keys):
            run = runs[(modes, velocity)]
            h = np.array([r["compression"] for r in run])
            first = run[0]
            ax.plot(h, [r["force"] for r in run], lw=0.8, label=f"model B, {modes} modes")
            grid = np.linspace(max(h.min(), 0.0), h.max(), 201)[1:]
            ax.plot(grid, theory.hertz_force(grid), "k-", lw=1.5, label="2D Hertz (seed eq.)")
            qs = theory.quasistatic_impact(velocity, first["quasistatic_damping"])
            ax.plot(qs.compression, qs.force, "k--", lw=1,
                    label=f"quasi-static, $A c/R$ = {qs.damping:.3g}")
            ax.set_xlabel("compression $h/R$")
            ax.set_ylabel("wall force $F/(YR)$")
            ax.set_title(f"$v = {velocity:g}\\,c$, $e = {first['cor']:.4f}$")
            ax.legend(fontsize=8)
        save(fig, png_path)


def figure_contact_time(rows, theory_rows, fit, png_path):
    """Figure 3: contact time against v for each radius, with the Gerl-Zippelius law and its fit."""
    by_radius = defaultdict(list)
    for row in rows:
        by_radius[row["radius"]].append((row["impact_velocity"], row["contact_time"]))
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for (radius, points), marker in zip(sorted(by_radius.items()), "osD^v<>"):
            v, tau = zip(*sorted(points))
            ax.plot(v, tau, marker, ms=5, label=f"model A, R = {radius} d0")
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
        save(fig, png_path)
