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


def test_the_tilted_plane_cor_is_e0_untilted_and_rises_linearly_in_tan_psi():
    from diskimpact.oblique import tilted_plane_cor

    assert tilted_plane_cor(60.0, 0.8, 0.0) == pytest.approx(0.8, rel=1e-14)
    assert tilted_plane_cor(0.0, 0.8, 1.0) == pytest.approx(0.8, abs=1e-3)   # head-on: a second-order change
    phi = math.radians(0.01)
    for psi in (20.0, 60.0, 80.0):
        linear = 0.8 + 1.8 * phi * math.tan(math.radians(psi))
        assert tilted_plane_cor(psi, 0.8, 0.01) == pytest.approx(linear, abs=1e-7)
    # above 1 once phi tan(psi) > (1 - e0) / (1 + e0): at e0 = 0.9, phi = 1 degree, from tan(psi) = 3.0
    assert tilted_plane_cor(math.degrees(math.atan(2.9)), 0.9, 1.0) < 1 < tilted_plane_cor(math.degrees(math.atan(3.1)), 0.9, 1.0)
    # an energy check: a tilted plane that keeps |v| (e0 = 1) returns |v|
    psi, phi = math.radians(50.0), math.radians(3.0)
    e = tilted_plane_cor(50.0, 1.0, 3.0)
    tangential = math.sin(psi - phi) * math.cos(phi) - math.cos(psi - phi) * math.sin(phi)
    assert (e * math.cos(psi)) ** 2 + tangential ** 2 == pytest.approx(1.0, rel=1e-12)


def test_the_oblique_study_pairs_each_angle_with_the_head_on_impact_at_its_normal_speed():
    from diskimpact.sheet import build_sheet
    import yaml
    from pathlib import Path

    profile = yaml.safe_load((Path(__file__).parents[1] / "config.yaml").read_text())["profiles"]["quick"]
    rows = build_sheet(profile).select("oblique")
    oblique = [r for r in rows if r.tags["role"] == "oblique" and r.tags["speed"] == "total"]
    reference = [r for r in rows if r.tags["role"] == "reference"]
    assert len(oblique) == 2 * len(profile["oblique"]["tan_angles"]) and len(reference) == len(oblique) - 2
    for row in reference:
        twin = next(r for r in oblique if r.tags["tan_angle"] == row.tags["tan_angle"]
                    and r.fields["target"] == row.fields["target"])
        assert row.scene().impact_velocity == pytest.approx(twin.scene().normal_velocity, rel=1e-15)
        assert row.scene().angle == 0 and math.tan(math.radians(twin.scene().angle)) == pytest.approx(row.tags["tan_angle"])


def test_the_summary_reads_e_above_one_only_past_the_runs_own_error():
    from analysis_rows import oblique_rows
    from diskimpact.analysis.oblique_impacts import first_above_one, oblique_summary

    summary = oblique_summary(oblique_rows([0.0, 1.0, 2.0], [0.90, 0.99, 1.01], [0.90, 0.95, 0.97]))
    (curve,) = summary["groups"].values()
    assert [p["excess"] for p in curve["points"]] == pytest.approx([0.0, 0.04, 0.04])
    assert curve["first_above_one"] == {"A R4 target=block": pytest.approx(1.0 + (1.0001 - 0.99) / 0.02)}
    assert curve["peak"] == {"A R4 target=block": {"tan_angle": 2.0, "cor": 1.01, "inside": False}}
    assert first_above_one([{"tan_angle": 0.0, "cor": 0.99}, {"tan_angle": 3.0, "cor": 1.0 + 4.5e-9}]) is None


def test_a_normal_speed_series_shares_its_head_on_run_and_seeds_make_one_group_with_a_spread():
    from analysis_rows import oblique_rows
    from diskimpact.analysis.oblique_impacts import NORMAL_SUFFIX, oblique_summary

    rows = []
    for seed, shift in ((1, 0.0), (2, 0.02)):
        curve = "A R4 target_lattice=random" + ("" if seed == 1 else f" target_seed={seed}")
        rows += oblique_rows([0.0, 1.0], [0.90 + shift, 0.95 + shift], [0.0, 0.93], curve)
    normal = [r | {"tag_speed": "normal"} for r in oblique_rows([0.0, 2.0, 5.0], [0.8, 0.85, 0.82], [0, 0, 0])
              if r["tag_role"] == "oblique"]
    summary = oblique_summary(rows + normal)["groups"]
    seeds = summary["A R4 target_lattice=random"]
    assert seeds["seeds"] == 2 and len(seeds["first_above_one"]) == 2
    assert [p["cor"] for p in seeds["points"]] == pytest.approx([0.91, 0.96])
    assert seeds["points"][1]["cor_spread"] == pytest.approx(0.02 / math.sqrt(2))
    assert seeds["points"][1]["excess"] == pytest.approx(0.03) and seeds["largest_excess_spread"] == pytest.approx(0.02 / math.sqrt(2))
    fixed = summary["A R4 target=block" + NORMAL_SUFFIX]
    assert [p["excess"] for p in fixed["points"]] == pytest.approx([0.0, 0.05, 0.02])   # every angle against tan 0
    assert fixed["peak"]["A R4 target=block" + NORMAL_SUFFIX] == {"tan_angle": 2.0, "cor": 0.85, "inside": True}


def test_the_normal_speed_series_keeps_v_n_and_an_entry_may_narrow_the_angles():
    from diskimpact.sheet import build_sheet
    import copy
    import yaml
    from pathlib import Path

    profile = copy.deepcopy(yaml.safe_load((Path(__file__).parents[1] / "config.yaml").read_text())["profiles"]["quick"])
    profile["oblique"]["normal_velocity"] = 0.02
    profile["oblique"]["models"][1]["tan_angles"] = [0, 3]
    rows = build_sheet(profile).select("oblique")
    normal = [r for r in rows if r.tags["speed"] == "normal"]
    assert len(normal) == len(profile["oblique"]["tan_angles"])
    for row in normal:
        assert row.scene().normal_velocity == pytest.approx(0.02, rel=1e-14) and row.tags["role"] == "oblique"
    held = [r for r in rows if r.fields["target"] == "held_block"]
    assert sorted({r.tags["tan_angle"] for r in held}) == [0, 3] and len(held) == 3
