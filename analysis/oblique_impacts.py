"""Figure 12 and its numbers: oblique impacts against tan(psi) (the `oblique` study's table).

Two series (the rows' tag speed): `total`, at a fixed |v|, each oblique impact beside the head-on
one at its normal speed |v| cos(psi) (role reference); `normal`, at a fixed normal speed, its tan 0
run the reference of every angle. For each curve: the normal COR, the excess over that head-on
COR, beta and the spin, and the local-tilt theory (diskimpact.oblique) with the tilt each run
measured under the disk at its peak force, not fitted. Curves that differ only in their network's
seed (target_seed, network_seed) form one group: its mean, its spread over the seeds, and where
each seed's e first passes 1 and peaks. Curves are the table's `curve` column; no model is named.
"""

from collections import defaultdict
import math
import re

import numpy as np

from diskimpact.oblique import tilted_plane_cor

SEED = re.compile(r" (?:target|network)_seed=\d+")
NORMAL_SUFFIX = ", fixed v_n"   # the label of a curve of the normal-speed series


def series_label(row):
    """The row's curve, with NORMAL_SUFFIX for the fixed-normal-speed series (tag speed normal;
    rows from before the tag are the |v| series)."""
    return row["curve"] + (NORMAL_SUFFIX if row.get("tag_speed") == "normal" else "")


def curves(rows):
    """{label: {tan: {oblique: row, reference: row}}}. A tan = 0 run is its own reference; in the
    normal-speed series it is every angle's."""
    out = defaultdict(lambda: defaultdict(dict))
    for row in rows:
        out[series_label(row)][float(row["tag_tan_angle"])][row["tag_role"]] = row
    for label, by_tan in out.items():
        head_on = by_tan.get(0.0, {}).get("oblique")
        if head_on is None:
            continue
        for tangent, pair in by_tan.items():
            if tangent == 0.0 or label.endswith(NORMAL_SUFFIX):
                pair.setdefault("reference", head_on)
    return {label: dict(sorted(by_tan.items())) for label, by_tan in out.items()}


def _value(row, key, default=0.0):
    value = row.get(key)
    return default if value is None or (isinstance(value, float) and math.isnan(value)) else float(value)


def curve_table(by_tan):
    """One dict per tan(psi): e, the head-on e at the normal speed, their difference, beta, spin,
    the measured tilt, the tilt theory's e, and whether a reflected wave came back in the contact."""
    table = []
    for tangent, pair in by_tan.items():
        if "oblique" not in pair or "reference" not in pair:
            continue
        oblique, reference = pair["oblique"], pair["reference"]
        angle = math.degrees(math.atan(tangent))
        tilt = _value(oblique, "surface_tilt_at_peak_force")
        table.append({"tan_angle": tangent, "angle": angle, "speed": float(oblique["impact_velocity"]),
                      "cor": oblique["cor"], "head_on_cor": reference["cor"],
                      "excess": oblique["cor"] - reference["cor"],
                      "tangential_cor": _value(oblique, "tangential_cor", -1.0), "spin": _value(oblique, "spin"),
                      "tilt": tilt, "tilt_theory": tilted_plane_cor(angle, reference["cor"], tilt),
                      "waves_returned": int(_value(oblique, "waves_returned"))})
    return table


ABOVE_ONE = 1e-4   # e counts as above 1 past 1 + this: beyond a run's own error (its energy drift, its step's)


def first_above_one(table, margin=ABOVE_ONE):
    """tan(psi) where e first reaches 1 + margin, by linear interpolation between the two points
    around it; None if it never does."""
    level = 1.0 + margin
    for before, after in zip(table, table[1:]):
        if before["cor"] < level <= after["cor"]:
            share = (level - before["cor"]) / (after["cor"] - before["cor"])
            return before["tan_angle"] + share * (after["tan_angle"] - before["tan_angle"])
    return table[0]["tan_angle"] if table and table[0]["cor"] >= level else None


