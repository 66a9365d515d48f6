"""Atmosphere and airspeeds: numpy in, dict of arrays out, equal to the CLI's JSON."""

import time

import numpy as np
import pytest

import skyward


def test_atmosphere_matches_the_cli_and_us1976(cli_json):
    h = np.array([0.0, 5000.0, 11000.0, 20000.0, 47000.0])
    a = skyward.atmosphere(h)
    for i, hm in enumerate(h):
        code, j, _ = cli_json("atmos", "--alt-m", hm)
        assert code == 0
        for key in ("temperature_k", "pressure_pa", "density_kg_m3", "speed_of_sound_m_s"):
            assert a[key][i] == j[key], key
    # US 1976 sea level and tropopause, independent constants.
    assert a["temperature_k"][0] == 288.15
    assert a["pressure_pa"][0] == 101325.0
    assert abs(a["temperature_k"][2] - (288.15 - 6.5 * 11.0 * 6356.766 / (6356.766 + 11.0))) < 1e-9
    # a = sqrt(gamma R T)
    assert np.allclose(a["speed_of_sound_m_s"], np.sqrt(1.4 * 287.05287 * a["temperature_k"]), rtol=1e-6)


def test_isa_deviation_and_seed_fast_model(cli_json):
    hot = skyward.atmosphere([3000.0], isa_dev_k=15.0)
    code, j, _ = cli_json("atmos", "--alt-m", 3000, "--isa-dev-k", 15)
    assert code == 0 and hot["temperature_k"][0] == j["temperature_k"]
    fast = skyward.atmosphere([3000.0], model="seed000-fast")
    code, j, _ = cli_json("atmos", "--alt-m", 3000, "--model", "seed000-fast")
    assert code == 0 and fast["density_kg_m3"][0] == j["density_kg_m3"]


def test_airspeed_broadcasts_and_matches_the_cli(cli_json):
    v = skyward.airspeed(3048.0, cas_kt=[250.0, 300.0])
    for i, cas in enumerate((250.0, 300.0)):
        code, j, _ = cli_json("airspeed", "--alt-m", 3048, "--cas-kt", cas)
        assert code == 0
        for key in ("tas_kt", "eas_kt", "cas_kt", "mach", "qbar_pa"):
            assert v[key][i] == j[key], key
    m = skyward.airspeed([0.0, 11000.0], mach=0.8)
    # At sea level TAS = M·a0 = 0.8·661.4788 kt.
    assert abs(m["tas_kt"][0] - 0.8 * 340.29410779 / 0.514444) < 1e-3
    assert m["cas_kt"][0] == pytest.approx(m["tas_kt"][0], rel=1e-12)


def test_bad_input_raises_data_error_with_the_cli_message(cli_json):
    with pytest.raises(skyward.DataError) as e:
        skyward.atmosphere([0.0, 1.0e7])
    assert "altitude_m" in str(e.value)
    assert isinstance(e.value, ValueError)
    with pytest.raises(skyward.DataError) as e:
        skyward.atmosphere([0.0], isa_dev_k=500.0)
    code, _, err = cli_json("atmos", "--alt-m", 0, "--isa-dev-k", 500)
    assert code == 2 and str(e.value) in err
    with pytest.raises(skyward.DataError):
        skyward.atmosphere([0.0], model="martian")
    with pytest.raises(ValueError):
        skyward.airspeed(0.0, cas_kt=250.0, mach=0.5)


def test_a_million_altitudes_quickly():
    h = np.linspace(0.0, 20000.0, 1_000_000)
    skyward.atmosphere(h[:1000])
    t = time.perf_counter()
    a = skyward.atmosphere(h)
    elapsed = time.perf_counter() - t
    assert a["pressure_pa"].shape == (1_000_000,)
    assert np.all(np.diff(a["pressure_pa"]) < 0)
    print(f"skyward.atmosphere on 1e6 altitudes: {elapsed * 1e3:.1f} ms")
