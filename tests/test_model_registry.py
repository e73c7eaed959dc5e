"""The model seam: a model is one object in the registry; nothing else names it.

A tiny test-only model (a rigid disk on the exponential wall, whose COR is 1 to the
integrator's error) is registered here and run through the CLI, the record builder, the
record reader, the scene sheet and the analysis tables without touching any other file.
"""

import json
import math

import numpy as np
import pytest

from diskimpact import models
from diskimpact.analysis import summary, tables
from diskimpact.cli import main
from diskimpact.runner import run_impact
from diskimpact.record import Configuration, ImpactResult, load_record
from diskimpact.scene import Scene, SceneError
from diskimpact.sheet import build_sheet


class RigidDisk(models.Model):
    """A rigid disk (R = 1, M = pi) falling on V0 exp(-a y) at its lowest point; velocity Verlet."""

    name = "RIGID"
    label = "rigid disk"
    role = "rigid"
    description = "test-only: a rigid disk on the exponential wall"
    default_dt = 1e-4
    default_wall_decay = 500.0
    knobs = (models.Knob("mass", math.pi, "rho R^2", "disk mass", minimum=1e-3, maximum=1e3),)

    def run(self, scene, verbose=False):
        a, v0, mass, dt = scene.wall_decay, scene.wall_strength, scene.mass, scene.dt
        stop = scene.gap_tolerance * 0.5 * mass * scene.impact_velocity**2
        y = math.log(v0 / stop) / a
        p = -mass * scene.impact_velocity

        def force(height):
            return a * v0 * math.exp(-a * height)

        def energy(height, momentum):
            return momentum**2 / (2 * mass) + v0 * math.exp(-a * height)

        e0, samples, steps = energy(y, p), [], 0
        while not (p > 0 and v0 * math.exp(-a * y) <= stop):
            p += 0.5 * dt * force(y)
            y += dt * p / mass
            p += 0.5 * dt * force(y)
            steps += 1
            samples.append((steps * dt, y, p, force(y), energy(y, p) / e0 - 1))
        t, height, momentum, push, drift = map(np.array, zip(*samples))
        ring = np.stack([np.cos(np.linspace(0, 2 * np.pi, 12)), np.sin(np.linspace(0, 2 * np.pi, 12))], 1)
        return ImpactResult(
            cor=p / (mass * scene.impact_velocity), contact_time=float(t[-1]),
            max_compression=float(-height.min()), max_force=float(push.max()),
            energy_drift=float(drift[-1]), energy_drift_max=float(np.abs(drift).max()), steps=steps,
            series={"time": t, "compression": -height, "indentation": 0 * t, "rim_gap": height,
                    "force": push, "velocity": momentum / (mass * scene.impact_velocity), "energy": drift},
            configuration=Configuration(ring, ring + [0.0, float(y)]),
            settings={"temperature_points": 1}, results={"lowest_height": float(height.min())},
            units={"lowest_height": "R"})


@pytest.fixture
def rigid():
    model = models.register(RigidDisk())
    yield model
    models.unregister(model.name)


def test_registered_model_runs_through_the_cli_and_the_record(rigid, tmp_path, capsys):
    out = tmp_path / "rigid.json"
    assert main(["impact", "--model", "RIGID", "--velocity", "0.1", "--mass", "2.0",
                 "--tag", "study=seam", "--out", str(out)]) == 0
    printed = json.loads(capsys.readouterr().out)
    record = load_record(out)
    assert printed["cor"] == record.cor == pytest.approx(1.0, abs=1e-6)
    assert record.params["mass"] == 2.0 and record.param_units["mass"] == "rho R^2"
    assert record.tags == {"study": "seam"}
    assert record.results == {"lowest_height": pytest.approx(record.results["lowest_height"])}
    series = np.load(tmp_path / record.outputs["series"])
    assert set(series.files) >= {"time", "force", "energy", "final_positions", "triangles"}
    assert (tmp_path / record.outputs["final_data"]).read_text().startswith("LAMMPS data file")


def test_registered_model_is_listed_with_its_knobs(rigid, capsys):
    assert main(["models"]) == 0
    listing = capsys.readouterr().out
    assert "RIGID: rigid disk" in listing and "mass" in listing and "rho R^2" in listing


def test_registered_model_refuses_other_models_knobs(rigid, capsys):
    assert main(["impact", "--model", "RIGID", "--velocity", "0.1", "--radius", "20"]) == 2
    assert "model RIGID has no setting 'radius'" in capsys.readouterr().err
    with pytest.raises(SceneError, match="mass"):
        Scene(model="RIGID", impact_velocity=0.1, mass=-1.0)


