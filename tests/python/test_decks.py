"""fmpy drives bridge_plate.fmu and bridge_fe.fmu with moving loads and reproduces the Rust
models; bridge_fe's orthotropic plate (model 1) agrees with bridge_plate's Levy plate on Wu's
case. The schedule and the comparison are in decks.py."""
import numpy as np
import pytest

from decks import FT, INCH, LBF, WU_MESH, compare, refusal_messages, truck_crossing, \
    wu_crossing, wu_plate

# Wu's plate as each unit takes it: bridge_plate by 8 x 3 Levy modes, bridge_fe on WU_MESH.
WU = {"bridge_plate": wu_plate(), "bridge_fe": {**wu_plate(), **WU_MESH}}


@pytest.mark.parametrize("unit", WU)
def test_wu_crossing_reproduces_the_rust_model(unit):
    parameters = WU[unit]
    table, result = wu_crossing(unit, parameters)
    compare(unit, parameters, table, result)
    # The physics behind it: the largest centre deflection against table 11 (Wu et al.
    # 0.466 in, the dissertation 0.492 in; the plate with a first-order hold gives 0.4856 in,
    # the FE deck 0.48563 in).
    w_max = np.max(result["w_mon"]) / INCH
    assert abs(w_max - 0.466) / 0.466 < 0.10, w_max
    assert abs(w_max - 0.4856) / 0.4856 < 0.01, w_max
    # Under the load: zero where it enters and once it has left the deck (x > a).
    assert result["w[1]"][0] == 0.0
    off = table["x[1]"][:-1] > parameters["a"]
    assert np.all(result["w[1]"][1:][off] == 0.0) and np.any(off)
    # Positive under the load while on the deck; at the exit edge the FE deck's deflection is
    # zero to round-off (-1.8e-20 m seen), so the bound is relative to the peak.
    under = result["w[1]"][1:][~off][1:]
    assert np.all(under > -1e-12 * np.max(under))


def test_fe_plate_and_levy_plate_agree_on_wu_case():
    """The maximum centre deflection of Wu's crossing by bridge_fe (model 1, FE) and by
    bridge_plate (Levy series, 8 x 3 modes), both through fmpy with the same held loads: within
    2 % (measured: 0.48563 in against 0.48562 in, +0.0015 %)."""
    _, fe = wu_crossing("bridge_fe", WU["bridge_fe"])
    _, plate = wu_crossing("bridge_plate", WU["bridge_fe"])
    fe_max, plate_max = np.max(fe["w_mon"]) / INCH, np.max(plate["w_mon"]) / INCH
    assert abs(fe_max - plate_max) / plate_max < 0.02, (fe_max, plate_max)
    # Tighter than the bar: FE and Levy solve the same plate equations.
    assert abs(fe_max - plate_max) / plate_max < 1e-3, (fe_max, plate_max)
    # And both near the dissertation's table 11 (Wu et al. 0.466 in).
    assert abs(fe_max - 0.466) / 0.466 < 0.10, fe_max
    # The lowest frequencies agree too (FE conforming elements: slightly stiff).
    np.testing.assert_allclose(fe["f[1]"][0], plate["f[1]"][0], rtol=0.01)


@pytest.mark.parametrize("unit, parameters", [
    # the unit's defaults: chapter VII T-beam deck, D1 = 0, 8 x 6 modes
    ("bridge_plate", {}),
    ("bridge_plate", {"zeta": 0.02, "modes_m": 4, "modes_n": 2, "x_mon": 10.0, "y_mon": -2.0}),
    ("bridge_plate", {"D1": 0.15 * 0.2575e9 * LBF * FT, "allow_negative_twist": 1, "modes_m": 6}),
    # the unit's defaults: chapter VII deck as an orthotropic plate, 20 x 8, 20 modes
    ("bridge_fe", {}),
    ("bridge_fe", {"model": 2}),  # the T-beam deck in detail on the same mesh
    ("bridge_fe", {"model": 2, "zeta": 0.02, "modes": 12, "x_mon": 10.0, "y_mon": -2.0}),
])
def test_truck_crossing_the_deck_reproduces_the_rust_model(unit, parameters):
    assert truck_crossing(unit, parameters) > 1e-3, "the truck deflects the deck by millimetres"


@pytest.mark.parametrize("unit, values, words", [
    ("bridge_plate", {"D1": 0.2 * 0.2575e9 * LBF * FT}, ("D1 = ", "Dxy", "allow_negative_twist")),
    ("bridge_fe", {"model": 2, "nx": 24}, ("nx = 24", "multiple of 10")),
])
def test_bad_parameters_are_refused_through_fmpy(unit, values, words):
    messages = refusal_messages(unit, values)
    assert any("fmi2ExitInitializationMode" in m and all(w in m for w in words)
               for m in messages), messages
