# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald.post.stationarity on signals whose answer is known from the
statistics of the test itself: white noise (its batch means independent and
normal, so each test's false-alarm rate is its level), a linear drift of
many standard errors, exponential relaxations whose tail falls below the
noise after a known number of time constants, one of them over within the
first tenth of the window, and a bed that rises and falls again."""
import math

import numpy as np
import pytest

from fbald.post import stationarity as st

N = 1000
T = 1.0


def noise(seed, n=N):
    return np.random.default_rng(seed).normal(0.0, 1.0, n)


def test_white_noise_is_steady_but_for_the_tests_own_5_percent():
    """400 independent white-noise windows: the fraction called unsteady is
    the tests' level, 5/3 % each, under 5 % together: bounds 1-8 %
    (binomial sd 1.1 %)."""
    t = np.linspace(0, T, N)
    alarms = sum(not st.check(t, noise(seed)).steady for seed in range(400))
    assert 0.01 < alarms / 400 < 0.08, alarms


def test_drift_of_nine_standard_errors_is_not_steady():
    """A drift of 1 over the window on unit noise: batch means of 100
    samples have sd 0.1; the fitted change's standard error over 10 batch
    centres (T/10 apart, sum of squares 82.5 (T/10)^2) is
    0.1 / sqrt(82.5) * 10 = 0.11, so the drift is 9 of them."""
    t = np.linspace(0, T, N)
    se = 0.1 / math.sqrt(82.5) * 10
    assert se == pytest.approx(0.110, rel=0.01)
    for seed in range(100):
        v = st.check(t, noise(seed) + t / T)
        assert not v.steady
        assert v.trend == pytest.approx(1.0, abs=5 * se)


def test_relaxation_is_steady_once_its_tail_is_below_the_noise():
    """y = 20 exp(-t/tau) + unit noise, tau = T/20, 2000 samples: a window
    starting at s carries a transient of 20 exp(-s/tau), which the test sees
    once it exceeds a few tenths (its trend's standard error on the shorter
    windows, 0.1-0.2): s ~ tau ln(20/0.2) = 4.6 tau. Bounds 2-8 tau."""
    n, tau = 2000, T / 20
    t = np.linspace(0, T, n)
    for seed in range(5):
        y = 20 * np.exp(-t / tau) + noise(seed, n)
        since = st.steady_since(t, y)
        assert since is not None and 2 * tau < since < 8 * tau, (seed, since / tau)


def test_a_transient_inside_the_first_tenth_is_seen():
    """y = 20 exp(-t/tau) + unit noise with tau = T/50 and T/100, 2000
    samples: the transient is over within the first tenth of the window
    (the start-up test's head), where it moves one batch mean only; judged
    against the noise of the steady tail it is 50-100 standard errors, so
    the signal is steady only once the window starts past it: 2-8 tau, the
    first of the 20 starts after 2 tau (T/25.3 apart) included."""
    n = 2000
    t = np.linspace(0, T, n)
    for tau in (T / 50, T / 100):
        for seed in range(5):
            y = 20 * np.exp(-t / tau) + noise(seed, n)
            assert not st.check(t, y).steady
            since = st.steady_since(t, y)
            assert since is not None and 2 * tau < since < 8 * tau, (tau, seed, since / tau)


def test_independence_level_is_von_neumanns():
    """The independence test's critical value is the upper 5/3 % point of
    von Neumann's C for 10 independent normal means. C has mean 0 and
    variance (k - 2) / (k^2 - 1) = 8/99 (von Neumann 1941, Young 1941); its
    distribution is a little lighter-tailed than the normal's, whose 5/3 %
    point 2.128 sd = 0.605 bounds it from above."""
    c = st.independence_crit(10)
    sd = math.sqrt(8 / 99)
    assert 0.55 < c < 2.128 * sd
    means = np.random.default_rng(5).normal(size=(20000, 10))
    cs = st.von_neumann(means)
    assert cs.mean() == pytest.approx(0.0, abs=0.01)
    assert cs.std() == pytest.approx(sd, rel=0.02)
    assert (cs > c).mean() == pytest.approx(st.LEVEL, abs=0.004)


def test_a_bed_that_rises_and_falls_again_is_not_steady():
    """y = 2 sin(pi t / T) + unit noise, 1000 samples: a bed that rises and
    falls back within the window. The fitted line stays flat (the hump is
    symmetric) and the start-up test's error comes from the tail's own
    swing: its head mean 2 (1 - cos(pi/10)) / (pi/10) = 0.31 less the tail's
    4/pi = 1.27 is about 2 of its standard errors, both pass. The batch
    means follow 2 sin(pi t_i) (t_i the batch centres, each mean over its
    batch: 2 sin(pi t_i) sinc(1/20)), whose von Neumann C is 1 less
    sum (m_(i+1) - m_i)^2 / (2 sum (m_i - m)^2) = 0.79: not independent."""
    t = np.linspace(0, T, N)
    centres = (np.arange(10) + 0.5) / 10
    m = 2 * np.sin(np.pi * centres) * np.sin(np.pi / 20) / (np.pi / 20)
    c_hump = 1 - (np.diff(m) ** 2).sum() / (2 * ((m - m.mean()) ** 2).sum())
    assert c_hump == pytest.approx(0.79, abs=0.01)
    for seed in range(50):
        v = st.check(t, 2 * np.sin(np.pi * t / T) + noise(seed))
        assert abs(v.trend) <= st.T_CRIT * v.error and abs(v.start_z) <= st.T_CRIT
        assert v.independence == pytest.approx(c_hump, abs=0.1)
        assert not v.steady


def test_steady_signal_is_steady_from_the_start_and_drift_never():
    t = np.linspace(0, T, N)
    y = noise(7)
    assert st.check(t, y).steady
    assert st.steady_since(t, y) == 0.0
    assert st.steady_since(t, noise(7) + 5 * t / T) is None


def test_too_short_a_signal_is_refused():
    with pytest.raises(ValueError, match="needs at least 20"):
        st.check(np.arange(10.0), np.zeros(10))
    assert st.steady_since(np.arange(10.0), np.zeros(10)) is None


def test_case_judges_the_span_before_the_wall():
    """The fluidization a vibrating case starts from is judged on the span
    before the wall starts: a signal that relaxes and is steady before t0
    but grows afterwards is steady from within that span; with a still wall
    the whole run counts, and the growth makes it unsteady."""
    from fbald.post.case import steady_before_wall
    t = np.linspace(0, 2 * T, 2 * N)
    y = 20 * np.exp(-t / 0.05) + noise(3, 2 * N) + np.where(t > T, 50 * (t - T), 0.0)
    since = steady_before_wall(t, y, dict(amplitude=2e-5, vibrationStart=T))
    assert since is not None and 0.1 < since < 0.4
    assert steady_before_wall(t, y, dict(amplitude=0.0, vibrationStart=T)) is None
