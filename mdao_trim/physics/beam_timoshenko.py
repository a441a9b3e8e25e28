"""CBAR with NASTRAN's extras: shear flexibility (PBAR K1, K2), I12, pin flags, mass.

Same element axes, DOF order and rigid offsets as :mod:`mdao_trim.physics.beam` (x from end A
to end B, y in the plane of x and v, plane 1 = x-y with E*I1, plane 2 = x-z with E*I2). With
PA = PB = blank, K1 = K2 = blank (0 here) and I12 = 0 the stiffness equals beam.py's
``sum(s_k * bar_unit_stiffness)`` and the lumped mass is beam.py's ``bar_lumped_mass``.

Formulation (a uniform bar, as NASTRAN's CBAR): the end-B flexibility of the bar clamped at A,
with bending compliance ``(E D)^-1``, ``D = [[I1, I12], [I12, I2]]`` (M1 = E (I1 v'' + I12 w''),
M2 = E (I12 v'' + I2 w'')) and shear compliance ``1 / (K G A)`` per plane, inverted in closed
form and spread to both ends by equilibrium. K = 0 is a rigid shear plane (PBAR K blank).
Pin flags release end DOF in element axes by static condensation, one DOF after the other as
NASTRAN does (a DOF left without stiffness is just zeroed), before the offsets.

The element forces and stresses of these bars are `bar_recovery`'s.

Every function takes one element or a batch on leading axes, as beam.py.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from mdao_trim.physics.beam import bar_lumped_mass, bar_transform, skew
from mdao_trim.physics.laminate import real_or_complex

# Plane variables (v, w, phi1, phi2) of an end sit on DOF T2, T3, R3, R2 with phi2 = -R2.
_PLANE_DOF = np.array([1, 2, 5, 4])
_PLANE_SIGN = np.array([1.0, 1.0, 1.0, -1.0])
_PLANE_FLIP = np.outer(_PLANE_SIGN, _PLANE_SIGN)


class BarProperties(NamedTuple):
    """PBAR data with its MAT1 moduli; arrays broadcasting over the elements.

    K1, K2 = 0 means no shear flexibility (the PBAR blank); a PBEAM's default is 1.0.
    """

    E: np.ndarray  #: Young's modulus (force/length^2)
    G: np.ndarray  #: shear modulus
    A: np.ndarray  #: area (length^2)
    I1: np.ndarray  #: int y^2 dA (plane 1), length^4
    I2: np.ndarray  #: int z^2 dA (plane 2)
    J: np.ndarray  #: torsion constant
    I12: np.ndarray | float = 0.0  #: int y z dA
    K1: np.ndarray | float = 0.0  #: shear area / A, plane 1
    K2: np.ndarray | float = 0.0  #: shear area / A, plane 2


def _arr(x) -> np.ndarray:
    """A float array, or a complex one (a complex step of `property_sizing`)."""
    return real_or_complex(x)


def _t(a: np.ndarray) -> np.ndarray:
    """Transpose of the last two axes."""
    return np.swapaxes(a, -1, -2)


def _inv2(a: np.ndarray) -> np.ndarray:
    """Inverse of (..., 2, 2) matrices in closed form."""
    det = a[..., 0, 0] * a[..., 1, 1] - a[..., 0, 1] * a[..., 1, 0]
    out = np.empty_like(a)
    out[..., 0, 0], out[..., 1, 1] = a[..., 1, 1], a[..., 0, 0]
    out[..., 0, 1], out[..., 1, 0] = -a[..., 0, 1], -a[..., 1, 0]
    return out / det[..., None, None]


def bending_rigidity(E, I1, I2, I12=0.0) -> np.ndarray:
    """E D with D = [[I1, I12], [I12, I2]]: (M1, M2) = E D (v'', w''); shape (..., 2, 2)."""
    E, I1, I2, I12 = np.broadcast_arrays(_arr(E), _arr(I1), _arr(I2), _arr(I12))
    return E[..., None, None] * np.stack([np.stack([I1, I12], -1), np.stack([I12, I2], -1)], -2)


def shear_compliance(G, A, K) -> np.ndarray:
    """1 / (K G A) per plane, 0 where K = 0 (rigid in shear); K and the result (..., 2)."""
    gak = _arr(G)[..., None] * _arr(A)[..., None] * _arr(K)
    return np.divide(1.0, gak, out=np.zeros(np.shape(gak), gak.dtype), where=gak != 0)


def uniform_end_stiffness(length, p: BarProperties) -> np.ndarray:
    """Stiffness of end B of a uniform bar clamped at end A, element axes; (..., 6, 6).

    In the plane variables (v, w; phi1 = R3, phi2 = -R2) the flexibility is
    [[L^3/3 C + L S, L^2/2 C], [L^2/2 C, L C]] with C = (E D)^-1, S the shear compliance; its
    inverse is [[Q, -L/2 Q], [-L/2 Q, E D / L + L^2/4 Q]] with Q = (L^3/12 C + L S)^-1.
    """
    L = _arr(length)
    ed = bending_rigidity(p.E, p.I1, p.I2, p.I12)
    s = shear_compliance(p.G, p.A, np.stack(np.broadcast_arrays(_arr(p.K1), _arr(p.K2)), -1))
    shape = np.broadcast_shapes(L.shape, ed.shape[:-2], s.shape[:-1])
    L = np.broadcast_to(L, shape)[..., None, None]
    ed = np.broadcast_to(ed, shape + (2, 2))
    # Q = E D (L^3/12 I + L S E D)^-1: one inversion, diagonal (exact) without shear.
    x = L**3 / 12.0 * np.eye(2) + L * np.broadcast_to(s, shape + (2,))[..., :, None] * ed
    q = ed @ _inv2(x)
    q = 0.5 * (q + _t(q))
    kp = np.zeros(shape + (4, 4), q.dtype)
    kp[..., :2, :2] = q
    kp[..., :2, 2:] = kp[..., 2:, :2] = -0.5 * L * q
    kp[..., 2:, 2:] = ed / L + 0.25 * L**2 * q
    k = np.zeros(shape + (6, 6), np.result_type(q, _arr(p.A), _arr(p.J)))
    k[..., _PLANE_DOF[:, None], _PLANE_DOF] = kp * _PLANE_FLIP
    k[..., 0, 0] = np.broadcast_to(_arr(p.E) * _arr(p.A), shape) / L[..., 0, 0]
    k[..., 3, 3] = np.broadcast_to(_arr(p.G) * _arr(p.J), shape) / L[..., 0, 0]
    return k


def expand_end_stiffness(k_bb, length) -> np.ndarray:
    """12x12 element stiffness from the end-B stiffness of the bar clamped at A; (..., 12, 12).

    Equilibrium: P_A = -H P_B with H = [[I, 0], [L skew(x), I]], so
    K = [[H K H^T, -H K], [-K H^T, K]] on (end A, end B) element DOF.
    """
    k_bb = _arr(k_bb)
    L = _arr(length)
    h = np.broadcast_to(np.eye(6), np.broadcast_shapes(L.shape, k_bb.shape[:-2]) + (6, 6)).copy()
    h[..., 3:, :3] = L[..., None, None] * skew(np.array([1.0, 0.0, 0.0]))
    hk = h @ k_bb
    top = np.concatenate([hk @ _t(h), -hk], axis=-1)
    return np.concatenate([top, np.concatenate([-_t(hk), k_bb], axis=-1)], axis=-2)


def pin_mask(pa=None, pb=None) -> np.ndarray:
    """Released element DOF of the pin flags PA, PB (digits 1-6, or blank/0); bool (..., 12)."""

    def digits(flags):
        flags = np.atleast_1d(np.asarray(flags if flags is not None else 0, dtype=object))
        out = np.zeros(flags.shape + (6,), dtype=bool)
        for idx, f in np.ndenumerate(flags):
            text = "" if f is None else str(f).strip()
            text = "" if text in ("0", "") else text
            if not set(text) <= set("123456"):
                raise ValueError(f"pin flag {f!r}: digits 1-6 only")
            out[idx + (np.array([int(c) - 1 for c in text], dtype=int),)] = True
        return out

    a, b = np.broadcast_arrays(digits(pa), digits(pb))
    mask = np.concatenate([a, b], axis=-1)
    return mask[0] if np.ndim(pa) == 0 and np.ndim(pb) == 0 else mask


def release(k, mask, m=None, rtol: float = 1e-12):
    """Static condensation of the released DOF, one after the other (NASTRAN's pin flags).

    Parameters
    ----------
    k : ndarray (..., n, n)
        Element stiffness in element axes at the bar ends.
    mask : ndarray of bool (..., n)
        Released DOF (see `pin_mask`).
    m : ndarray (..., n, n), optional
        A coupled mass reduced by the same condensation: ``T^T m T``, ``u_j = -K_jc u_c / K_jj``.
    rtol : float
        A released DOF whose diagonal is below ``rtol`` times the element's largest has no
        stiffness left (e.g. both torsion ends released): its row and column are only zeroed.

    Returns
    -------
    k : ndarray (..., n, n), or (k, m) when ``m`` is given
        Released rows and columns are zero, so those end loads are zero.
    """
    dtype = np.result_type(k, np.float64, *([] if m is None else [m]))  # complex: a step
    k = np.array(k, dtype=dtype)
    mask = np.broadcast_to(mask, k.shape[:-1])
    m = None if m is None else np.array(np.broadcast_to(m, k.shape), dtype=dtype)
    scale = np.abs(np.diagonal(k, axis1=-2, axis2=-1).real).max(axis=-1)
    for j in np.flatnonzero(mask.reshape(-1, k.shape[-1]).any(axis=0)):
        sel = mask[..., j]
        kjj = k[..., j, j]
        live = sel & (np.abs(kjj.real) > rtol * scale)
        f = np.divide(1.0, kjj, out=np.zeros_like(kjj), where=live)
        row = k[..., j, :].copy()
        if m is not None:
            t = -row * f[..., None]  # u = (I + e_j t^T) u_c
            t[..., j] = 0.0
            mt = m + m[..., :, j, None] * t[..., None, :]
            m = mt + t[..., :, None] * mt[..., j, None, :]
            m[..., j, :] = np.where(sel[..., None], 0.0, m[..., j, :])
            m[..., :, j] = np.where(sel[..., None], 0.0, m[..., :, j])
        k = k - f[..., None, None] * k[..., :, j, None] * row[..., None, :]
        k[..., j, :] = np.where(sel[..., None], 0.0, k[..., j, :])
        k[..., :, j] = np.where(sel[..., None], 0.0, k[..., :, j])
    return k if m is None else (k, m)


def cbar_local_stiffness(length, p: BarProperties, pa=None, pb=None) -> np.ndarray:
    """CBAR stiffness in element axes at the bar ends (after offsets); (..., 12, 12)."""
    k = expand_end_stiffness(uniform_end_stiffness(length, p), length)
    mask = pin_mask(pa, pb)
    return release(k, mask) if mask.any() else k


def cbar_stiffness(xa, xb, v, wa, wb, p: BarProperties, pa=None, pb=None) -> np.ndarray:
    """CBAR stiffness at the grid DOF in basic, shape (..., 12, 12).

    Parameters
    ----------
    xa, xb, v, wa, wb : ndarray (..., 3)
        Grid positions, orientation vector and offsets in basic, as `beam.bar_transform`.
    p : BarProperties
        Section and material; arrays of shape (...,).
    pa, pb : str or int or array of them, optional
        Pin flags (element DOF released at end A / B, e.g. ``"456"``).
    """
    length, gamma = bar_transform(xa, xb, v, wa, wb)
    return _t(gamma) @ cbar_local_stiffness(length, p, pa, pb) @ gamma


def consistent_mass_local(length, mass_per_length, polar=0.0) -> np.ndarray:
    """Coupled (consistent) mass of a uniform bar in element axes; (..., 12, 12), mass unit.

    Linear shape functions for the axial and torsional motion, Hermite cubics for the lateral
    ones (no rotary inertia of bending). Not measured against NASTRAN (no COUPMASS reference):
    COSMIC's bar takes (175, 35) / 420 m L for the axial terms, not these (140, 70) / 420.
    ``polar`` is the torsional inertia per length (rho (I1 + I2) + NSI, mass*length); 0
    leaves torsion massless.
    """
    L = _arr(length)
    mu, pol = np.broadcast_arrays(_arr(mass_per_length) * L, _arr(polar) * L)
    shape = np.broadcast_shapes(L.shape, mu.shape)
    Lb = np.broadcast_to(L, shape)[..., None, None]
    line = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
    lat = np.array([[156.0, 0, 54, 0], [0, 0, 0, 0], [54, 0, 156, 0], [0, 0, 0, 0]])
    lat = lat + Lb * np.array(
        [[0.0, 22, 0, -13], [22, 0, 13, 0], [0, 13, 0, -22], [-13, 0, -22, 0]]
    )
    lat = lat + Lb**2 * np.array([[0.0, 0, 0, 0], [0, 4, 0, -3], [0, 0, 0, 0], [0, -3, 0, 4]])
    lat = np.broadcast_to(mu, shape)[..., None, None] * lat / 420.0
    m = np.zeros(shape + (12, 12), np.result_type(mu, pol))
    flip = np.outer([1.0, -1.0, 1.0, -1.0], [1.0, -1.0, 1.0, -1.0])
    for dofs, block in (
        ([0, 6], np.broadcast_to(mu, shape)[..., None, None] * line),
        ([3, 9], np.broadcast_to(pol, shape)[..., None, None] * line),
        ([1, 5, 7, 11], lat),
        ([2, 4, 8, 10], lat * flip),  # R2 = -w'
    ):
        m[..., np.array(dofs)[:, None], dofs] = block
    return m


def cbar_mass(
    xa, xb, v, wa, wb, mass_per_length, *, coupled=False, polar=0.0, wtmass=1.0, released=None
) -> np.ndarray:
    """CBAR mass at the grid DOF in basic (WTMASS applied), shape (..., 12, 12).

    Lumped (NASTRAN's default, COUPMASS <= 0): beam.py's ``bar_lumped_mass`` (half the mass at
    each offset end, no rotary inertia; pin flags do not change it). Coupled (COUPMASS > 0):
    `consistent_mass_local` through the offsets, reduced by the pin flags' condensation when
    ``released = (k_local, mask)`` is given (as NASTRAN reduces its coupled bar mass).
    ``mass_per_length`` is rho A + NSM.
    """
    if not coupled:
        if np.iscomplexobj(mass_per_length):  # linear in it (beam.py's kernel is real)
            mu = np.asarray(mass_per_length)
            re, im = (bar_lumped_mass(xa, xb, wa, wb, x, wtmass) for x in (mu.real, mu.imag))
            return re + 1j * im
        return bar_lumped_mass(xa, xb, wa, wb, mass_per_length, wtmass)
    length, gamma = bar_transform(xa, xb, v, wa, wb)
    m = consistent_mass_local(length, mass_per_length, polar) * wtmass
    if released is not None:
        m = release(released[0], released[1], m)[1]
    return _t(gamma) @ m @ gamma
