"""Model A: cost against accuracy for each knob, and where the integration breaks.

    .venv/bin/python benchmarks/speed_accuracy.py   # -> results/bench/speed_accuracy_A.{json,png}

Knobs, each against a converged reference at R = 20, T = 0:
- time step dt (reference dt = 0.1 x paper), velocity Verlet; an RK4 step would cost four
  force evaluations where Verlet costs one;
- wall table points (reference: the exact exponential, fix wall/lepton);
- stability: the largest dt that still finishes, by bisection, at each impact velocity.
"""

import json
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from diskimpact.errors import ContactNotOverError, InstabilityError  # noqa: E402
from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

OUT = Path("results/bench")
PAPER_DT = 1.6e-3


def scene(**changes):
    return Scene(**({"model": "A", "radius": 20, "impact_velocity": 0.1} | changes))


def errors(record, reference):
    return {
        "cor_error": abs(record.cor - reference.cor),
        "contact_time_error": abs(record.contact_time / reference.contact_time - 1),
        "energy_drift_max": record.energy_drift_max,
        "wall_seconds": record.wall_seconds,
        "steps": record.steps,
        "cor": record.cor,
    }


def time_step_study(velocity):
    reference = run_impact(scene(impact_velocity=velocity, dt=PAPER_DT / 10))
    rows = []
    for factor in (0.25, 0.5, 1, 2, 4, 8):
        record = run_impact(scene(impact_velocity=velocity, dt=PAPER_DT * factor))
        rows.append({"dt": PAPER_DT * factor} | errors(record, reference))
    return {"impact_velocity": velocity, "reference_dt": PAPER_DT / 10, "reference_cor": reference.cor,
            "rows": rows}


def table_study(velocity):
    reference = run_impact(scene(impact_velocity=velocity, wall_form="lepton"))
    rows = []
    for points in (251, 501, 1001, 2001, 8001):
        record = run_impact(scene(impact_velocity=velocity, table_points=points))
        rows.append({"table_points": points} | errors(record, reference))
    return {"impact_velocity": velocity, "reference": "fix wall/lepton",
            "reference_wall_seconds": reference.wall_seconds, "rows": rows}


def largest_stable_dt(velocity, low=PAPER_DT, high=0.2, steps=7):
    """Bisect (in ln dt) between a dt that finishes and one that does not."""
    for _ in range(steps):
        middle = (low * high) ** 0.5
        try:
            run_impact(Scene(model="A", radius=10, impact_velocity=velocity, dt=middle,
                             max_steps=int(2000 / middle) + 10))
            low = middle
        except (InstabilityError, ContactNotOverError):
            high = middle
    return {"impact_velocity": velocity, "largest_stable_dt": low, "smallest_failing_dt": high}


def plot(report, path):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for study in report["time_step"]:
        rows = study["rows"]
        axes[0].loglog([r["wall_seconds"] for r in rows], [max(r["cor_error"], 1e-12) for r in rows], "o-",
                       label=f"v = {study['impact_velocity']} c")
        for r in rows:
            axes[0].annotate(f"{r['dt'] / PAPER_DT:g}x", (r["wall_seconds"], max(r["cor_error"], 1e-12)),
                             fontsize=7)
    axes[0].set_xlabel("wall seconds per impact (R = 20)")
    axes[0].set_ylabel("|COR - COR(dt/10)|")
    axes[0].set_title("time step (labels: dt / paper dt)")
    axes[0].legend()
    for study in report["wall_table"]:
        rows = study["rows"]
        axes[1].loglog([r["table_points"] for r in rows], [max(r["cor_error"], 1e-12) for r in rows], "o-",
                       label=f"COR, v = {study['impact_velocity']} c")
        axes[1].loglog([r["table_points"] for r in rows], [r["energy_drift_max"] for r in rows], "s--",
                       label=f"max |dE|/E0, v = {study['impact_velocity']} c")
    axes[1].set_xlabel("wall table points on [0, 1] d0")
    axes[1].set_ylabel("error against fix wall/lepton")
    axes[1].set_title("wall table resolution")
    axes[1].legend(fontsize=8)
    stability = report["stability"]
    axes[2].semilogx([s["impact_velocity"] for s in stability], [s["largest_stable_dt"] for s in stability], "o-")
    axes[2].axhline(PAPER_DT, color="k", ls=":", label="paper dt")
    axes[2].set_xlabel("impact velocity v/c")
    axes[2].set_ylabel("largest dt that finishes (R = 10)")
    axes[2].set_yscale("log")
    axes[2].set_title("stability of velocity Verlet")
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    report = {
        "time_step": [time_step_study(v) for v in (0.01, 0.1, 0.2)],
        "wall_table": [table_study(v) for v in (0.01, 0.1)],
        "stability": [largest_stable_dt(v) for v in (0.01, 0.03, 0.1, 0.2, 0.3)],
        "versions": software_versions(),
        "commit": git_commit(),
    }
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "speed_accuracy_A.json").write_text(json.dumps(report, indent=2) + "\n")
    plot(report, OUT / "speed_accuracy_A.png")
    for study in report["time_step"]:
        for r in study["rows"]:
            print(f"v={study['impact_velocity']} dt={r['dt']:.2e}: dCOR={r['cor_error']:.2e} "
                  f"dtau={r['contact_time_error']:.2e} dE={r['energy_drift_max']:.1e} {r['wall_seconds']:.2f}s")
    for study in report["wall_table"]:
        for r in study["rows"]:
            print(f"v={study['impact_velocity']} N={r['table_points']}: dCOR={r['cor_error']:.2e} "
                  f"dE={r['energy_drift_max']:.1e} {r['wall_seconds']:.2f}s")
    print(report["stability"])


if __name__ == "__main__":
    main()
