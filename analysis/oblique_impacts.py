"""Figure 12 and its numbers: oblique impacts against tan(psi) (the `oblique` study's table), each
curve's normal COR beside the head-on COR at the same normal speed (role reference), the excess
of one over the other, beta and the spin, and the local-tilt theory (diskimpact.oblique) with the
tilt each run measured under the disk at its peak force, not fitted. Curves are the table's
`curve` column; no model is named."""

from collections import defaultdict
import math

from diskimpact.oblique import tilted_plane_cor


def curves(rows):
    """{curve: {tan: {oblique: row, reference: row}}}; tan = 0's oblique run is its own reference."""
    out = defaultdict(lambda: defaultdict(dict))
    for row in rows:
        tangent = float(row["tag_tan_angle"])
        out[row["curve"]][tangent][row["tag_role"]] = row
    for by_tan in out.values():
        if 0.0 in by_tan and "oblique" in by_tan[0.0]:
            by_tan[0.0].setdefault("reference", by_tan[0.0]["oblique"])
    return {curve: dict(sorted(by_tan.items())) for curve, by_tan in out.items()}


def _value(row, key, default=0.0):
    value = row.get(key)
    return default if value is None or (isinstance(value, float) and math.isnan(value)) else float(value)


def curve_table(by_tan):
    """One dict per tan(psi): e, the head-on e at the normal speed, their difference, beta, spin,
    the measured tilt and the tilt theory's e."""
    table = []
    for tangent, pair in by_tan.items():
        if "oblique" not in pair or "reference" not in pair:
            continue
        oblique, reference = pair["oblique"], pair["reference"]
        angle = math.degrees(math.atan(tangent))
        tilt = _value(oblique, "surface_tilt_at_peak_force")
        table.append({"tan_angle": tangent, "angle": angle, "cor": oblique["cor"], "head_on_cor": reference["cor"],
                      "excess": oblique["cor"] - reference["cor"],
                      "tangential_cor": _value(oblique, "tangential_cor", -1.0), "spin": _value(oblique, "spin"),
                      "tilt": tilt, "tilt_theory": tilted_plane_cor(angle, reference["cor"], tilt)})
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


def oblique_summary(rows):
    summary = {"what": "normal COR e = v_n'/v_n against tan(psi) at the study's |v|, the head-on e at the same "
                       "normal speed, their difference, beta, the spin w' R/|v|, the surface's tilt under the disk at "
                       "its peak force (degrees) and the local-tilt theory's e with that tilt; one network each",
               "curves": {}}
    for curve, by_tan in curves(rows).items():
        table = curve_table(by_tan)
        peak = max(table, key=lambda r: r["cor"]) if table else None
        summary["curves"][curve] = {"points": table, "first_above_one": first_above_one(table),
                                    "peak": None if peak is None else {"tan_angle": peak["tan_angle"], "cor": peak["cor"]},
                                    "largest_excess": max((r["excess"] for r in table), key=abs, default=None)}
    return summary


def figure_oblique(rows, png_path):
    """Figure 12: (a) e against tan(psi) per curve (solid), the head-on e at the same normal speed
    (dashed), e = 1; (b) the excess of e over that head-on e (solid) and the tilt theory's (dotted,
    its tilt measured); (c) beta (solid) and the spin w' R/|v| (open, right axis)."""
    from .figures import STYLE, plt, save

    with plt.rc_context(STYLE):
        fig, (ax, ax_excess, ax_slip) = plt.subplots(1, 3, figsize=(15, 4.4))
        fig.subplots_adjust(wspace=0.4)
        ax_spin = ax_slip.twinx()
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, (curve, by_tan) in enumerate(sorted(curves(rows).items())):
            table = curve_table(by_tan)
            if not table:
                continue
            colour = colours[k % len(colours)]
            t = [r["tan_angle"] for r in table]
            ax.plot(t, [r["cor"] for r in table], "o-", color=colour, ms=4, label=curve)
            ax.plot(t, [r["head_on_cor"] for r in table], "--", color=colour, lw=0.9)
            ax_excess.plot(t, [r["excess"] for r in table], "o-", color=colour, ms=4, label=curve)
            ax_excess.plot(t, [r["tilt_theory"] - r["head_on_cor"] for r in table], ":", color=colour, lw=1.2)
            ax_slip.plot(t, [r["tangential_cor"] for r in table], "o-", color=colour, ms=4, label=curve)
            ax_spin.plot(t, [r["spin"] for r in table], "s--", color=colour, ms=3, mfc="none")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.set_xlabel(r"$\tan\psi$")
        ax.set_ylabel(r"normal COR $e = -v_n'/v_n$")
        ax.set_title("solid: oblique at $|v|$; dashed: head-on at the same $v_n$", fontsize=9)
        ax.legend(fontsize=6)
        ax_excess.axhline(0.0, color="k", lw=0.6)
        ax_excess.set_xlabel(r"$\tan\psi$")
        ax_excess.set_ylabel(r"$e - e_{\mathrm{head-on}}(v_n)$")
        ax_excess.set_title("what the angle adds; dotted: tilt theory with the measured tilt", fontsize=9)
        ax_slip.axhline(-1.0, color="k", lw=0.6)
        ax_slip.set_xlabel(r"$\tan\psi$")
        ax_slip.set_ylabel(r"$\beta$ of the contact point (solid; $-1$: smooth)")
        ax_spin.set_ylabel(r"spin $\omega' R/|v|$ (open)")
        ax_slip.set_title("the contact point's slip and the spin", fontsize=9)
        save(fig, png_path, rows)
