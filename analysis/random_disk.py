"""Figure 10 and its numbers: the COR of the random isotropic network disk at T = 0, its mean and
spread over network seeds, against the continuum with the network's own Poisson ratio, beside the
triangular disk of figure 1. Rows are the `table` command's; curves are told apart by role
(diskimpact.models.ROLES), velocities are in each disk's own c."""

from collections import defaultdict
import math

import numpy as np

from .summary import compared_curves, is_plastic, role_of

VELOCITIES_QUOTED = (0.01, 0.1, 0.2)   # the ledger's (issue 21)


def seed_statistics(rows):
    """{role: {v: {mean, spread (the sample standard deviation over seeds; 0 for one), seeds,
    plastic (seeds whose run deformed plastically)}}} of the random study's rows."""
    values = defaultdict(lambda: defaultdict(list))
    plastic = defaultdict(lambda: defaultdict(int))
    for row in rows:
        role, v = role_of(row), row["impact_velocity"]
        values[role][v].append(row["cor"])
        plastic[role][v] += is_plastic(row)
    return {role: {v: {"mean": float(np.mean(c)), "spread": float(np.std(c, ddof=1)) if len(c) > 1 else 0.0,
                       "seeds": len(c), "plastic": plastic[role][v]} for v, c in sorted(by_v.items())}
            for role, by_v in sorted(values.items())}


def triangular_curves(rows):
    """{role: {v: COR}} of figure 1's compared curves (the largest lattice and continuum) and its
    linearised lattice, from cor_T0.csv's rows."""
    curves = defaultdict(dict)
    chosen = set(compared_curves(rows) or ())
    linearised = sorted({r["curve"] for r in rows if role_of(r) == "linearised"})
    chosen |= set(linearised[-1:])
    for row in rows:
        if row["curve"] in chosen:
            curves[role_of(row)][row["impact_velocity"]] = row["cor"]
    return {role: dict(sorted(c.items())) for role, c in curves.items()}


def gaps(random, triangular):
    """{disk: {v: (lattice - continuum, its spread over seeds)}} for the random disk (the seed
    mean minus its continuum) and the triangular disk (no spread), at the velocities both have."""
    out = {}
    lattice, continuum = random.get("lattice", {}), random.get("continuum", {})
    out["random"] = {v: (lattice[v]["mean"] - continuum[v]["mean"], lattice[v]["spread"])
                     for v in sorted(set(lattice) & set(continuum))}
    t_lattice, t_continuum = triangular.get("lattice", {}), triangular.get("continuum", {})
    out["triangular"] = {v: (t_lattice[v] - t_continuum[v], 0.0) for v in sorted(set(t_lattice) & set(t_continuum))}
    return out


def random_network_summary(random_rows, triangular_rows):
    """What the ledger quotes: the seed statistics per role and velocity, the A - B gap of both
    disks (lattice minus continuum), the linearised network's gap, and the continuum's Poisson ratio."""
    random = seed_statistics(random_rows)
    triangular = triangular_curves(triangular_rows)
    gap = gaps(random, triangular)
    linearised = random.get("linearised", {})
    continuum = random.get("continuum", {})
    sigma = sorted({r.get("poisson_ratio") for r in random_rows if role_of(r) == "continuum"
                    and isinstance(r.get("poisson_ratio"), float) and math.isfinite(r["poisson_ratio"])})
    seeds = sorted({int(r["network_seed"]) for r in random_rows if role_of(r) != "continuum"
                    and isinstance(r.get("network_seed"), (int, float)) and math.isfinite(r["network_seed"])})
    return {
        "what": "COR at T = 0 of the random network disk (mean and sample standard deviation over its network "
                "seeds) against the continuum with its Poisson ratio; velocities in each disk's own c",
        "network_seeds": seeds,
        "continuum_poisson_ratio": sigma,
        "random": {role: {str(v): s for v, s in by_v.items()} for role, by_v in random.items()},
        "triangular": {role: {str(v): e for v, e in c.items()} for role, c in triangular.items()},
        "lattice_minus_continuum": {disk: {str(v): {"gap": g, "spread": s} for v, (g, s) in by_v.items()}
                                    for disk, by_v in gap.items()},
        "linearised_minus_continuum_random": {str(v): linearised[v]["mean"] - continuum[v]["mean"]
                                              for v in sorted(set(linearised) & set(continuum))},
        "quoted": {str(v): {disk: gap[disk].get(v, (None, None))[0] for disk in gap} for v in VELOCITIES_QUOTED},
    }


