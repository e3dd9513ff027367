"""Gear trains, inertia matching and encoders: numbers, symbols and errors."""

import math

import numpy as np
import pytest
import sympy as sp

from robotics1 import transmission as tr


@pytest.fixture
def exam_train():
    return tr.GearTrain([0.5, 40.0, 10.0], names=["motor", "middle", "link"])


def test_reductions_and_senses(exam_train):
    assert exam_train.reduction("motor", "middle") == pytest.approx(80.0, rel=1e-15)
    assert exam_train.reduction("middle", "link") == pytest.approx(0.25, rel=1e-15)
    assert exam_train.reduction("motor", "link") == pytest.approx(20.0, rel=1e-15)
    assert exam_train.sense("motor", "middle") == -1
    assert exam_train.sense("motor", "link") == 1
    assert exam_train.ratio("middle", "motor") == pytest.approx(-1 / 80)


def test_ratios_compose_along_any_train():
    rng = np.random.default_rng(4)
    for _ in range(200):
        radii = rng.uniform(0.1, 50.0, size=rng.integers(2, 7))
        train = tr.GearTrain(radii)
        last = len(radii) - 1
        chained = np.prod([train.ratio(i, i + 1) for i in range(last)])
        assert train.ratio(0, last) == pytest.approx(chained, rel=1e-12)
        # the mesh condition r_i theta_i = -r_{i+1} theta_{i+1}
        for i in range(last):
            assert radii[i] * train.angle(i, i + 1, 1.0) == pytest.approx(-radii[i + 1], rel=1e-12)


def test_symbolic_train_gives_exact_expressions():
    rm, re_, rl = sp.symbols("r_m r_e r_l", positive=True)
    train = tr.GearTrain([rm, re_, rl])
    assert sp.simplify(train.reduction(0, 2) - rl / rm) == 0
    assert train.ratio(0, 1) == -re_ / rm


def test_link_acceleration_is_maximal_at_the_matched_ratio():
    J_m, J_l, tau = 7.1e-4, 0.284, 10.0
    n_star = tr.optimal_reduction(J_m, J_l)
    assert n_star == pytest.approx(20.0, rel=1e-12)
    best = tr.link_acceleration(tau, J_m, J_l, n_star)
    for n in np.linspace(1, 60, 500):
        assert tr.link_acceleration(tau, J_m, J_l, n) <= best * (1 + 1e-12)
    assert best == pytest.approx(tau / (2 * n_star * J_m), rel=1e-12)
    assert tr.matched_link_inertia(J_m, n_star) == pytest.approx(J_l, rel=1e-12)


def test_numpy_integers_name_gears_and_count_pulses():
    train = tr.GearTrain([1.0, 2.0, 3.0])
    assert train.reduction(np.int64(0), np.int64(2)) == pytest.approx(3.0)
    assert tr.disc_lines(np.int64(144000)) == 36000
    assert tr.disc_lines(144000.0) == 36000
    assert tr.link_acceleration(10, 1, 0, 2) == pytest.approx(5.0)   # a link with no inertia


def test_optimal_reduction_symbolic():
    Jm, Jl = sp.symbols("J_m J_l", positive=True)
    assert tr.optimal_reduction(Jm, Jl) == sp.sqrt(Jl / Jm)


def test_encoder_counts_exact_and_float_agree():
    assert tr.encoder_pulses_per_turn(0.01, 0.25) == 144000
    assert tr.encoder_pulses_per_turn(sp.Rational(1, 100), sp.Rational(1, 4)) == 144000
    # a resolution that does not divide a turn evenly rounds up: 360 / 0.7 = 514.28...
    assert tr.encoder_pulses_per_turn(0.7, 1) == 515
    assert tr.disc_lines(144000) == 36000
    assert tr.disc_lines(10, quadrature=4) == 3
    assert tr.speed_from_pulse_rate(100, 144000) == pytest.approx(100 / 144000)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: tr.GearTrain([1.0]), "Expected at least 2 gears, got 1"),
        (lambda: tr.GearTrain([1.0, -2.0]), "Expected radius 1 to be positive, got -2.0"),
        (lambda: tr.GearTrain([1.0, float("nan")]), "Expected radius 1 to be a finite real number, got nan"),
        (lambda: tr.GearTrain([1.0, 2.0], names=["a"]), "Expected 2 names, one per gear, got 1"),
        (lambda: tr.GearTrain([1.0, 2.0]).reduction("motor", 0), "Expected a gear name among"),
        (lambda: tr.GearTrain([1.0, 2.0]).reduction(0, 5), "Expected a gear index 0..1 or a name, got 5"),
        (lambda: tr.disc_lines(100, quadrature=3), "Expected quadrature to be 1, 2 or 4, got 3"),
        (lambda: tr.disc_lines(10.5), "Expected pulses_per_turn to be a whole number >= 1"),
        (lambda: tr.encoder_pulses_per_turn(0, 0.25), "Expected link_resolution_deg to be positive, got 0.0"),
        (lambda: tr.optimal_reduction(-1, 1), "Expected J_m to be positive"),
        (lambda: tr.link_acceleration(float("nan"), 1, 1, 1), "Expected tau_m to be a finite real number, got nan"),
        (lambda: tr.link_acceleration("10", 1, 1, 1), "Expected tau_m to be a finite real number, got '10'"),
        (lambda: tr.link_acceleration(10, 0, 0, 20), "Expected J_m to be positive, got 0.0"),
        (lambda: tr.link_acceleration(10, 1, -1, 20), "Expected J_l to be non-negative, got -1.0"),
        (lambda: tr.link_acceleration(10, 1, 1, 0), "Expected n to be positive, got 0.0"),
        (lambda: tr.speed_from_pulse_rate(float("inf"), 10), "Expected pulse_rate to be a finite real number"),
        (lambda: tr.disc_lines("a"), "Expected pulses_per_turn to be a whole number >= 1, got 'a'"),
        (lambda: tr.disc_lines(float("nan")), "Expected pulses_per_turn to be a whole number >= 1, got nan"),
        (lambda: tr.disc_lines(float("inf")), "Expected pulses_per_turn to be a whole number >= 1, got inf"),
        (lambda: tr.encoder_pulses_per_turn(0.01, 0.25, rel_tol=float("nan")), "Expected rel_tol to be a finite"),
        (lambda: tr.encoder_pulses_per_turn(0.01, 0.25, rel_tol=-1), "Expected rel_tol to be a finite real number >= 0"),
    ],
)
def test_bad_input_is_refused_clearly(call, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(".", r"\.")):
        call()


