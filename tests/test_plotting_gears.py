"""Tests of robotics1.plotting.gears: the drawn gear train turns as the train does."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robotics1.plotting.gears import GearTrainArtist  # noqa: E402
from robotics1.transmission import GearTrain  # noqa: E402


def test_gear_artist_turns_each_gear_with_its_signed_ratio():
    train = GearTrain([0.5, 40, 10])
    fig, ax = plt.subplots()
    artist = GearTrainArtist(ax, train)
    angles = artist.angles_for(0.1)
    assert np.allclose(angles, [2.0, -0.025, 0.1])
    artist.set_angles(angles)
    x, y = artist.spokes[0].get_data()
    assert np.isclose(np.arctan2(y[1] - y[0], x[1] - x[0]), 2.0)
    with pytest.raises(ValueError, match="Expected 3 angles, one per gear"):
        artist.set_angles([0.0, 1.0])
    plt.close(fig)
