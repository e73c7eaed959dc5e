"""Oblique impacts on the rigid wall (the shared scene field `angle`): the flat wall is smooth and
pushes along its normal by a point's height alone, so at the same normal speed the normal COR and
the contact time do not depend on the angle, the disk keeps its velocity along the wall and
leaves without spin (model B by construction, models A and L integrating the motion along it)."""

import math

import pytest

from diskimpact.cli import main
from diskimpact.oblique import UNITS
from diskimpact.scene import MIN_VELOCITY, Scene, SceneError

NORMAL = 0.05
ANGLES = (30.0, math.degrees(math.atan(10.0)))   # tan(psi) = 10: Kuninaka and Hayakawa's largest
MODELS = {"A": dict(radius=6, dt=3.2e-3), "L": dict(radius=6, dt=3.2e-3), "B": dict(modes=100),
          "A random": dict(model="A", radius=6, dt=3.2e-3, lattice="random", network_seed=2)}


def _run(name, angle):
    fields = dict(MODELS[name])
    model = fields.pop("model", name)
    scene = Scene(model=model, impact_velocity=NORMAL / math.cos(math.radians(angle)), angle=angle, **fields)
    return scene, scene.spec.run(scene)


@pytest.mark.parametrize("name", ["A", "L", "B"])
def test_on_the_rigid_wall_the_angle_changes_nothing_at_the_same_normal_speed(name):
    _, head_on = _run(name, 0.0)
    assert not set(UNITS) & set(head_on.results)            # a head-on record is as it was
    for angle in ANGLES:
        scene, oblique = _run(name, angle)
        assert oblique.cor == pytest.approx(head_on.cor, abs=1e-6)
        assert oblique.contact_time == pytest.approx(head_on.contact_time, abs=1e-6)
        assert oblique.results["tangential_after"] == pytest.approx(1.0, abs=1e-6)
        assert oblique.results["tangential_cor"] == pytest.approx(-1.0, abs=1e-6)   # smooth: the slip kept
        assert abs(oblique.results["spin"]) < 1e-6
        rebound = math.degrees(math.atan(scene.tangential_velocity / (oblique.cor * scene.normal_velocity)))
        assert oblique.results["rebound_angle"] == pytest.approx(rebound, abs=1e-6)
        assert oblique.units["spin"] == "|v| / R"


def test_a_random_network_on_the_rigid_wall_spins_a_little_and_keeps_its_slip():
    """Without a mirror axis the wall's push has a torque about the centre of mass, head-on as
    well: the disk leaves with a small spin, the same at every angle (the push depends on heights
    alone: w' R = 0.0016 c at v_n = 0.05 c, network 2, R = 6); the centre's velocity along the
    wall is kept."""
    _, head_on = _run("A random", 0.0)
    spins = []
    for angle in ANGLES:
        scene, oblique = _run("A random", angle)
        assert oblique.cor == pytest.approx(head_on.cor, abs=1e-6)
        assert oblique.results["tangential_after"] == pytest.approx(1.0, abs=1e-6)
        spins.append(oblique.results["spin"] * scene.impact_velocity)   # w' R, the same at every angle
    assert spins[0] == pytest.approx(spins[1], abs=1e-8) and 0 < abs(spins[0]) < 0.1 * NORMAL   # 0.0016 c here


@pytest.mark.parametrize("angle, message", [
    (90.0, r"angle must be a number in \[0, 90\) degrees"),
    (-1.0, r"angle must be a number in \[0, 90\) degrees"),
    (float("nan"), r"angle must be a number in \[0, 90\) degrees"),
    (89.9999999, "the normal speed"),
])
def test_an_angle_outside_0_90_or_a_vanishing_normal_speed_is_refused(angle, message):
    with pytest.raises(SceneError, match=message):
        Scene(model="A", impact_velocity=0.1, angle=angle)


def test_the_command_line_takes_angle_and_refuses_90_with_one_line(tmp_path, capsys):
    assert main(["impact", "--model", "B", "--modes", "100", "--velocity", "0.1", "--angle", "90",
                 "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "angle must be" in err[0]
    assert list(tmp_path.iterdir()) == []
    assert MIN_VELOCITY > 0