def peak(table):
    """{tan_angle, cor} of the largest e, and whether it lies inside the sampled angles (a peak
    at the last angle is only a lower bound on where it lies)."""
    if not table:
        return None
    top = max(range(len(table)), key=lambda k: table[k]["cor"])
    return {"tan_angle": table[top]["tan_angle"], "cor": table[top]["cor"], "inside": 0 < top < len(table) - 1}


AVERAGED = ("cor", "head_on_cor", "excess", "tangential_cor", "spin", "tilt", "tilt_theory")


def group_table(tables):
    """Per tan(psi) that every member has: the mean of each AVERAGED column over the members and
    its sample standard deviation (`<column>_spread`, 0 for one member), and how many members saw
    a reflected wave come back."""
    common = sorted(set.intersection(*({r["tan_angle"] for r in t} for t in tables)))
    points = []
    for tangent in common:
        members = [next(r for r in t if r["tan_angle"] == tangent) for t in tables]
        point = {"tan_angle": tangent, "angle": members[0]["angle"], "speed": members[0]["speed"]}
        for column in AVERAGED:
            values = np.array([m[column] for m in members], dtype=float)
            point[column] = float(values.mean())
            point[f"{column}_spread"] = float(values.std(ddof=1)) if len(values) > 1 else 0.0
        point["waves_returned"] = sum(m["waves_returned"] for m in members)
        points.append(point)
    return points


def groups(rows):
    """{group label: {member label: its curve_table}}: curves alike but for their seeds together."""
    out = defaultdict(dict)
    for label, by_tan in curves(rows).items():
        table = curve_table(by_tan)
        if table:
            out[SEED.sub("", label)][label] = table
    return dict(sorted(out.items()))


def oblique_summary(rows):
    summary = {"what": "normal COR e = v_n'/v_n against tan(psi), the head-on e at the same normal speed, their "
                       "difference, beta, the spin w' R/|v|, the surface's tilt under the disk at its peak force "
                       "(degrees) and the local-tilt theory's e with that tilt. A group is the curves alike but "
                       "for their network's seed: each column its mean and its spread (sample standard "
                       "deviation) over them; first_above_one and peak per seed (a peak not `inside` the "
                       "sampled angles lies at the last one). Labels ending ', fixed v_n' are the series at one "
                       "normal speed (|v| = v_n / cos psi); the others at one |v|.",
               "above_one_margin": ABOVE_ONE, "groups": {}}
    for label, members in groups(rows).items():
        points = group_table(list(members.values()))
        summary["groups"][label] = {
            "seeds": len(members), "points": points,
            "first_above_one": {m: first_above_one(t) for m, t in members.items()},
            "peak": {m: peak(t) for m, t in members.items()},
            "largest_excess": max((p["excess"] for p in points), key=abs, default=None),
            "largest_excess_spread": max((p["excess_spread"] for p in points), default=None)}
    return summary


def shared_words(labels):
    """The words every label has (NORMAL_SUFFIX aside), in the first label's order."""
    words = [label.removesuffix(NORMAL_SUFFIX).split() for label in labels]
    common = set.intersection(*(set(w) for w in words)) if words else set()
    return [w for w in words[0] if w in common] if words else []


def short_labels(labels):
    """{label: the label without the words every label shares} ('A R4 dt=0.0064 target=block
    target_stiffness=0.5' beside '... =2': 'target_stiffness=0.5'), for a legend that fits."""
    shared = set(shared_words(labels))
    return {label: " ".join(w for w in label.removesuffix(NORMAL_SUFFIX).split() if w not in shared)
            or label.removesuffix(NORMAL_SUFFIX) for label in labels}


