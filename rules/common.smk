# Profile resolution and the path of every record; no physics here.
import sys

if config["profile"] not in config["profiles"]:
    raise ValueError(f"config: profile {config['profile']!r} is not one of {sorted(config['profiles'])}")
PROFILE = config["profiles"][config["profile"]]
OUT = config.get("results") or PROFILE["results"]

# Every job calls the package through the Python that runs Snakemake, so nothing depends on PATH.
PYTHON = sys.executable
DISKIMPACT = f"{PYTHON} -m diskimpact.cli"
# An edited deck reruns the model A impacts; an edited package does not (use -R RULE then).
DECK = "lammps_inputs/impact_A.lmp"
ANALYSIS = f"{PYTHON} -m diskimpact.analysis"
# One run per core: numerical libraries must not start threads of their own.
shell.prefix("export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1; ")

wildcard_constraints:
    velocity=r"[0-9.e+-]+",
    temperature=r"[0-9.e+-]+",
    radius=r"\d+",
    modes=r"\d+",
    seed=r"\d+",


def fmt(number):
    """How a number appears in a path: 0.1 -> '0.1', 1e-05 -> '1e-05' (15 significant digits)."""
    return f"{number:.15g}"


def model_a_record(radius, velocity, temperature=0, seed=1):
    return f"{OUT}/runs/A/R{radius}/T{fmt(temperature)}/v{fmt(velocity)}_s{seed}.json"


def model_b_record(modes, velocity, temperature=0, seed=1):
    return f"{OUT}/runs/B/N{modes}/T{fmt(temperature)}/v{fmt(velocity)}_s{seed}.json"


COR = PROFILE["cor_vs_velocity"]
FORCE = PROFILE["force_vs_compression"]
CONTACT = PROFILE["contact_time"]

COR_RECORDS = [model_a_record(COR["model_a_radius"], v) for v in COR["velocities"]] + [
    model_b_record(n, v) for n in COR["model_b_modes"] for v in COR["velocities"]
]
FORCE_RECORDS = [model_b_record(FORCE["model_b_modes"], v) for v in FORCE["velocities"]]
CONTACT_RECORDS = [
    f"{OUT}/runs/A_dt{fmt(CONTACT['dt'])}/R{r}/T0/v{fmt(v)}_s1.json"
    for r in CONTACT["radii"] for v in CONTACT["velocities"]
]

# Finite temperature (figures 4-6): sample s of (T, v) is seed s; a job runs all samples of one (T, v).
SWEEP = PROFILE["temperature_sweep"]
SEEDS = list(range(1, SWEEP["samples"] + 1))
SWEEP_VELOCITIES = sorted(set(SWEEP["velocities"]) | set(SWEEP["low_velocities"]))


def sweep_records(model, size, temperature, velocity):
    folder = f"{OUT}/runs/{model}_sweep/{'R' if model == 'A' else 'N'}{size}/T{fmt(temperature)}/v{fmt(velocity)}"
    return [f"{folder}/s{seed}.json" for seed in SEEDS]


SWEEP_RECORDS = [
    path
    for model, size in (("A", SWEEP["model_a_radius"]), ("B", SWEEP["model_b_modes"]))
    for t in SWEEP["temperatures"]
    for v in SWEEP_VELOCITIES
    for path in sweep_records(model, size, t, v)
]
SWEEP_REFERENCE = [model_a_record(SWEEP["model_a_radius"], v) for v in SWEEP_VELOCITIES] + [
    model_b_record(SWEEP["model_b_modes"], v) for v in SWEEP_VELOCITIES
]
EXAMPLE = SWEEP["deformed_example"]
DEFORMED_EXAMPLE = model_a_record(SWEEP["model_a_radius"], EXAMPLE["velocity"],
                                  EXAMPLE["temperature"], EXAMPLE["seed"])

# Figure 1's models side by side, one knob at a time (T = 0, seed 1).
AVB = PROFILE["a_vs_b"]


def model_a_variant(knob, value, velocity):
    return f"{OUT}/runs/A_variants/{knob}{fmt(value)}/R{COR['model_a_radius']}/v{fmt(velocity)}.json"


def model_b_variant(wall_decay, velocity):
    return f"{OUT}/runs/B_variants/a{fmt(wall_decay)}/N{AVB['model_b_modes']}/v{fmt(velocity)}.json"


AVB_RECORDS = (
    [model_a_record(r, v) for r in sorted(set(AVB["model_a_radii"]) | {COR["model_a_radius"]})
     for v in AVB["velocities"]]
    + [model_a_variant("a", a, v) for a in AVB["model_a_wall_decays"] for v in AVB["velocities"]]
    + [model_a_variant("rot", t, v) for t in AVB["model_a_lattice_angles"] for v in AVB["velocities"]]
    + [model_b_variant(a, v) for a in AVB["model_b_wall_decays"] for v in AVB["velocities"]]
    + [model_b_record(AVB["model_b_modes"], v) for v in AVB["velocities"]]
)

FIGURE_NAMES = ["fig1_cor_vs_velocity", "fig2_force_vs_compression", "fig3_contact_time",
                "fig4_cor_vs_scaled_velocity", "fig5_critical_velocity", "fig6_deformed_disk",
                "fig7_a_vs_b"]
FIGURES = [f"{OUT}/figures/{name}.{ext}" for name in FIGURE_NAMES for ext in ("png", "pdf")]
