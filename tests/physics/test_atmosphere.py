"""U.S. Standard Atmosphere 1976 against published values.

Sources:
* [S76] U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562): sea-level values (Table 1 / Sec. 1.2),
  layer-base pressures of Table 4 (geopotential 11 and 20 km), and Table I (geometric altitude,
  metric units) at 11, 20, 32 and 86 km.
* [A] J. D. Anderson, Introduction to Flight, Appendix B (standard atmosphere, English units,
  geometric altitude): 20,000 ft -> 447.43 R, 973.27 lbf/ft^2, 1.2673e-3 slug/ft^3.
"""

import numpy as np
import pytest

from mdao_trim.physics.atmosphere import (
    FT,
    LBF,
    SLUG,
    flight_condition,
    geometric_altitude,
    geopotential_altitude,
    pressure_altitude,
    standard_atmosphere,
    sutherland_viscosity,
)


def test_sea_level_s76():
    a = standard_atmosphere(0.0)
    assert a.temperature == pytest.approx(288.15, abs=1e-12)
    assert a.pressure == pytest.approx(101325.0, abs=1e-9)
    assert a.density == pytest.approx(1.2250, rel=1e-5)
    assert a.speed_of_sound == pytest.approx(340.294, rel=1e-6)
    assert a.viscosity == pytest.approx(1.7894e-5, rel=1e-4)
    assert a.kinematic_viscosity == pytest.approx(1.4607e-5, rel=1e-4)


@pytest.mark.parametrize(
    "h, t, p, rho",
    [(11000.0, 216.65, 22632.06, 0.36392), (20000.0, 216.65, 5474.889, 0.088035)],
)
def test_layer_bases_geopotential_s76(h, t, p, rho):
    a = standard_atmosphere(h, geopotential=True)
    assert a.temperature == pytest.approx(t, abs=1e-9)
    assert a.pressure == pytest.approx(p, rel=2e-6)
    assert a.density == pytest.approx(rho, rel=2e-5)


@pytest.mark.parametrize(
    "z, t, p, rho",
    [
        (11000.0, 216.774, 2.2700e4, 3.6480e-1),
        (20000.0, 216.650, 5.5293e3, 8.8910e-2),
        (32000.0, 228.490, 8.8906e2, 1.3555e-2),
        (86000.0, None, 3.7338e-1, 6.958e-6),  # T there is kinetic; ours is molecular
    ],
)
def test_geometric_table_s76(z, t, p, rho):
    a = standard_atmosphere(z)
    if t is not None:
        assert a.temperature == pytest.approx(t, abs=2e-3)
    assert a.pressure == pytest.approx(p, rel=1e-4)
    assert a.density == pytest.approx(rho, rel=1e-4)


def test_20000_ft_geometric_anderson():
    a = standard_atmosphere(20000.0 * FT)
    assert a.temperature * 1.8 == pytest.approx(447.43, abs=0.05)
    assert a.pressure * FT**2 / LBF == pytest.approx(973.27, rel=1e-4)
    assert a.density * FT**3 / SLUG == pytest.approx(1.2673e-3, rel=1e-4)
    # Read as geopotential, 6096 m' is 5.8 m higher: 248.526 K, 46563 Pa, 0.65269 kg/m^3.
    h = standard_atmosphere(6096.0, geopotential=True)
    assert h.pressure == pytest.approx(46563.0, rel=2e-5)
    assert h.density == pytest.approx(0.65269, rel=2e-5)
    assert a.pressure - h.pressure == pytest.approx(37.4, abs=0.2)


def test_altitude_conversions_invert():
    z = np.array([0.0, 6096.0, 20000.0, 86000.0])
    h = geopotential_altitude(z)
    assert h[-1] == pytest.approx(84852.0, abs=0.1)  # S76: 86 km is 84.852 km'
    assert np.allclose(geometric_altitude(h), z, rtol=0, atol=1e-8)


def test_vectorized_and_continuous_at_layer_bases():
    h = np.array([[10999.999, 11000.0, 11000.001], [19999.999, 20000.0, 20000.001]])
    a = standard_atmosphere(h, geopotential=True)
    assert a.pressure.shape == h.shape
    assert np.ptp(a.temperature, axis=1) == pytest.approx([6.5e-6, 1e-6], abs=1e-8)
    assert np.all(np.diff(a.pressure, axis=1) < 0)
    z = np.linspace(0.0, 86000.0, 1001)
    assert np.all(np.diff(standard_atmosphere(z).pressure) < 0)


@pytest.mark.parametrize(
    "alt, geo, match",
    [
        (-5001.0, False, r"\[-5000, 86000\] m"),
        (86001.0, False, "geometric"),
        (84853.0, True, r"geopotential altitude must lie in \[-5004, 84852\] m"),
        (np.nan, False, "86000"),
        ([0.0, 9e4], False, "86000"),
    ],
)
def test_out_of_range_raises(alt, geo, match):
    with pytest.raises(ValueError, match=match):
        standard_atmosphere(alt, geopotential=geo)


def test_flight_condition_goland_20000_ft_mach_07():
    fc = flight_condition(20000.0, 0.7)
    p_psf = 973.27  # [A]
    assert fc.q == pytest.approx(0.7 * p_psf * 0.7**2, rel=1e-4)  # q = gamma/2 p M^2
    assert fc.density == pytest.approx(1.2673e-3, rel=1e-4)
    assert fc.velocity == pytest.approx(0.7 * np.sqrt(1.4 * 287.053 * 248.564) / FT, rel=1e-5)
    assert fc.temperature == pytest.approx(248.564, abs=1e-3)
    # Re/ft = rho V / mu with Sutherland mu(248.564 K) = 1.5917e-5 Pa s.
    rho_si = fc.density * SLUG / FT**3
    assert fc.reynolds_per_ft == pytest.approx(rho_si * fc.velocity / 1.5917e-5 * FT**2, rel=1e-4)
    assert fc.reynolds_per_ft * 6.0 == pytest.approx(1.660e7, rel=1e-3)


def test_flight_condition_broadcasts_and_checks():
    fc = flight_condition([0.0, 20000.0], np.array([[0.3], [0.7]]))
    assert fc.q.shape == (2, 2) and fc.mach.shape == (2, 2)
    with pytest.raises(ValueError, match="Mach"):
        flight_condition(0.0, -0.1)
    with pytest.raises(ValueError, match="Mach number must be finite"):
        flight_condition(0.0, np.inf)
    with pytest.raises(ValueError, match=r"temperature -5.0 K must be finite and > 0"):
        sutherland_viscosity(-5.0)
    with pytest.raises(ValueError, match="86000"):
        flight_condition(300000.0, 0.5)


def test_below_sea_level_and_the_pressure_altitude():
    """The 1976 standard's tables start at -5 km, the troposphere's lapse continued: 320.676
    K there; `pressure_altitude` inverts the pressure over -5 to 86 km (measured 1.7e-10 m)
    and refuses a pressure outside it."""
    assert float(standard_atmosphere(-5000.0).temperature) == pytest.approx(320.676, abs=1e-3)
    for z in (-5000.0, -100.0, 0.0, 6096.0, 11000.0, 20000.0, 51000.0, 86000.0):
        assert pressure_altitude(float(standard_atmosphere(z).pressure)) == pytest.approx(
            z, abs=2e-9
        )
    for p in (2.0e5, 0.3):
        with pytest.raises(ValueError, match="outside the standard atmosphere"):
            pressure_altitude(p)