def test_gear_names_and_indices_at_their_bounds():
    train = tr.GearTrain([1.0, 2.0])
    assert train.names == ("0", "1")
    assert train.reduction("1", "0") == pytest.approx(0.5) and train.index(1) == 1
    with pytest.raises(ValueError, match="Expected a gear index 0..1 or a name, got 2"):
        train.index(2)
    with pytest.raises(ValueError, match="Expected a gear index 0..1 or a name, got -1"):
        train.index(-1)


def test_encoder_counts_forgive_binary_rounding_only_within_rel_tol():
    assert 360 / (3.0 * 0.3) > 400                      # 400.00000000000006 in floats
    assert tr.encoder_pulses_per_turn(0.3, 3.0) == 400
    assert tr.encoder_pulses_per_turn(0.3, 3.0, rel_tol=0.0) == 401
    assert tr.encoder_pulses_per_turn(0.01, 0.25) == 144000
    # 360 / 144 = 2.5 counts: within rel_tol = 0.2 of 2 (inclusive), else rounded up
    assert tr.encoder_pulses_per_turn(144, 1, rel_tol=0.2) == 2
    assert tr.encoder_pulses_per_turn(144, 1, rel_tol=0.19) == 3
    assert tr.encoder_pulses_per_turn(sp.Integer(144), 1) == 3   # exact: ceiling


def test_a_ratio_that_overflows_is_named_in_the_error():
    """Radii 1e-200 and 1e200: theta_0 / theta_1 = -1e400 overflows to -inf in floats;
    the reduction refuses it, naming the radius (not the internal ratio)."""
    train = tr.GearTrain([1e-200, 1e200])
    with pytest.raises(ValueError, match=r"^Expected radius 1 such that the reduction radius 1 / radius 0 "
                                         r"\(radius 0 = 1e-200\) is finite, got 1e\+200\.$"):
        train.angle(0, given=1, value=1.0)


# ------------------------------------------------------------------ refusals at the edges of floats
@pytest.mark.parametrize("call, message", [
    (lambda: tr.link_acceleration(1.0, 1e300, 1.0, 1e10),
     "Expected n such that J_m n^2 + J_l (J_m = 1e+300, J_l = 1.0) is finite, got 10000000000.0."),
    (lambda: tr.link_acceleration(1e300, 1e-300, 0.0, 1e-10),
     "Expected n such that n tau_m / (J_m n^2 + J_l) (tau_m = 1e+300) is finite, got 1e-10."),
    (lambda: tr.optimal_reduction(1e-300, 1e300),
     "Expected J_l such that J_l / J_m (J_m = 1e-300) is finite, got 1e+300."),
    (lambda: tr.link_acceleration(1.0, 1e-300, 0.0, 1e-100),
     "Expected n such that J_m n^2 + J_l is not 0 in floats (J_m = 1e-300, J_l = 0.0), got 1e-100."),
    (lambda: tr.GearTrain([1.0, 1e-300]).angle(1, given=0, value=1e300),
     "Expected value such that the angle ratio * value (ratio = -9.999999999999999e+299) is finite, got 1e+300."),
    (lambda: tr.speed_from_pulse_rate(1e300, 1e-300),
     "Expected pulse_rate such that pulse_rate / pulses_per_turn (pulses_per_turn = 1e-300) is finite, got 1e+300."),
])
def test_a_result_beyond_floats_is_refused_naming_the_datum(call, message):
    """Each overflow is refused with the datum it comes from, its value and what overflowed."""
    with pytest.raises(ValueError) as err:
        call()
    assert str(err.value) == message


def test_counts_per_turn_up_to_2_to_the_53_exactly():
    """2**53 counts per turn are the most a float counts exactly: accepted at the limit (floats and
    exact data), refused one count beyond (exact data are compared exactly: 2**53 + 1 rounds to the
    float 2**53), with the data named."""
    res = 360 / 2**53                                     # exactly 2**53 counts with encoder_per_link = 1
    assert tr.encoder_pulses_per_turn(res, 1.0) == 2**53
    assert tr.encoder_pulses_per_turn(sp.Rational(360, 2**53), 1) == 2**53
    with pytest.raises(ValueError) as err:
        tr.encoder_pulses_per_turn(sp.Rational(360, 2**53 + 1), 1)
    assert str(err.value).startswith("Expected link_resolution_deg such that the counts per turn 360 / (encoder_per_link "
                                     "* link_resolution_deg) are at most 2**53, got ")
    assert "(with encoder_per_link = 1: 9.007e+15 counts)." in str(err.value)
    # exact data with a whole number of counts: the ceiling, exactly
    assert tr.encoder_pulses_per_turn(sp.Rational(1, 100), sp.Rational(1, 4)) == 144000
    assert tr.encoder_pulses_per_turn(sp.Rational(360, 7), 1) == 7
