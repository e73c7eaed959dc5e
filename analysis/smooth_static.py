"""Figure 11 and its numbers: the static contact law of disks with a smooth rim (a random network
over its seeds; the triangular lattice with a circular rim) against the 2D Hertz law and Gerl and
Zippelius' form, each law with the disk's own Poisson ratio and its plane-stress Y (the rows'
deviation columns, diskimpact.static_law), beside figure 2's faceted lattice. Curves are told apart
by role and by the disk (`kind`), never by a model's name."""

from collections import defaultdict
import math

import numpy as np

from .summary import role_of

QUOTED_LOADS = (1e-3, 1e-2)   # F/(Y R), the ledger's


def kind_of(row):
    """Which smooth disk a row is: 'random' (a random network), 'circle' (the lattice with a
    circular rim) or 'faceted' (the triangular lattice as it is)."""
    if row.get("lattice") == "random":
        return "random"
    return "circle" if row.get("rim_gap") == "circle" else "faceted"


def curves(rows):
    """{(kind, role, radius): {load: [rows, one per network seed]}}."""
    out = defaultdict(lambda: defaultdict(list))
    for row in rows:
        out[(kind_of(row), role_of(row), int(row["radius"]))][row["load"]].append(row)
    return out


def fitted_log_law(loads, compressions):
    """(log slope d ln h / d ln F by least squares, the constant C of h = (F/pi)[ln(4 pi/F) - C]
    (reduced units) fitted by least squares in h / h_i - 1)."""
    f, h = np.asarray(loads, dtype=float), np.asarray(compressions, dtype=float)
    slope = float(np.polyfit(np.log(f), np.log(h), 1)[0])
    a, b = f / math.pi * np.log(4.0 * math.pi / f), f / math.pi
    constant = float(np.sum((a - h) * b / h**2) / np.sum(b**2 / h**2))
    return slope, constant


def _at(by_load, load, key):
    """(mean, sample standard deviation over seeds) of column `key` at the grid load nearest `load`."""
    nearest = min(by_load, key=lambda x: abs(math.log(x / load)))
    if abs(math.log(nearest / load)) > 1e-6:
        return None
    values = [r[key] for r in by_load[nearest]]
    return {"mean": float(np.mean(values)), "spread": float(np.std(values, ddof=1)) if len(values) > 1 else 0.0,
            "seeds": len(values)}


def smooth_static_summary(rows):
    """Per disk kind, role and radius: h/R, and each law's deviation, at QUOTED_LOADS (seed mean and
    spread), the fitted log slope and constant of the seed-mean law, and the largest deviation of
    each law over the loads."""
    summary = {"what": "static contact law on smooth rims; each law with the disk's own sigma and plane-stress Y; "
                       "h/R mean and sample standard deviation over network seeds",
               "laws": {"hertz": "h = (F / (pi Y)) [ln(4 pi Y R / F) - 1 - ln(1 - sigma^2)] (the seed's 2D Hertz law)",
                        "gerl_zippelius": "h = (F / (pi Y)) [ln(4 pi Y R / F) - 1 - sigma] (their eq. 55/56)"},
               "curves": {}}
    for (kind, role, radius), by_load in sorted(curves(rows).items()):
        loads = sorted(by_load)
        mean_h = [float(np.mean([r["compression"] for r in by_load[f]])) for f in loads]
        slope, constant = fitted_log_law(loads, mean_h)
        mean_dev = {law: [float(np.mean([r[f"deviation_{law}"] for r in by_load[f]])) for f in loads]
                    for law in ("hertz", "gerl_zippelius")}
        summary["curves"][f"{kind} {role} R{radius}"] = {
            "kind": kind, "role": role, "radius": radius, "seeds": max(len(v) for v in by_load.values()),
            "log_slope": slope, "log_constant": constant,
            "at": {f"{load:g}": {"compression": _at(by_load, load, "compression"),
                                 "deviation_hertz": _at(by_load, load, "deviation_hertz"),
                                 "deviation_gerl_zippelius": _at(by_load, load, "deviation_gerl_zippelius")}
                   for load in QUOTED_LOADS},
            "largest_deviation": {law: max(values, key=abs) for law, values in mean_dev.items()},
            "deviation_per_load": {law: dict(zip(map(repr, loads), values)) for law, values in mean_dev.items()},
        }
    return summary


def figure_smooth_static(rows, faceted_rows, png_path):
    """Figure 11: (a) h/R against F/(YR) of the smooth rims (random: seed mean with its spread;
    circular rim) with both 2D laws at the random network's and the lattice's sigma; (b) each
    curve's h / h_Hertz - 1 (its own sigma), figure 2's faceted lattice dashed."""
    from diskimpact.hertz import gerl_zippelius_compression, hertz_compression
    from diskimpact.network.disks import RANDOM, TRIANGULAR

    from .figures import STYLE, plt, save, static_axes

    all_curves = curves(list(rows) + [r for r in faceted_rows if kind_of(r) == "faceted"])
    radii = sorted({radius for _, _, radius in all_curves})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = {"random": ("o", "-"), "circle": ("s", "-."), "faceted": ("^", ":")}
    with plt.rc_context(STYLE):
        fig, (ax, ax_dev) = plt.subplots(1, 2, figsize=(11, 4.4))
        loads = np.array(sorted({r["load"] for r in rows}))
        grid = np.geomspace(loads.min(), loads.max(), 100)
        for sigma, tone, name in ((TRIANGULAR.poisson, "k", "1/3"), (RANDOM.poisson, "0.5", f"{RANDOM.poisson:g}")):
            ax.plot(grid, hertz_compression(grid, sigma), "-", color=tone, lw=1, label=f"2D Hertz, sigma = {name}")
            ax.plot(grid, gerl_zippelius_compression(grid, sigma), "--", color=tone, lw=1,
                    label=f"Gerl-Zippelius, sigma = {name}")
        for (kind, role, radius), by_load in sorted(all_curves.items()):
            f = sorted(by_load)
            colour = colours[radii.index(radius) % len(colours)]
            marker, line = styles[kind]
            h = [np.mean([r["compression"] for r in by_load[x]]) for x in f]
            spread = [np.std([r["compression"] for r in by_load[x]], ddof=1) if len(by_load[x]) > 1 else 0.0 for x in f]
            dev = [np.mean([r["deviation_hertz"] for r in by_load[x]]) for x in f]
            seeds = max(len(v) for v in by_load.values())
            label = f"{kind} ({role}), R = {radius}" + (f", {seeds} networks" if seeds > 1 else "")
            filled = "full" if role == "lattice" else "none"
            if kind != "faceted":
                ax.errorbar(f, h, yerr=spread, marker=marker, ls=line, color=colour, ms=4, lw=0.8, capsize=2,
                            fillstyle=filled, label=label)
            ax_dev.plot(f, dev, marker=marker, ls=line, color=colour, ms=4, lw=0.8, fillstyle=filled, label=label)
        static_axes(ax, ax_dev, "static load $F/(YR)$ (each disk's own $Y$)", "static law on smooth rims",
                    r"$h / h_{\mathrm{Hertz}} - 1$ (each disk's own $\sigma$)",
                    "against the 2D Hertz law (faceted: figure 2's lattice)", 6)
        ax_dev.legend(fontsize=6)
        save(fig, png_path)