def figure_random_network(random_rows, triangular_rows, png_path):
    """Figure 10: (a) COR against v/c of the random disk (seed mean, the spread as error bars) for
    the lattice and its linearised springs, the continuum with the network's sigma, and figure 1's
    triangular curves dashed; (b) the lattice minus continuum gap of both disks."""
    from .figures import STYLE, plt, save

    random = seed_statistics(random_rows)
    triangular = triangular_curves(triangular_rows)
    gap = gaps(random, triangular)
    names = {"lattice": "spring network (A)", "linearised": "linearised springs (L)", "continuum": "continuum (B)"}
    colours = {"lattice": "C0", "linearised": "C2", "continuum": "C1"}
    with plt.rc_context(STYLE):
        fig, (ax, ax_gap) = plt.subplots(2, 1, figsize=(5.5, 6.4), sharex=True, height_ratios=(3, 2))
        for role, by_v in random.items():
            v = list(by_v)
            mean = [by_v[x]["mean"] for x in v]
            spread = [by_v[x]["spread"] for x in v]
            seeds = max(s["seeds"] for s in by_v.values())
            label = f"random: {names.get(role, role)}" + (f", {seeds} networks" if seeds > 1 else "")
            ax.errorbar(v, mean, yerr=spread, marker="o", ms=4, capsize=2, color=colours.get(role), label=label)
            for x in v:
                if by_v[x]["plastic"]:
                    ax.annotate(f"{by_v[x]['plastic']}/{by_v[x]['seeds']} plastic", (x, by_v[x]["mean"]),
                                textcoords="offset points", xytext=(6, -3), fontsize=6, color=colours.get(role))
        for role, curve in triangular.items():
            ax.plot(list(curve), list(curve.values()), ls="--", lw=1, color=colours.get(role),
                    label=f"triangular: {names.get(role, role)}")
        ax.set_xscale("log")
        ax.set_ylabel("coefficient of restitution $e$")
        ax.set_title("the random isotropic network at $T = 0$ (figure 1's triangular disk dashed)", fontsize=9)
        ax.legend(fontsize=7)
        # the gaps where every network stayed elastic (a plastic point's gap is off this scale: top panel)
        lattice = random.get("lattice", {})
        elastic = {v: g for v, g in gap["random"].items() if not lattice.get(v, {}).get("plastic")}
        linearised = random.get("linearised", {})
        continuum = random.get("continuum", {})
        series = (("random disk: A - B", elastic, dict(marker="o", color="C0")),
                  ("random disk: L - B", {v: (linearised[v]["mean"] - continuum[v]["mean"], linearised[v]["spread"])
                                          for v in sorted(set(linearised) & set(continuum))},
                   dict(marker="o", mfc="none", color="C2")),
                  ("triangular disk: A - B", gap["triangular"], dict(marker="s", ls="--", color="0.4")))
        for label, values, style in series:
            if values:
                v = list(values)
                ax_gap.errorbar(v, [values[x][0] for x in v], yerr=[values[x][1] for x in v], ms=4, capsize=2,
                                label=label, **style)
        ax_gap.axhline(0.0, color="k", lw=0.6)
        ax_gap.set_ylim(-0.04, 0.05)
        ax_gap.set_xlabel("impact velocity $v/c$ (each disk's own $c$)")
        ax_gap.set_ylabel("$e - e_B$ (elastic impacts)")
        ax_gap.legend(fontsize=7)
        save(fig, png_path, random_rows)
