"""libcosim (DNV's Open Simulation Platform, through `libcosimpy`) runs a study case as the
study wrote it: the bare SSD of `cosim study --plan` beside the plan's `resources/`, loaded
by libcosim's own SSP parser (the step from the SSD's `com.opensimulationplatform`
annotation), and its deck midspan deflection equals `cosim run`'s of the same SSD.

Aligning the two masters (libcosim 0.11, fixed_step_algorithm):
- libcosim initializes by as many rounds of "all units, then every connection" as there are
  units, then steps; `cosim run` propagates outputs to inputs until they settle and then
  steps: the same settled start on this coupling (road → truck → deck, deck → truck).
- Both step Jacobi: every unit on the previous communication point's outputs.
- libcosim counts time in integer nanoseconds; the step (1e-3 s) is a whole number of them.

libcosim 0.11 has no FMI 3.0 (it crashes on an FMI 3.0 FMU): the study's plan uses the FMI
2.0 builds (target/fmu), the only ones handed to it here.
"""
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import FMU_DIR, cosim, cosim_run

libcosim = pytest.importorskip(
    "libcosimpy.CosimExecution",
    reason="libcosimpy is not installed: its wheel (Linux x86-64, CPython 3.11) does not "
           "install here; see tests/python/requirements.txt")

# A short crossing: the HS20-44 at 60 mph starts 10 m before the deck; 0.8 s puts its
# steer axle near midspan.
STUDY = ["--speeds", "60", "--realizations", "1", "--couplings", "two-way",
         "--approach", "10", "--no-side-studies"]
STOP = 0.8


def planned_case(tmp_path):
    """The two-way case's SSD as `cosim study --plan` wrote it, and its step (s)."""
    plan = tmp_path / "plan"
    cosim("study", *STUDY, "--fmu-dir", FMU_DIR, "--plan", plan)
    (ssd,) = plan.rglob("two-way_*.ssd")
    step = None
    for element in ET.parse(ssd).iter():
        if element.tag.endswith("}FixedStepAlgorithm"):
            step = float(element.get("baseStepSize"))
    assert step, f"{ssd} carries no osp:FixedStepAlgorithm step"
    return ssd, step


def libcosim_run(ssd, component, variable, stop, step):
    """libcosim's history of `component.variable` (a Real), one row per step from t = step:
    (times in s, values)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    execution = CosimExecution.from_ssp_file(str(ssd))
    assert execution is not None, f"libcosim refused {ssd}"
    index = execution.slave_index_from_instance_name(component)
    (vr,) = [v.reference for v in execution.slave_variables(index)
             if v.name.decode() == variable]
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    times, values = [], []
    for k in range(1, round(stop / step) + 1):
        assert execution.step(1), f"libcosim failed at step {k}"
        times.append(execution.status().current_time * 1e-9)
        values.append(observer.last_real_values(index, [vr])[0])
    return np.array(times), np.array(values)


def test_libcosim_runs_the_studys_ssd_as_written_and_agrees_with_cosim(tmp_path):
    ssd, step = planned_case(tmp_path)
    times, theirs = libcosim_run(ssd, "bridge", "w_mon", STOP, step)
    ours = cosim_run(ssd, tmp_path / "cosim.csv", STOP, step, "--record", "bridge.w_mon")
    n = round(STOP / step)
    assert len(theirs) == n and len(ours["time"]) == n + 1
    np.testing.assert_allclose(times, ours["time"][1:], rtol=0, atol=1e-9)
    w = ours["bridge.w_mon"][1:]
    # The run is not trivial: the deck deflects by millimetres under the truck.
    assert np.ptp(w) > 1e-3, np.ptp(w)
    # The same compiled units, the same inputs and the same Jacobi schedule: rounding only.
    error = np.max(np.abs(theirs - w))
    assert error <= 1e-12 * np.ptp(w), f"midspan deflection: {error:.3g} of {np.ptp(w):.3g}"
    print("largest difference, of the range:", error / np.ptp(w))


def test_libcosim_reads_the_step_from_the_osp_annotation(tmp_path):
    """libcosim takes the step from the SSD (no step passed): a file it could not read there
    would fail to load or step at libcosim's default instead."""
    ssd, step = planned_case(tmp_path)
    from libcosimpy.CosimExecution import CosimExecution
    execution = CosimExecution.from_ssp_file(str(ssd))
    assert execution is not None
    assert execution.step(3)
    assert abs(execution.status().current_time * 1e-9 - 3 * step) < 1e-12
    assert pathlib.Path(ssd).read_text().count("xmlns:osp=") == 1