def test_registered_model_goes_into_tables_and_summaries(rigid, tmp_path):
    paths = []
    for v in (0.05, 0.1):
        path = tmp_path / f"v{v}.json"
        run_impact(Scene(model="RIGID", impact_velocity=v), out=path)
        paths.append(path)
    results = tables.RecordTable(paths).run().results
    rows = results["rows"]
    assert [r["curve"] for r in rows] == ["RIGID", "RIGID"]
    assert "lowest_height" in results["columns"] and "mass" in results["columns"]
    cor = summary.cor_summary(rows)
    assert cor["cor"]["RIGID"][0.1] == pytest.approx(1.0, abs=1e-6)


def test_the_analysis_compares_a_new_model_by_its_role(tmp_path):
    """Registered as the continuum, the rigid disk is what the lattice curve is compared with: no
    analysis names a model."""
    class RigidContinuum(RigidDisk):
        name = "RIGIDC"
        role = "continuum"

    models.register(RigidContinuum())
    try:
        paths = []
        for v in (0.1, 0.2):
            paths.append(tmp_path / f"v{v}.json")
            run_impact(Scene(model="RIGIDC", impact_velocity=v), out=paths[-1])
        rows = tables.RecordTable(paths).run().results["rows"]
        lattice = [dict(r, model="A", curve="A R20", radius=20, cor=0.9) for r in rows]
        result = summary.cor_summary(rows + lattice)
        assert result["lattice_continuum_compared"] == ["A R20", "RIGIDC"]
        assert result["lattice_minus_continuum"][0.2] == pytest.approx(-0.1, abs=1e-5)
    finally:
        models.unregister("RIGIDC")


def test_registered_model_enters_the_scene_sheet(rigid):
    profile = {"cor_vs_velocity": {"velocities": [0.1], "models": [{"model": "RIGID", "mass": [1.0, 2.0]}]},
               "force_vs_compression": {"velocities": [0.1], "models": []},
               "contact_time": {"velocities": [0.1], "models": []},
               "temperature_sweep": {"temperatures": [0.01], "velocities": [0.1], "low_velocities": [0.1],
                                     "samples": 2, "models": [],
                                     "deformed_example": {"model": "RIGID", "velocity": 0.1}},
               "a_vs_b": {"velocities": [0.1], "series": []}}
    rows = build_sheet(profile).select("cor_vs_velocity")
    assert [r.name for r in rows] == ["RIGID_mass1_T0_v0.1_s1", "RIGID_mass2_T0_v0.1_s1"]
    assert rows[1].job()["scene"]["mass"] == 2.0


def test_unknown_model_names_the_registered_ones():
    with pytest.raises(SceneError, match="model must be one of A, B"):
        Scene(model="C", impact_velocity=0.1)


@pytest.mark.parametrize("name", ["dt", "velocity", "seed", "spec", "not a name"])
def test_register_refuses_a_knob_named_like_a_shared_field(name):
    class Clash(RigidDisk):
        knobs = (models.Knob(name, 1.0, "1", "clashes"),)

    with pytest.raises(TypeError, match="reserved"):
        models.register(Clash())


def test_register_refuses_a_knob_of_another_type_under_a_shared_name():
    class Clash(RigidDisk):
        name = "CLASH"
        knobs = (models.Knob("modes", "many", "", "a string where model B has an int", str),)

    models.get("B")
    with pytest.raises(TypeError, match="modes"):
        models.register(Clash())


def test_scene_pickles_and_copies_and_its_knobs_are_read_only():
    import copy
    import pickle

    scene = Scene(model="A", impact_velocity=0.1, radius=6, wall_decay=25)
    assert pickle.loads(pickle.dumps(scene)) == scene == copy.deepcopy(scene)
    assert scene.wall_decay == 25.0 and isinstance(scene.wall_decay, float)
    with pytest.raises(TypeError):
        scene.knobs["radius"] = 9
    with pytest.raises(AttributeError):
        scene.radius = 9


def test_curve_label_tells_apart_settings_away_from_the_default():
    spec = models.get("A")
    base = Scene(model="A", impact_velocity=0.1).to_dict()
    assert spec.curve_label(base) == "A R20"
    assert spec.curve_label(base | {"wall_form": "lepton", "dt": 3.2e-3}) == "A R20 dt=0.0032 wall_form=lepton"
