"""Every packaged FMU validates in fmpy and reproduces the Rust model when fmpy drives it."""
import ctypes
import pathlib

import fmpy
import fmpy.validation
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import UNITS, fmu_path, reference


@pytest.mark.parametrize("unit", UNITS)
def test_validates_without_problems(unit):
    problems = fmpy.validation.validate_fmu(fmu_path(unit))
    assert problems == []


def wheel_table(times, speed, x0):
    """An fmpy input table: six wheels of a truck moving at `speed` from positions `x0`."""
    dtype = [("time", np.float64)] + [(f"x[{i}]", np.float64) for i in range(1, 7)]
    table = np.zeros(len(times), dtype=dtype)
    table["time"] = times
    for i in range(6):
        table[f"x[{i + 1}]"] = x0[i] + speed * times
    return table


# Wheel positions like the HS20-44: steer axle, tractor axle 14 ft back, trailer 30 ft more.
X0 = [60.0, 60.0, 55.73, 55.73, 46.59, 46.59]


@pytest.mark.parametrize("parameters", [
    {},  # the dissertation's very good road, recursive filter, one track
    {"method": 2, "seed": 7, "tracks": 2},
    {"A": 16e-6, "seed": 3, "detrend": 1, "tracks": 2},
    {"iso_class": 3, "method": 2, "length": 300.0, "samples": 3000, "x_start": -20.0},
])
def test_road_reproduces_the_rust_model(parameters):
    step = 0.01
    times = np.arange(101) * step
    table = wheel_table(times, 20.0, X0)
    start_values = {k: (bool(v) if k == "detrend" else v) for k, v in parameters.items()}
    result = fmpy.simulate_fmu(fmu_path("road"), start_time=0.0, stop_time=1.0,
                               output_interval=step, input=table, start_values=start_values,
                               output=[f"z[{i}]" for i in range(1, 7)])
    assert np.allclose(result["time"], times, rtol=0, atol=1e-12)
    # fmpy sets inputs at t_k, steps, then records at t_k+1: the road has direct
    # feedthrough, so the row at t_k+1 holds z(x(t_k)). Row 0 holds z(x(t_0)).
    applied = {name: np.concatenate([[table[name][0]], table[name][:-1]])
               for name in table.dtype.names if name != "time"}
    expected = reference("road", parameters, applied)
    for name, values in expected.items():
        # The same arithmetic on the same inputs: agreement to rounding only.
        np.testing.assert_allclose(result[name], values, rtol=0, atol=1e-12, err_msg=name)
    if parameters.get("tracks") == 2:
        assert not np.allclose(result["z[1]"], result["z[2]"]), "independent tracks differ"
    else:
        np.testing.assert_array_equal(result["z[1]"], result["z[2]"])


@pytest.mark.parametrize("name, value, needle", [
    ("A", -1.0, "roughness"),
    ("samples", 1, "samples = 1"),
    ("method", 5, "method"),
    ("iso_class", 9, "iso_class"),
    ("length", 0.0, "length"),
])
def test_road_refuses_bad_parameters_at_initialization(name, value, needle):
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    with pytest.raises(FMICallException):
        fmpy.simulate_fmu(fmu_path("road"), stop_time=0.1, output_interval=0.01,
                          start_values={name: value}, logger=logger)
    # Refused where it is first known to be wrong: at fmi2SetReal/Integer when outside the
    # range the description declares (min/max), else when the unit is built.
    assert any(("fmi2ExitInitializationMode" in m and needle in m)
               or (f"{name} = " in m and "outside its declared range" in m)
               for m in messages), messages


def test_road_refuses_a_wheel_off_the_profile():
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    table = wheel_table(np.arange(4) * 0.5, 200.0, X0)  # x[1] = 260 m > 256 m at t = 1
    with pytest.raises(FMICallException):
        fmpy.simulate_fmu(fmu_path("road"), stop_time=1.5, output_interval=0.5, input=table,
                          logger=logger)
    assert any("wheel x[1]" in m and "256" in m for m in messages), messages


# fmi2Logger as the FMUs call it: the format "%s" and the message as its one variadic
# argument, which the x86-64 calling convention passes like a sixth fixed one.
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                          ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ctypes.c_void_p),
                ("freeMemory", ctypes.c_void_p), ("stepFinished", ctypes.c_void_p),
                ("componentEnvironment", ctypes.c_void_p)]


def test_instantiate_reads_fmu_type_as_an_int_and_refuses_out_of_range_values(tmp_path):
    """fmuType is a C enum: ctypes passes raw ints to the packaged road.so. Only 1
    (fmi2CoSimulation) instantiates; 0 (Model Exchange) and values no enumerator has are
    refused with a message and NULL (they used to instantiate as Co-Simulation)."""
    md = fmpy.read_model_description(fmu_path("road"))
    unzipped = fmpy.extract(fmu_path("road"), str(tmp_path))
    lib = ctypes.CDLL(str(pathlib.Path(unzipped) / "binaries" / "linux64" / "road.so"))
    instantiate = lib.fmi2Instantiate
    instantiate.restype = ctypes.c_void_p
    instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                            ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    messages = []

    def log(_env, _name, status, category, _fmt, message):
        messages.append((status, category.decode(), message.decode()))

    callbacks = Callbacks(logger=LOGGER(log))
    guid = md.guid.encode()
    for fmu_type in (2, 7, -3, 0):
        assert instantiate(b"road1", fmu_type, guid, b"", ctypes.byref(callbacks), 0, 0) is None
        status, category, message = messages[-1]
        assert (status, category) == (3, "logStatusError")
        assert f"got fmuType = {fmu_type}" in message, message
    component = instantiate(b"road1", 1, guid, b"", ctypes.byref(callbacks), 0, 0)
    assert component is not None, messages
    lib.fmi2FreeInstance(component)
