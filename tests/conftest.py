"""Shared fixtures: small disks keep the suite fast."""

import pytest

from diskimpact.scene import Scene

SMALL_RADIUS = 6  # 127 mass points


@pytest.fixture
def small_scene():
    """A model A impact on the small disk at T = 0; call with overrides."""

    def make(**changes):
        fields = dict(model="A", impact_velocity=0.1, radius=SMALL_RADIUS)
        fields.update(changes)
        return Scene(**fields)

    return make
