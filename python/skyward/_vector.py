"""Vectorised atmosphere and airspeeds."""

import numpy as np

from . import _skyward

__all__ = ["airspeed", "atmosphere"]


def _array(x, name):
    a = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
    if a.ndim > 1:
        raise ValueError(f"{name}: expected a scalar or a 1-D array, got shape {a.shape}")
    return a


def atmosphere(altitude_m, model="us1976", isa_dev_k=0.0):
    """The atmosphere at geometric altitudes (m): a dict of arrays ``temperature_k,
    pressure_pa, density_kg_m3, speed_of_sound_m_s, dynamic_viscosity_pa_s``.

    ``model`` is ``"us1976"`` (US Standard Atmosphere 1976, ISA+``isa_dev_k``) or
    ``"seed000-fast"`` (seed 000's fast fits). Altitudes outside the model's range raise
    :class:`skyward.DataError`. A scalar gives arrays of length 1.
    """
    h = np.atleast_1d(_array(altitude_m, "altitude_m"))
    return _skyward.atmosphere(h, model, float(isa_dev_k))


def airspeed(altitude_m, cas_kt=None, mach=None, tas_kt=None, eas_kt=None, isa_dev_k=0.0):
    """Every airspeed from exactly one given speed at geometric altitudes (m), US 1976:
    a dict of arrays ``tas_kt, eas_kt, cas_kt, mach, qbar_pa`` (numpy broadcasting between
    the altitude and the speed)."""
    given = {k: v for k, v in dict(cas_kt=cas_kt, mach=mach, tas_kt=tas_kt, eas_kt=eas_kt).items() if v is not None}
    if len(given) != 1:
        raise ValueError("airspeed: give exactly one of cas_kt, mach, tas_kt, eas_kt")
    (kind, value), = given.items()
    h, v = np.broadcast_arrays(np.atleast_1d(_array(altitude_m, "altitude_m")), np.atleast_1d(_array(value, kind)))
    return _skyward.airspeed(np.ascontiguousarray(h), kind, np.ascontiguousarray(v), float(isa_dev_k))
