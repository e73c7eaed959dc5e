"""Mode counts of the paper's truncations (437 and 1189) and how scene.modes is read."""

import numpy as np
import pytest

from diskimpact.modal import mode_tables, modes
from diskimpact.scene import Scene, SceneError

SIGMA = 1.0 / 3.0


@pytest.fixture(scope="module")
def box30():
    return mode_tables.mode_table(SIGMA, 30, 31.0)


@pytest.fixture(scope="module")
def box50():
    return mode_tables.mode_table(SIGMA, 50, 51.0)


def test_our_convention_counts_424_and_1166(box30, box50):
    """Symmetric family, 0 <= n <= K, 0 < kR <= K, no rigid or torsional modes."""
    assert modes.count_modes(box30, 0, 30, 30.0) == 424
    assert modes.count_modes(box50, 0, 50, 50.0) == 1166


def test_paper_counts_437_and_1189_need_an_odd_convention(box30, box50):
    """1 <= n <= K, kR <= K + 1 (unit brackets j = 0 .. K) and the rigid translation."""
    assert modes.count_modes(box30, 1, 30, 31.0, rigid=True) == 437
    assert modes.count_modes(box50, 1, 50, 51.0, rigid=True) == 1189


def test_natural_alternatives_miss_the_paper_counts(box30, box50):
    with_torsion = (modes.count_modes(box30, 0, 30, 30.0, torsional=True),
                    modes.count_modes(box50, 0, 50, 50.0, torsional=True))
    assert with_torsion == (439, 1192)
    ratio = modes.wavenumber_ratio(SIGMA)  # bounding k'R instead of kR
    bound_transverse = (modes.count_modes(box30, 0, 30, 30.0 / ratio),
                        modes.count_modes(box50, 0, 50, 50.0 / ratio))
    assert bound_transverse == (162, 437)


def test_paper_mode_counts_select_paper_boxes():
    assert mode_tables.paper_truncation(437) == (30, 30)
    assert mode_tables.paper_truncation(1189) == (50, 50)
    table = mode_tables.select_modes(437, SIGMA)
    assert len(table) == 424 and table.n.max() == 30 and table.kr.max() <= 30.0


def test_other_mode_counts_take_lowest_frequencies():
    table = mode_tables.select_modes(40, SIGMA)
    assert len(table) == 40
    wider = mode_tables.mode_table(SIGMA, 40, 15.0)
    np.testing.assert_allclose(np.sort(table.kr), np.sort(wider.kr)[:40], rtol=1e-12)


def test_unsupported_mode_count_rejected():
    with pytest.raises(SceneError, match="modes"):
        mode_tables.select_modes(mode_tables.MAX_MODES + 1, SIGMA)
    with pytest.raises(SceneError):
        Scene(model="B", impact_velocity=0.1, modes=0)
