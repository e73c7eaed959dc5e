"""The `lattice` knob of the spring-network models A and L: which disk a scene builds, the units
a random network's scene is in (its own c and Y), its plastic measures against its own rest
lengths, and the settings it refuses (one message, exit 2)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from diskimpact.cli import main
from diskimpact.network import disks
from diskimpact.network.elastic import elastic_constants, random_periodic_sample
from diskimpact.network.lattice import plastic_measures
from diskimpact.scene import Scene, SceneError

BENCH = Path(__file__).parents[1] / "results" / "bench" / "random_network.json"
FAST = dict(impact_velocity=0.1, radius=5, dt=6.4e-3)   # runs in well under a second


def test_the_default_lattice_is_the_triangular_one_and_random_is_seeded():
    triangular = disks.disk(Scene(model="A", **FAST).to_dict())
    assert triangular.n_points == 91 and triangular.rest_lengths is None
    one = disks.disk(Scene(model="L", lattice="random", network_seed=1, **FAST).to_dict())
    two = disks.disk(Scene(model="A", lattice="random", network_seed=2, **FAST).to_dict())
    assert one.rest_lengths is not None and not np.array_equal(one.positions[:5], two.positions[:5])
    again = disks.disk({"radius": 5, "lattice": "random", "network_seed": 1})
    assert again is one   # one build per process and disk


def test_the_measured_constants_are_the_ones_the_disk_uses():
    """disks.RANDOM is the benchmark's mean at L = 160 (5 seeds), and a sample measured here
    (L = 40, two seeds) agrees within three times the benchmark's seed spread at that size."""
    bench = json.loads(BENCH.read_text())
    widest = max(bench["constants"], key=lambda entry: entry["size"])
    mean = {key: np.mean([s["relaxed"][key] for s in widest["samples"]])
            for key in ("youngs_modulus", "poisson_ratio", "density", "bar_speed")}
    assert disks.RANDOM.young == pytest.approx(mean["youngs_modulus"], abs=1e-4)
    assert disks.RANDOM.poisson == pytest.approx(mean["poisson_ratio"], abs=1e-4)
    assert disks.RANDOM.density == pytest.approx(mean["density"], abs=1e-4)
    assert disks.RANDOM.sound_speed == pytest.approx(mean["bar_speed"], abs=2e-4)
    for seed in (1, 2):
        measured = elastic_constants(random_periodic_sample(40, seed))
        assert measured.youngs_modulus == pytest.approx(disks.RANDOM.young, abs=0.009)
        assert measured.poisson_ratio == pytest.approx(disks.RANDOM.poisson, abs=0.0045)
    assert disks.TRIANGULAR.sound_speed == 1.0 and disks.TRIANGULAR.young == 2 / math.sqrt(3)


@pytest.mark.parametrize("model", ["A", "L"])
def test_a_random_disk_runs_in_its_own_units(model):
    """Its velocity is v/c of its own c: the centre of mass starts at -v (series velocity -1 in
    units of the scene's v), and the lattice-unit start is v c; its record says which constants."""
    scene = Scene(model=model, lattice="random", network_seed=3, **FAST)
    result = scene.spec.run(scene)
    assert result.series["velocity"][0] == pytest.approx(-1.0, abs=1e-6)   # the wall has begun to act
    assert 0.8 < result.cor < 1.0
    settings = result.settings
    assert settings["network_sound_speed"] == disks.RANDOM.sound_speed
    assert settings["network_young"] == disks.RANDOM.young
    # the contact time is reported in R / c with the network's own c
    lattice_time = result.results["contact_time_lattice"]
    assert result.contact_time == pytest.approx(lattice_time * disks.RANDOM.sound_speed / 5, rel=1e-12)
    assert result.results["max_bond_strain"] < 0.2   # against its own rest lengths


def test_the_triangular_disk_has_no_network_settings_in_its_record():
    scene = Scene(model="A", **FAST)
    assert not any(key.startswith("network_") for key in scene.spec.run(scene).settings)


