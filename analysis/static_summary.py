"""The static contact law's table (diskimpact.static_law) -> what the ledger quotes."""

from collections import defaultdict

from diskimpact import models
from diskimpact.static_law import GERL_ZIPPELIUS_CONSTANT, HERTZ_CONSTANT

HERTZ, GERL_ZIPPELIUS = "deviation_hertz", "deviation_gerl_zippelius"


def static_summary(rows):
    """Per model and radius: the largest |h / h_law - 1| of each law, both at the largest load,
    the log constant there; per radius: the lattice's h over the linearised lattice's (the springs'
    nonlinearity)."""
    by_run = defaultdict(list)
    for row in rows:
        by_run[(row["model"], int(row["radius"]))].append(row)
    runs = {}
    for (model, radius), run in sorted(by_run.items()):
        run.sort(key=lambda r: r["load"])
        top = run[-1]
        runs[f"{model} R{radius}"] = {
            "model": model, "radius": radius, "loads": [run[0]["load"], top["load"]],
            "largest_deviation_hertz": max((r[HERTZ] for r in run), key=abs),
            "largest_deviation_gerl_zippelius": max((r[GERL_ZIPPELIUS] for r in run), key=abs),
            "at_largest_load": {"deviation_hertz": top[HERTZ], "deviation_gerl_zippelius": top[GERL_ZIPPELIUS],
                                "log_constant": top["log_constant"], "contact_sites": top["contact_sites"],
                                "contact_width": top["contact_width"], "facet_width": top["facet_width"],
                                "hertz_contact_width": top["hertz_contact_width"]},
            "closer": ("gerl_zippelius" if all(abs(r[GERL_ZIPPELIUS]) <= abs(r[HERTZ]) for r in run)
                       else "hertz" if all(abs(r[HERTZ]) <= abs(r[GERL_ZIPPELIUS]) for r in run) else "neither always"),
        }
    nonlinearity = {}
    role = {model: models.get(model).role for model, _ in by_run}
    linearised = {radius: run for (model, radius), run in by_run.items() if role[model] == "linearised"}
    for (model, radius), run in by_run.items():
        if role[model] == "lattice" and radius in linearised:
            linear = {r["load"]: r["compression"] for r in linearised[radius]}
            ratios = [r["compression"] / linear[r["load"]] - 1 for r in run if r["load"] in linear]
            if ratios:
                nonlinearity[f"R{radius}"] = {"largest_relative_difference_lattice_minus_linearised": max(ratios, key=abs)}
    return {"runs": runs, "nonlinearity": nonlinearity,
            "constants": {"hertz": HERTZ_CONSTANT, "gerl_zippelius": GERL_ZIPPELIUS_CONSTANT}}