def figure_oblique(rows, png_path):
    """Figure 12: (a) e against tan(psi) at one |v| (solid), the head-on e at the same normal speed
    (dashed), e = 1; (b) e at one normal speed (solid) and its head-on e (dashed); (c) the excess
    of e over that head-on e (solid; circles |v|, squares v_n) and the tilt theory's (dotted, its
    tilt measured); (d) beta (solid) and the spin w' R/|v| (open, right axis). A group over seeds
    is drawn as its mean with the spread as error bars."""
    from .figures import STYLE, plt, save

    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, 2, figsize=(12, 8.4))
        fig.subplots_adjust(wspace=0.38, hspace=0.32)
        (ax_total, ax_normal), (ax_excess, ax_slip) = axes
        ax_spin = ax_slip.twinx()
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        grouped = {label: (members, group_table(list(members.values()))) for label, members in groups(rows).items()}
        by_family = {}
        for label in grouped:
            by_family.setdefault(label.removesuffix(NORMAL_SUFFIX), len(by_family))
        measured = [p["excess"] for _, points in grouped.values() for p in points]
        short, shared = short_labels(list(grouped)), shared_words(list(grouped))
        for label, (members, points) in grouped.items():
            normal = label.endswith(NORMAL_SUFFIX)
            colour = colours[by_family[label.removesuffix(NORMAL_SUFFIX)] % len(colours)]
            marker = "s" if normal else "o"
            shown = short[label] + (f" ({len(members)} seeds)" if len(members) > 1 else "")
            t = [p["tan_angle"] for p in points]

            def line(ax, column, style="-", **options):
                spread = [p[f"{column}_spread"] for p in points] if len(members) > 1 else None
                ax.errorbar(t, [p[column] for p in points], yerr=spread, fmt=marker + style, color=colour, ms=4,
                            capsize=2, **options)

            ax = ax_normal if normal else ax_total
            line(ax, "cor", label=shown)
            ax.plot(t, [p["head_on_cor"] for p in points], "--", color=colour, lw=0.9)
            line(ax_excess, "excess", label=shown)
            ax_excess.plot(t, [p["tilt_theory"] - p["head_on_cor"] for p in points], ":", color=colour, lw=1.2)
            line(ax_slip, "tangential_cor")
            ax_spin.plot(t, [p["spin"] for p in points], marker + "--", color=colour, ms=3, mfc="none")
        for ax, what in ((ax_total, "one $|v|$; dashed: head-on at the same $v_n = |v|\\cos\\psi$"),
                         (ax_normal, "one normal speed $v_n$; dashed: head-on at $v_n$")):
            ax.axhline(1.0, color="k", lw=0.6)
            ax.set_xlabel(r"$\tan\psi$")
            ax.set_ylabel(r"normal COR $e = -v_n'/v_n$")
            ax.set_title(what, fontsize=9)
            ax.legend(fontsize=6)
        if measured:   # the measured excess sets the scale; the theory may leave it (said in the title)
            span = max(measured) - min(measured)
            ax_excess.set_ylim(min(measured) - 0.3 * span - 1e-3, max(measured) + 0.3 * span + 1e-3)
        ax_excess.axhline(0.0, color="k", lw=0.6)
        ax_excess.set_xlabel(r"$\tan\psi$")
        ax_excess.set_ylabel(r"$e - e_{\mathrm{head-on}}(v_n)$")
        ax_excess.set_title("what the angle adds (circles: one $|v|$, squares: one $v_n$);\ndotted: tilt theory "
                            "with the measured tilt (off the scale where it leaves it)", fontsize=8)
        ax_slip.axhline(-1.0, color="k", lw=0.6)
        ax_slip.set_xlabel(r"$\tan\psi$")
        ax_slip.set_ylabel(r"$\beta$ of the contact point (solid; $-1$: smooth)")
        ax_spin.set_ylabel(r"spin $\omega' R/|v|$ (open)")
        ax_slip.set_title("the contact point's slip and the spin", fontsize=9)
        if shared:
            fig.suptitle("every curve: " + " ".join(shared), fontsize=9)
        save(fig, png_path, rows)
