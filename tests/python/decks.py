"""What the fmpy checks of the two deck units share: Wu's plate, an HS20-44's wheel loads, the
input tables, and the comparison with the Rust model (tests/src/reference/bridge_*.rs).

fmpy applies the inputs at t_k, calls fmi2DoStep(t_k, h) and records at t_k+1, so the row at
t_k+1 holds the deflection after a step with the loads of t_k held (the unit's zero-order
hold), read at the positions of t_k. The reference is given exactly those held inputs and the
same step sizes.
"""
import fmpy
import numpy as np

from conftest import fmu_path, reference

# Conversion factors, written out once (DESIGN.md conventions).
FT = 0.3048                      # m
LBF = 4.4482216152605            # N
SLUG = LBF / FT                  # kg
PSF = LBF / FT**2                # Pa
SLUG_PER_FT3 = SLUG / FT**3      # kg/m^3
INCH = 0.0254                    # m

LOADS = 6
INPUTS = [f"{v}[{i}]" for i in range(1, LOADS + 1) for v in ("F", "x", "y")]
OUTPUTS = [f"w[{i}]" for i in range(1, LOADS + 1)] + ["w_mon"]
CONSTANTS = [f"f[{k}]" for k in range(1, 11)] + ["Dxy"]
INTEGERS = ("modes_m", "modes_n", "model", "nx", "ny", "modes")
# bridge_fe's own parameters, which bridge_plate does not have.
FE_ONLY = ("model", "nx", "ny", "modes")

# Wu's plate on 1.5 ft elements with 24 modes (the FE model crate's verification mesh).
WU_MESH = {"model": 1, "nx": 24, "ny": 8, "modes": 24}

# An HS20-44 on the T-beam deck: steer, tractor and trailer axles 14 ft and 30 ft apart,
# wheels 6 ft apart, 4 / 16 / 16 kips per wheel.
HS20 = [(w * 1000.0 * LBF, -back * FT, y * FT)
        for back, w in ((0.0, 4.0), (14.0, 16.0), (44.0, 16.0)) for y in (3.0, -3.0)]


def wu_plate():
    """Wu et al.'s isotropic plate (dissertation table 11) in SI, monitor at the centre."""
    e, nu, h = 4.32e9 * PSF, 0.3, 0.5 * FT
    d = e * h**3 / (12.0 * (1.0 - nu**2))
    return {"a": 36.0 * FT, "b": 12.0 * FT, "h": h, "rho": 15.19 * SLUG_PER_FT3,
            "Dx": d, "Dy": d, "H": d, "D1": nu * d, "nu_xy": nu, "zeta": 0.0,
            "modes_m": 8, "modes_n": 3, "x_mon": 18.0 * FT, "y_mon": 0.0}


def load_table(times, loads):
    """An fmpy input table; `loads` = [(force N, x0 m, speed m/s, y m)] for loads 1.. (rest 0)."""
    dtype = [("time", np.float64)] + [(name, np.float64) for name in INPUTS]
    table = np.zeros(len(times), dtype=dtype)
    table["time"] = times
    for i, (force, x0, speed, y) in enumerate(loads, start=1):
        table[f"F[{i}]"] = force
        table[f"x[{i}]"] = x0 + speed * times
        table[f"y[{i}]"] = y
    return table


def start_values(unit, parameters):
    """fmpy start values of `unit` from a parameter dict (bridge_plate skips FE_ONLY)."""
    out = {}
    for name, value in parameters.items():
        if unit == "bridge_plate" and name in FE_ONLY:
            continue
        if name in INTEGERS:
            value = int(value)
        elif name == "allow_negative_twist":
            value = bool(value)
        out[name] = value
    return out


def simulate(unit, parameters, table, step, stop):
    return fmpy.simulate_fmu(fmu_path(unit), start_time=0.0, stop_time=stop,
                             output_interval=step, input=table,
                             start_values=start_values(unit, parameters),
                             output=OUTPUTS + CONSTANTS)


def compare(unit, parameters, table, result):
    """Reference outputs for the inputs fmpy held over each step; the largest |w| seen."""
    # Row k+1 used the inputs applied at t_k; row 0 (at rest) those of t_0.
    applied = {name: np.concatenate([[table[name][0]], table[name][:-1]]) for name in INPUTS}
    applied["time"] = result["time"]
    expected = reference(unit, parameters, applied)
    peak = max(np.max(np.abs(expected[name])) for name in OUTPUTS)
    for name in OUTPUTS:
        # The same arithmetic on the same inputs and step sizes: agreement to rounding. The
        # bound is 1e-12 of the largest deflection (measured: exact).
        np.testing.assert_allclose(result[name], expected[name], rtol=0, atol=1e-12 * peak,
                                   err_msg=name)
    for name in CONSTANTS:
        np.testing.assert_array_equal(result[name], expected[name][0], err_msg=name)
    return peak


def wu_crossing(unit, parameters):
    """20,000 lb at 36 ft/s on the centre line of Wu's plate, then half a crossing of free
    vibration, 1 ms steps."""
    step, stop = 1e-3, 1.5
    times = np.arange(round(stop / step) + 1) * step
    table = load_table(times, [(20_000.0 * LBF, 0.0, 36.0 * FT, 0.0)])
    result = simulate(unit, parameters, table, step, stop)
    assert np.allclose(result["time"], times, rtol=0, atol=1e-12)
    return table, result


def truck_crossing(unit, parameters):
    """The HS20-44 at 25 m/s from 5 m onto the deck, 2 s at 2 ms; the largest |w| seen."""
    step, speed, stop = 2e-3, 25.0, 2.0
    times = np.arange(round(stop / step) + 1) * step
    table = load_table(times, [(f, x0 + 5.0, speed, y) for f, x0, y in HS20])
    result = simulate(unit, parameters, table, step, stop)
    return compare(unit, parameters, table, result)


def refusal_messages(unit, values):
    """The log messages of an fmpy run of `unit` with start values `values` that must fail."""
    import pytest
    from fmpy.fmi1 import FMICallException

    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    with pytest.raises(FMICallException):
        fmpy.simulate_fmu(fmu_path(unit), stop_time=0.01, output_interval=1e-3,
                          start_values=values, logger=logger)
    return messages
