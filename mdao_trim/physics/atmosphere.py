"""U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), -5 to 86 km geometric.

Below 86 km the standard is seven layers in which the temperature is linear in *geopotential*
altitude ``H``; pressure follows from hydrostatic balance with constant ``g0`` and mean molecular
weight, density from the ideal gas law, the speed of sound from ``sqrt(gamma R T)`` and the
dynamic viscosity from Sutherland's law (the standard's Eq 51). Geometric altitude ``z`` (what
an altimeter table in metres or feet lists, and what the paper's "20,000 ft" means) is turned
into ``H = r0 z / (r0 + z)`` first. The returned temperature is the standard's molecular-scale
temperature; it equals the kinetic one below 80 km and exceeds it by at most 0.04 % at 86 km
(pressure and density are exact, being defined through it).
"""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

G0 = 9.80665  # m/s^2, standard gravity
R_STAR = 8.31432  # J/(mol K), the 1976 standard's universal gas constant (not CODATA)
M0 = 28.9644e-3  # kg/mol, sea-level mean molecular weight
R_AIR = R_STAR / M0  # J/(kg K), 287.053
GAMMA = 1.4
R0_EARTH = 6356766.0  # m, effective Earth radius for the geopotential conversion
SUTHERLAND_BETA = 1.458e-6  # kg/(m s K^0.5)
SUTHERLAND_S = 110.4  # K

T_SL = 288.15  # K
P_SL = 101325.0  # Pa

# Layer bases in geopotential metres and the temperature gradient above each base (K/m).
_H_BASE = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0])
_LAPSE = np.array([-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3])
H_MAX = 84852.0  # m geopotential, the top of the seventh layer (86 km geometric)
Z_MAX = 86000.0  # m geometric
Z_MIN = -5000.0  # m geometric: the standard's tables start there (the troposphere's lapse)

FT = 0.3048  # m, exact
LBF = 4.4482216152605  # N, exact
SLUG = LBF / FT  # kg


def _layer_bases():
    """Base temperature and pressure of every layer, integrated upward from sea level."""
    t_base = [T_SL]
    p_base = [P_SL]
    for i in range(len(_H_BASE) - 1):
        dh = _H_BASE[i + 1] - _H_BASE[i]
        t_base.append(t_base[i] + _LAPSE[i] * dh)
        p_base.append(p_base[i] * _pressure_ratio(t_base[i], _LAPSE[i], dh))
    return np.array(t_base), np.array(p_base)


def _pressure_ratio(t_base, lapse, dh):
    """p/p_base a height ``dh`` above a layer base (isothermal where the gradient is zero)."""
    lapse = np.asarray(lapse, dtype=float)
    isothermal = lapse == 0.0
    safe = np.where(isothermal, 1.0, lapse)
    gradient = (t_base / (t_base + safe * dh)) ** (G0 / (R_AIR * safe))
    return np.where(isothermal, np.exp(-G0 * dh / (R_AIR * t_base)), gradient)


_T_BASE, _P_BASE = _layer_bases()


def geopotential_altitude(z):
    """Geopotential altitude [m'] of a geometric altitude ``z`` [m]."""
    z = np.asarray(z, dtype=float)
    return R0_EARTH * z / (R0_EARTH + z)


def geometric_altitude(h):
    """Geometric altitude [m] of a geopotential altitude ``h`` [m']."""
    h = np.asarray(h, dtype=float)
    return R0_EARTH * h / (R0_EARTH - h)


def sutherland_viscosity(temperature):
    """Dynamic viscosity of air [Pa s] at ``temperature`` [K], Sutherland's law (1976 constants)."""
    t = np.asarray(temperature, dtype=float)
    if not np.all(np.isfinite(t)) or np.any(t <= 0.0):
        raise ValueError(
            f"sutherland_viscosity: temperature {temperature!r} K must be finite and > 0 "
            "(an absolute temperature)"
        )
    return SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S)


@dataclass(frozen=True)
class AtmosphereState:
    """Standard-atmosphere properties, each an array of the input altitude's shape (SI).

    Attributes
    ----------
    temperature : K
    pressure : Pa
    density : kg/m^3
    speed_of_sound : m/s
    viscosity : Pa s (dynamic)
    """

    temperature: np.ndarray
    pressure: np.ndarray
    density: np.ndarray
    speed_of_sound: np.ndarray
    viscosity: np.ndarray

    @property
    def kinematic_viscosity(self):
        """Kinematic viscosity [m^2/s]."""
        return self.viscosity / self.density


