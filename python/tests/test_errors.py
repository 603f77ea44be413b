"""Bad input raises with the command line's message, naming the file and
the field; a missing file is a FileNotFoundError."""

import pytest

import flightgen
from conftest import AIRCRAFT, ROOT, cli_json
from flightgen import _native


def test_missing_file_is_file_not_found(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(FileNotFoundError) as error:
        flightgen.Aircraft.load(missing)
    assert str(missing) in str(error.value)
    with pytest.raises(FileNotFoundError):
        flightgen.simulate(missing)


def test_bad_file_names_the_file_and_field(tmp_path):
    text = (AIRCRAFT / "b747.toml").read_text().replace("mass = ", "mass = -", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(ValueError) as error:
        flightgen.Aircraft.load(bad)
    message = str(error.value)
    assert "bad.toml" in message and "mass" in message
    with pytest.raises(ValueError) as cli:
        _native.execute(["trim", str(bad)])
    assert str(cli.value) == message


def test_derivative_table_is_not_a_vehicle():
    with pytest.raises(ValueError, match="derivative table"):
        flightgen.Aircraft.load(AIRCRAFT / "b747-etkin-m08-40kft.toml")


def test_impossible_trim_is_an_analysis_error_with_the_cli_message():
    path = str(AIRCRAFT / "b747.toml")
    with pytest.raises(flightgen.AnalysisError) as error:
        flightgen.Aircraft.load(path).trim(speed=60)
    assert isinstance(error.value, ValueError)
    with pytest.raises(flightgen.AnalysisError) as cli:
        cli_json("trim", path, "--speed", "60")
    assert str(error.value) == str(cli.value)


def test_unknown_parameter_lists_the_parameters():
    with pytest.raises(ValueError, match="not a parameter") as error:
        flightgen.Aircraft.shipped("b747").with_parameters(wingspan=60)
    assert "mass" in str(error.value)


def test_trim_of_another_aircraft_is_refused():
    trim = flightgen.Aircraft.shipped("f16").trim()
    with pytest.raises(ValueError, match="this trim is of"):
        flightgen.Aircraft.shipped("b747").linearize(trim)


def test_bad_options_are_refused():
    aircraft = flightgen.Aircraft.shipped("b747")
    with pytest.raises(ValueError, match="axes"):
        aircraft.linearize(axes="wind")
    with pytest.raises(ValueError, match="limits"):
        aircraft.trim(limits="ignore")
    with pytest.raises(ValueError, match="shipped"):
        flightgen.Aircraft.shipped("concorde")
    with pytest.raises(ValueError, match="integrator"):
        flightgen.simulate(ROOT / "core/scenarios/b747-elevator-doublet.toml", integrator="euler")
