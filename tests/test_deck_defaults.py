"""The deck's `variable ... index` defaults are the constants Python uses, stated once in
diskimpact.defaults: a change on one side fails here instead of splitting the two."""

import re

import pytest

from diskimpact import defaults, units
from diskimpact.model_a.deck_files import WALL_TABLE_POINTS
from diskimpact.model_a.lammps_model import DECK, MODEL
from diskimpact.network.network_model import LATTICE_DT, LATTICE_RADIUS, LATTICE_WALL_DECAY
from diskimpact.network.start_gap import FREE_RUN_TIME, THERMAL_MARGIN
from diskimpact.scene import SHARED_FIELDS


def deck_defaults():
    found = {}
    for line in DECK.read_text().splitlines():
        match = re.match(r"variable\s+(\w+)\s+index\s+(\S+)", line)
        if match:
            found[match.group(1)] = match.group(2)
    return found


@pytest.mark.parametrize("variable, value", [
    ("dt", LATTICE_DT),
    ("a", LATTICE_WALL_DECAY),
    ("ntable", WALL_TABLE_POINTS),
    ("eps", defaults.GAP_TOLERANCE),
    ("margin", THERMAL_MARGIN),
    ("thermalise", FREE_RUN_TIME),
    ("every", SHARED_FIELDS["sample_every"][0]),
    ("maxsteps", SHARED_FIELDS["max_steps"][0]),
    ("driftmax", defaults.ENERGY_DRIFT_BOUND),
    ("T", 0.0),
])
def test_deck_default_equals_the_python_constant(variable, value):
    assert float(deck_defaults()[variable]) == pytest.approx(value, rel=1e-15)


def test_deck_wall_strength_and_springs_are_the_python_ones():
    deck = DECK.read_text()
    assert deck_defaults()["V0"] == "$(v_a/2)" and defaults.WALL_STRENGTH_RATIO == 0.5
    assert "bond_coeff" not in deck and re.search(r"bond_style\s+\$\{bonds\}\s+read_data", deck)
    assert deck_defaults()["bonds"] == "harmonic" and MODEL.knob("bond_quartic").default == 0.0
    # the springs' K = kappa/2 and r0 = d0 come with the data file
    data = (DECK.parent / "data" / f"disk_R{LATTICE_RADIUS}.data").read_text()
    assert re.search(rf"Bond Coeffs # harmonic\s+1 {units.LAMMPS_BOND_K} 1.0\s+Atoms", data)
    assert deck_defaults()["datafile"].endswith(f"disk_R{LATTICE_RADIUS}.data")
    assert deck_defaults()["wall"] == MODEL.knob("wall_form").default


def test_model_a_defaults_are_the_registry_ones():
    assert MODEL.default_dt == LATTICE_DT
    assert MODEL.knob("table_points").default == WALL_TABLE_POINTS
    assert MODEL.knob("radius").default == LATTICE_RADIUS
