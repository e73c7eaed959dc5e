"""Properties of the config checks: a bad value put anywhere such a key lives in the quick
profile is refused, by the schema or by the scene sheet, with a message that names the key;
a good one is taken. Checked in-process, the way the Snakefile checks a config."""

import math

from hypothesis import HealthCheck, given, settings, strategies as st
import pytest
import yaml

from config_checks import ROOT, check_like_the_workflow, set_key
from diskimpact import workflow_config
from diskimpact.scene import MIN_VELOCITY, SceneError
from diskimpact.sheet import fmt
from diskimpact.workflow_config import RESERVED_CHARACTERS, ConfigError

pytestmark = pytest.mark.slow   # 100 examples a property (the single cases: tests/test_workflow_config.py)

CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())
del CONFIG["profiles"]["paper"]   # the quick profile is the one mutated; the paper's is checked elsewhere

# Fixed exploration (the same examples on every run and in CI), no example database on disk.
EXAMPLES = settings(max_examples=100, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


def mutated(path, value):
    return set_key(CONFIG, path, value)


def assert_refused_naming(path, value, *names):
    """The config with `value` at `path` is refused, the message naming one of `names`."""
    with pytest.raises((ConfigError, SceneError)) as refusal:
        check_like_the_workflow(mutated(path, value))
    message = str(refusal.value)
    assert any(name in message for name in names), f"{path} = {value!r}: {message}"


QUICK = ("profiles", "quick")
NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
NOT_A_NUMBER = st.one_of(st.text(max_size=4), st.booleans(), st.none(),
                         st.dictionaries(st.text(max_size=2), st.integers(), min_size=1, max_size=1))
NOT_AN_INTEGER = st.one_of(NON_FINITE, NOT_A_NUMBER.filter(lambda v: not isinstance(v, str)),
                           st.floats(-1e6, 1e6, allow_nan=False), st.integers(1, 500).map(float))


def one_item_or_whole(items, bad):
    """A list with one item made bad, or a bad value, an empty list or a repeat in its place."""
    position = st.integers(0, len(items) - 1)
    replaced = st.tuples(position, bad).map(lambda p: [*items[:p[0]], p[1], *items[p[0] + 1:]])
    return st.one_of(replaced, bad, st.just([]), st.just([items[0], items[0]]))


BAD_VELOCITY = st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=MIN_VELOCITY, exclude_max=True),
                         st.floats(min_value=1.0), st.integers(max_value=0), st.integers(min_value=1))
VELOCITY_LISTS = [QUICK + (study, "velocities") for study in
                  ("cor_vs_velocity", "force_vs_compression", "contact_time", "temperature_sweep", "a_vs_b")] + \
                 [QUICK + ("temperature_sweep", "low_velocities")]


@EXAMPLES
@given(st.sampled_from(VELOCITY_LISTS).flatmap(
    lambda path: st.tuples(st.just(path), one_item_or_whole([0.01, 0.1], BAD_VELOCITY))))
def test_a_bad_velocity_is_refused_naming_velocities(case):
    path, value = case
    assert_refused_naming(path, value, path[-1])


@EXAMPLES
@given(BAD_VELOCITY)
def test_a_bad_velocity_of_the_deformed_example_is_refused(value):
    assert_refused_naming(QUICK + ("temperature_sweep", "deformed_example", "velocity"), value, "velocity")


@EXAMPLES
@given(st.floats(MIN_VELOCITY, 0.99))
def test_two_velocities_equal_to_15_digits_are_refused(velocity):
    neighbour = math.nextafter(velocity, 1.0)
    if fmt(neighbour) != fmt(velocity):
        neighbour = velocity + abs(velocity) * 1e-16 * 3
    if fmt(neighbour) != fmt(velocity) or neighbour == velocity:
        return
    assert_refused_naming(QUICK + ("cor_vs_velocity", "velocities"), [velocity, neighbour], "velocit")


# the quick profile's figure 1 has model B, which takes v below its contact-window limit (0.319 c)
@EXAMPLES
@given(st.lists(st.floats(MIN_VELOCITY, 0.3), min_size=1, max_size=4, unique_by=fmt))
def test_good_velocities_are_taken(velocities):
    check_like_the_workflow(mutated(QUICK + ("cor_vs_velocity", "velocities"), velocities))


BAD_RADIUS = st.one_of(NOT_AN_INTEGER, st.text(min_size=1, max_size=4), st.integers(max_value=2),
                       st.integers(min_value=401))
RADII = [QUICK + ("cor_vs_velocity", "models", 0, "radius"), QUICK + ("cor_vs_velocity", "models", 1, "radius"),
         QUICK + ("temperature_sweep", "models", 0, "radius"), QUICK + ("temperature_sweep", "models", 1, "radius"),
         QUICK + ("a_vs_b", "series", 1, "radius")]


@EXAMPLES
@given(st.sampled_from(RADII), BAD_RADIUS)
def test_a_bad_radius_is_refused_naming_radius(path, value):
    assert_refused_naming(path, value, "radius")


@EXAMPLES
@given(st.sampled_from([QUICK + ("contact_time", "models", 0, "radius"),
                        QUICK + ("static_contact", "models", 1, "radius"),
                        QUICK + ("a_vs_b", "series", 0, "vary", "radius")]).flatmap(
    lambda path: st.tuples(st.just(path), one_item_or_whole([5, 8], BAD_RADIUS))))
def test_a_bad_radius_in_a_list_is_refused_naming_radius(case):
    path, value = case
    assert_refused_naming(path, value, "radius")