def test_a_random_disk_at_rest_has_no_bond_strain():
    """max_bond_strain is |r - r0| / r0 with each bond's own rest length (not d0)."""
    disk = disks.disk({"radius": 8, "lattice": "random", "network_seed": 1})
    assert np.ptp(disk.rest_lengths) > 0.5
    assert plastic_measures(disk, disk.positions)["max_bond_strain"] == 0.0
    stretched = disk.positions * 1.01
    assert plastic_measures(disk, stretched)["max_bond_strain"] == pytest.approx(0.01, rel=1e-9)


def test_the_step_estimate_counts_the_slower_lattice_velocity():
    triangular = Scene(model="A", impact_velocity=0.01, radius=20)
    random = triangular.with_(lattice="random")
    ratio = random.spec.step_estimate(random) / triangular.spec.step_estimate(triangular)
    assert ratio == pytest.approx(1.0 / disks.RANDOM.sound_speed, rel=1e-12)


@pytest.mark.parametrize("fields, message", [
    (dict(model="A", lattice="hexagonal"), "lattice (model A) must be one of triangular, random"),
    (dict(model="A", lattice="random", network_seed=0), "network_seed (model A) must be in [1, 2147483647]"),
    (dict(model="L", lattice="random", network_seed=2**31), "network_seed (model L) must be in"),
    (dict(model="A", lattice="random", lattice_angle=15.0), "lattice random has no lattice direction"),
    (dict(model="L", lattice="random", wall_sites="rim"), "lattice random takes wall_sites all"),
    (dict(model="L", lattice="random", form="modes"), "the triangular lattice (a random network has no mirror axis)"),
    (dict(model="A", bond_quartic=-1.0), "bond_quartic (model A) must be in [0.0, 1000000.0]"),
])
def test_impossible_network_settings_are_refused(fields, message):
    with pytest.raises(SceneError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        Scene(impact_velocity=0.1, radius=6, **fields)


@pytest.mark.parametrize("argv", [
    ["--model", "A", "--lattice", "random", "--network-seed", "0"],
    ["--model", "B", "--lattice", "random"],
    ["--model", "L", "--lattice", "random", "--lattice-angle", "30"],
    ["--model", "A", "--bond-quartic", "-0.5"],
    ["--model", "L", "--bond-quartic", "1"],
])
def test_the_command_line_refuses_them_with_one_line_and_exit_2(argv, tmp_path, capsys):
    assert main(["impact", *argv, "--velocity", "0.1", "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("diskimpact: error:"), err
    assert list(tmp_path.iterdir()) == []


def test_quartic_springs_stiffen_a_hard_impact_and_conserve_energy():
    """k_b > 0 (bond_style class2): a stretched spring pulls harder, so at 0.2 c the R = 8 disk,
    which the harmonic springs let deform plastically (21 inverted triangles, COR 0.48), keeps
    its shape with k_b = 10 (none, COR 0.92, its bonds stretched a quarter as far); at R = 6, where
    both stay elastic, the stiffer springs end the contact sooner. Energy within its bound."""
    harmonic = Scene(model="A", impact_velocity=0.2, radius=8, dt=3.2e-3)
    a = harmonic.spec.run(harmonic)
    b = harmonic.spec.run(harmonic.with_(bond_quartic=10.0))
    assert a.results["inverted_triangles"] > 0 and b.results["inverted_triangles"] == 0
    assert b.cor > a.cor + 0.3 and b.results["max_bond_strain"] < 0.5 * a.results["max_bond_strain"]
    assert b.energy_drift_max < 1e-4
    small = harmonic.with_(radius=6)
    c, d = small.spec.run(small), small.spec.run(small.with_(bond_quartic=10.0))
    assert c.results["inverted_triangles"] == d.results["inverted_triangles"] == 0
    assert d.results["contact_time_lattice"] < 0.97 * c.results["contact_time_lattice"]


def test_the_static_law_of_quartic_springs_is_refused():
    from diskimpact.models import get

    with pytest.raises(SceneError, match="bond_quartic 0"):
        list(get("A").press({"radius": 6, "lattice_angle": 0.0, "bond_quartic": 1.0, "wall_decay": 100.0}, [1e-3]))


def test_a_circular_rim_puts_each_surface_site_on_the_circle():
    """rim_gap circle: each surface site's height as the wall sees it is the circle's at its x
    (both branches), the interior untouched; the facet's sites no longer share one height."""
    from diskimpact.network.lattice import build_disk
    from diskimpact.network.pressing import circle_offsets

    disk = build_disk(20)
    offsets = circle_offsets(disk)
    x, y = disk.positions.T
    surface = disk.coordination() < 6
    seen = y - y.min() + offsets
    circle = 20 - np.sign(-y) * np.sqrt(400 - x**2)
    assert np.allclose(seen[surface], circle[surface], atol=1e-12)
    assert np.all(offsets[~surface] == 0) and surface.sum() == 138
    bottom = y < y.min() + 1e-9
    assert bottom.sum() == 4 and len(set(np.round(seen[bottom], 12))) == 2   # +-0.5 and +-1.5 d0


def test_a_smooth_rim_takes_the_static_law_towards_the_continuum():
    """Model L at R = 40, F/(YR) = 1e-3: the faceted lattice is 43 % stiffer than the 2D Hertz law
    (the facet carries the load as a flat punch), its rim made circular and the random network
    within 16 % of it (their own sigma in the law)."""
    from diskimpact.hertz import hertz_compression
    from diskimpact.models import get

    settings = {"radius": 40, "lattice_angle": 0.0, "wall_decay": 100.0, "wall_sites": "all", "form": "verlet",
                "window": 6.0, "lattice": "triangular", "network_seed": 1, "rim_gap": "sites"}
    h = {name: next(get("L").press(settings | change, [1e-3]))["compression"]
         for name, change in (("facet", {}), ("circle", {"rim_gap": "circle"}), ("random", {"lattice": "random"}))}
    assert h["facet"] < 0.6 * hertz_compression(1e-3)
    assert abs(h["circle"] / hertz_compression(1e-3) - 1) < 0.2
    assert abs(h["random"] / hertz_compression(1e-3, disks.RANDOM.poisson) - 1) < 0.16
    assert h["facet"] < h["circle"] and h["facet"] < h["random"]


def test_model_l_impacts_on_a_circular_rim():
    scene = Scene(model="L", impact_velocity=0.1, radius=6, dt=6.4e-3)
    sites, circle = scene.spec.run(scene), scene.spec.run(scene.with_(rim_gap="circle"))
    assert sites.cor != circle.cor and 0.8 < circle.cor < 1
    assert circle.max_force < sites.max_force   # no facet hitting flat: a softer contact


@pytest.mark.parametrize("fields, message", [
    (dict(lattice="random", rim_gap="circle"), "a random network's rim lies on its circle already"),
    (dict(rim_gap="circle", form="modes"), "form modes takes rim_gap sites"),
])
def test_a_circular_rim_where_it_means_nothing_is_refused(fields, message):
    with pytest.raises(SceneError, match=message):
        Scene(model="L", impact_velocity=0.1, radius=6, **fields)


def test_a_network_that_cannot_be_built_stops_the_command_line_with_one_line(monkeypatch, tmp_path, capsys):
    """A Delaunay bond longer than allowed is a build error, answered as bad input (exit 2, one
    line, nothing written), never a silent long spring (MAX_BOND lowered to make one)."""
    from diskimpact.network import random_network

    monkeypatch.setattr(random_network, "MAX_BOND", 1.0)
    monkeypatch.setattr(random_network.delaunay_bonds, "__defaults__", (1.0,))
    disks._random_disk.cache_clear()
    argv = ["impact", "--model", "L", "--lattice", "random", "--network-seed", "9", "--radius", "5", "--velocity", "0.1",
            "--out", str(tmp_path / "r.json")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "longer than the 1 d0 allowed" in err[0], err
    assert list(tmp_path.iterdir()) == []
    disks._random_disk.cache_clear()