def standard_atmosphere(altitude, geopotential=False):
    """U.S. Standard Atmosphere 1976 at ``altitude`` [m], vectorized.

    Parameters
    ----------
    altitude : float or array_like
        Altitude in metres, geometric (default, -5,000 to 86,000 m) or geopotential
        (``geopotential=True``, -5,004 to 84,852 m').
    geopotential : bool
        Whether ``altitude`` is geopotential rather than geometric.

    Returns
    -------
    AtmosphereState

    Raises
    ------
    ValueError
        If an altitude lies outside the range above (or is not finite).
    """
    alt = np.asarray(altitude, dtype=float)
    bottom = float(geopotential_altitude(Z_MIN)) if geopotential else Z_MIN
    top, kind = (H_MAX, "geopotential") if geopotential else (Z_MAX, "geometric")
    if not np.all(np.isfinite(alt)) or np.any(alt < bottom) or np.any(alt > top):
        raise ValueError(
            f"standard_atmosphere: {kind} altitude must lie in [{bottom:.0f}, {top:.0f}] m "
            f"(U.S. Standard Atmosphere 1976, -5 to 86 km); got {altitude!r}"
        )
    h = alt if geopotential else geopotential_altitude(alt)
    # Geometric 86 km maps a hair above the rounded 84.852 km; it stays in the top layer.
    layer = np.clip(np.searchsorted(_H_BASE, h, side="right") - 1, 0, len(_H_BASE) - 1)
    dh = h - _H_BASE[layer]
    t = _T_BASE[layer] + _LAPSE[layer] * dh
    p = _P_BASE[layer] * _pressure_ratio(_T_BASE[layer], _LAPSE[layer], dh)
    return AtmosphereState(
        temperature=t,
        pressure=p,
        density=p / (R_AIR * t),
        speed_of_sound=np.sqrt(GAMMA * R_AIR * t),
        viscosity=sutherland_viscosity(t),
    )


@dataclass(frozen=True)
class StandardDayCondition:
    """Free-stream state in the Goland studies' units (lbf, ft, slug, s).

    Attributes
    ----------
    q : lbf/ft^2, dynamic pressure ``rho V^2 / 2``
    density : slug/ft^3
    velocity : ft/s
    reynolds_per_ft : 1/ft, ``rho V / mu``
    temperature : K, static
    mach : -
    """

    q: np.ndarray
    density: np.ndarray
    velocity: np.ndarray
    reynolds_per_ft: np.ndarray
    temperature: np.ndarray
    mach: np.ndarray


def flight_condition(altitude_ft, mach):
    """Standard-day flight condition at a geometric altitude in feet and a Mach number.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude [ft], -16,404 to 282,152 ft (-5 to 86 km).
    mach : float or array_like
        Free-stream Mach number, >= 0; broadcast against ``altitude_ft``.

    Returns
    -------
    StandardDayCondition
    """
    mach = np.asarray(mach, dtype=float)
    if not np.all(np.isfinite(mach)) or np.any(mach < 0.0):
        raise ValueError(f"flight_condition: Mach number must be finite and >= 0; got {mach!r}")
    atm = standard_atmosphere(np.asarray(altitude_ft, dtype=float) * FT)
    v = mach * atm.speed_of_sound
    return StandardDayCondition(
        q=0.5 * atm.density * v**2 * FT**2 / LBF,
        density=atm.density * FT**3 / SLUG,
        velocity=v / FT,
        reynolds_per_ft=atm.density * v / atm.viscosity * FT,
        temperature=atm.temperature,
        mach=np.broadcast_to(mach, v.shape).copy(),
    )


def pressure_altitude(pressure) -> float:
    """Geometric altitude [m] at which the standard atmosphere has static ``pressure`` [Pa].

    Raises
    ------
    ValueError
        A pressure outside the standard's -5 to 86 km.
    """
    p = float(pressure)
    top, bottom = (float(standard_atmosphere(z).pressure) for z in (Z_MAX, Z_MIN))
    if not top <= p <= bottom:
        raise ValueError(
            f"static pressure {p:.6g} Pa is outside the standard atmosphere's {top:.4g} - "
            f"{bottom:.6g} Pa (-5 to 86 km)"
        )
    # pressure falls monotonically with altitude: one bracketed root
    return float(brentq(lambda z: float(standard_atmosphere(z).pressure) - p, Z_MIN, Z_MAX,
                        xtol=1e-9, rtol=4 * np.finfo(float).eps))  # fmt: skip
