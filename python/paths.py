"""Where things are, each written once: the files the package ships (the LAMMPS decks and data,
the schemas), the calibration table --tolerance reads by default, and the layout of a results
folder, which the workflow's rules (rules/common.smk) and the package share.

The decks and schemas are package data (`diskimpact.decks` is lammps_inputs/, `diskimpact.schemas`
is schemas/), so an installed package finds them without a checkout.
"""

from importlib import resources
from pathlib import Path

# The table `snakemake calibrate` makes and --tolerance reads, relative to the project root
# (config.yaml's calibration.table, when it sets none).
CALIBRATION_TABLE = "results/calibration/calibration.csv"

# A results folder: one impact writes RUN + each suffix; a sample group one SAMPLE per seed.
RUN = "{out}/runs/{study}/{name}"
SAMPLE = "{out}/runs/{study}/{name}/s{seed}"
IMPACT_FILES = {"record": ".json", "series": ".npz", "final": ".final.data"}
# The paper's figures by number, as files under {out}/figures/ (PNG and PDF).
FIGURES = {1: "fig1_cor_vs_velocity", 2: "fig2_force_vs_compression", 3: "fig3_contact_time",
           4: "fig4_cor_vs_scaled_velocity", 5: "fig5_critical_velocity", 6: "fig6_deformed_disk",
           7: "fig7_a_vs_b"}
# Figures beyond the paper (the workflow's `extended` target), numbered after the paper's and the calibration's.
EXTENDED_FIGURES = {10: "fig10_random_network", 11: "fig11_smooth_static", 12: "fig12_oblique"}
FIGURE_FORMATS = ("png", "pdf")
# What `snakemake calibrate` draws and tabulates beside the calibration table.
CALIBRATION_OUTPUTS = ("fig8_pareto.png", "fig8_pareto.pdf", "fig9_stability.png", "fig9_stability.pdf",
                       "stability.csv", "speedup.csv", "paired.csv")


def deck(name):
    """A deck or data file of lammps_inputs/ (impact_A.lmp, static_A.lmp, data/wall.table)."""
    return Path(str(resources.files("diskimpact.decks").joinpath(name)))


def schema(name):
    """A schema of schemas/ (config.schema.yaml, record.schema.json)."""
    return Path(str(resources.files("diskimpact.schemas").joinpath(name)))


def checkout_root():
    """The project checkout the package runs from (an editable install), or None (installed)."""
    root = Path(__file__).resolve().parents[1]
    return root if (root / "Snakefile").is_file() and (root / "rules").is_dir() else None


def default_calibration_table():
    """CALIBRATION_TABLE in the checkout the package runs from, else in the working folder."""
    return (checkout_root() or Path.cwd()) / CALIBRATION_TABLE


def path_number(number):
    """How a number appears in a path: 0.1 -> '0.1', 1e-05 -> '1e-05' (15 significant digits)."""
    return f"{number:.15g}" if isinstance(number, (int, float)) else str(number)


def figure_files(out, number):
    """The files of figure `number` under the results folder `out`, PNG first."""
    return [f"{out}/figures/{(FIGURES | EXTENDED_FIGURES)[number]}.{ext}" for ext in FIGURE_FORMATS]