@EXAMPLES
@given(st.one_of(NOT_AN_INTEGER, st.text(max_size=3), st.integers(max_value=1), st.integers(min_value=1001)))
def test_a_bad_sample_count_is_refused_naming_samples(value):
    assert_refused_naming(QUICK + ("temperature_sweep", "samples"), value, "samples")


@EXAMPLES
@given(st.sampled_from([QUICK + ("temperature_sweep", "deformed_example", "seed"),
                        QUICK + ("cor_vs_velocity", "models", 2, "seed")]),
       st.one_of(NOT_AN_INTEGER, st.text(max_size=3), st.integers(max_value=0), st.integers(min_value=2**31)))
def test_a_bad_seed_is_refused_naming_seed(path, value):
    assert_refused_naming(path, value, "seed")


@EXAMPLES
@given(st.integers(1, 2**31 - 1))
def test_every_lammps_seed_is_taken(seed):
    check_like_the_workflow(mutated(QUICK + ("temperature_sweep", "deformed_example", "seed"), seed))


BAD_DT = st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=0.0), st.floats(min_value=1.0, exclude_min=True),
                   st.integers(max_value=0), st.integers(min_value=2), st.just([]))


@EXAMPLES
@given(st.sampled_from([QUICK + ("cor_vs_velocity", "models", 1, "dt"), QUICK + ("contact_time", "models", 0, "dt"),
                        QUICK + ("temperature_sweep", "models", 0, "thermal", "dt"),
                        QUICK + ("temperature_sweep", "models", 1, "dt"),
                        QUICK + ("a_vs_b", "series", 3, "dt")]), BAD_DT)
def test_a_bad_time_step_is_refused_naming_dt(path, value):
    assert_refused_naming(path, value, "dt")


BAD_TOLERANCE = st.one_of(
    NON_FINITE, st.text(max_size=3), st.booleans(), st.lists(st.floats(0.1, 0.5), min_size=1, max_size=2),
    st.floats(max_value=0.0), st.floats(min_value=1.0, exclude_min=True), st.integers(max_value=0),
    st.integers(min_value=2),
    st.dictionaries(st.text(max_size=6).filter(lambda k: k not in ("cor", "contact_time", "max_force")),
                    st.floats(1e-6, 0.1), min_size=1, max_size=1),
    st.dictionaries(st.sampled_from(["cor", "contact_time", "max_force"]),
                    st.one_of(NON_FINITE, st.floats(max_value=0.0), st.floats(min_value=1.0, exclude_min=True)),
                    min_size=1, max_size=1),
    st.just({"cor": 1e-3, "contact_time": 1e-3}), st.just({}))


@EXAMPLES
@given(st.sampled_from([QUICK + ("cor_vs_velocity", "tolerance"), QUICK + ("cor_vs_velocity", "models", 2, "tolerance"),
                        QUICK + ("temperature_sweep", "tolerance"),
                        QUICK + ("temperature_sweep", "models", 0, "thermal", "tolerance")]), BAD_TOLERANCE)
def test_a_bad_tolerance_is_refused_naming_tolerance(path, value):
    assert_refused_naming(path, value, "tolerance")


BAD_TEMPERATURE = st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=0.0), st.integers(max_value=0))


@EXAMPLES
@given(st.sampled_from([QUICK + ("temperature_sweep", "temperatures"),
                        QUICK + ("temperature_sweep", "models", 1, "temperatures")]).flatmap(
    lambda path: st.tuples(st.just(path), one_item_or_whole([0.02, 0.05], BAD_TEMPERATURE))))
def test_a_bad_temperature_is_refused_naming_temperatures(case):
    path, value = case
    assert_refused_naming(path, value, "temperatures")


@EXAMPLES
@given(st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=0.0, exclude_max=True), st.integers(max_value=-1)))
def test_a_bad_temperature_of_the_deformed_example_is_refused(value):
    assert_refused_naming(QUICK + ("temperature_sweep", "deformed_example", "temperature"), value, "temperature")


FOLDER_CHARACTERS = st.characters(blacklist_categories=("Cc", "Cs"),
                                  blacklist_characters="".join(RESERVED_CHARACTERS) + "\x7f")
BAD_RESULTS = st.one_of(
    st.tuples(st.text(FOLDER_CHARACTERS, max_size=6), st.sampled_from(sorted(RESERVED_CHARACTERS) + ["\n", "\0", "\t"]),
              st.text(FOLDER_CHARACTERS, max_size=6)).map("".join),
    st.text(FOLDER_CHARACTERS, max_size=6).map(lambda s: "-" + s), st.text(FOLDER_CHARACTERS, max_size=6).map(lambda s: "~" + s),
    st.text(FOLDER_CHARACTERS, min_size=1, max_size=6).map(lambda s: s + " "), st.just(""), st.just("/"), st.just("//"),
    st.integers(), st.booleans(), st.lists(st.text(max_size=2), max_size=2))


@EXAMPLES
@given(BAD_RESULTS)
def test_a_bad_results_folder_is_refused_naming_results(value):
    assert_refused_naming(("results",), value, "results")


@EXAMPLES
@given(st.text(FOLDER_CHARACTERS, min_size=1, max_size=12).filter(
    lambda s: s == s.strip() and not s.startswith(("-", "~")) and set(s) != {"/"}))
def test_a_plain_results_folder_is_taken(value):
    assert workflow_config.results_folder(mutated(("results",), value), "quick") == value
