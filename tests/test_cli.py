"""The command line ``python -m drag_series``, run as a subprocess.

The printed numbers are checked against an independent DOP853 solution of the
original equations of motion with event location (``reference.flight_events``)
for a launch built here from the same physical input, the vacuum numbers
against the closed-form parabola, and the convergence radius against the
singularity found by integrating the ORIGINAL equations in complex time
(``convergence.singularity(method="original")``, no series involved).
"""
import json
import math
import re
import subprocess
import sys

import pytest

import drag_series as ds
from drag_series import cli

G = 9.81


def run(*args):
    return subprocess.run([sys.executable, "-m", "drag_series", *args],
                          capture_output=True, text=True, timeout=120)


def vacuum(v0, angle_deg, g):
    vx, vy = v0 * math.cos(math.radians(angle_deg)), v0 * math.sin(math.radians(angle_deg))
    T = 2 * vy / g
    return {"time": T, "range": vx * T, "apex_time": T / 2, "apex_height": vy ** 2 / (2 * g)}


def reference_numbers(problem):
    r = ds.reference.flight_events(problem)
    return {"time": float(r.time), "range": float(r.range), "apex_time": float(r.apex_time),
            "apex_height": float(r.apex_height)}


def table_row(text, label):
    """The two numbers (with drag, no drag) of a row of the printed table."""
    m = re.search(re.escape(label) + r"\s+(\S+)\s+(\S+)\n", text)
    assert m, f"row {label!r} not found in\n{text}"
    return float(m[1]), float(m[2])


@pytest.fixture(scope="module")
def text_run(tmp_path_factory):
    png = tmp_path_factory.mktemp("plot") / "my_launch.png"
    res = run("flight", "--speed", "40", "--angle", "60", "--terminal-velocity", "40",
              "--plot", str(png))
    return res, png


def test_text_output_against_dop853_and_vacuum(text_run):
    res, _ = text_run
    assert res.returncode == 0, res.stderr
    # the same launch built independently: alpha = g / v_t^2 in SI units
    p = ds.QuadraticDrag(40 * math.cos(math.radians(60)), 40 * math.sin(math.radians(60)),
                         alpha=G / 40 ** 2, g=G)
    ref, vac = reference_numbers(p), vacuum(40, 60, G)
    rows = {"time": "time of flight [s]", "range": "range [m]", "apex_time": "apex time [s]",
            "apex_height": "apex height [m]"}
    for key, label in rows.items():
        with_drag, no_drag = table_row(res.stdout, label)
        # DOP853 rtol 1e-12 vs continued series rtol 1e-12; printed to 9 digits
        assert with_drag == pytest.approx(ref[key], rel=1e-7), key
        assert no_drag == pytest.approx(vac[key], rel=1e-8), key  # 9 printed digits
    R = float(re.search(r"R = (\S+) s", res.stdout)[1])
    t_star = ds.convergence.singularity(p, method="original")
    assert R == pytest.approx(abs(t_star), rel=1e-7)  # secant on DOP853, tol ~1e-10; 9 digits
    # R (about 3.16 s) < time of flight (about 5.9 s): said plainly
    assert R < ref["time"]
    assert "no, the single series" in res.stdout


def test_plot_is_a_png(text_run):
    res, png = text_run
    assert res.returncode == 0, res.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"  # the PNG file signature
    assert len(data) > 10_000  # a real figure, not an empty canvas


def test_json_sphere_with_wind_against_dop853():
    # a shot put (7.26 kg, 12 cm, C_d 0.5) thrown into a head wind with an updraft, g = 9.8
    args = ["flight", "--speed", "13.7", "--angle", "20", "--mass", "7.26", "--diameter", "0.12",
            "--drag-coefficient", "0.5", "--air-density", "1.2", "--g", "9.8",
            "--wind-x", "-5", "--wind-y", "1", "--json"]
    res = run(*args)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    alpha = 0.5 * 0.5 * 1.2 * (math.pi * 0.12 ** 2 / 4) / 7.26  # C_d rho A / (2 m)
    assert out["launch"]["alpha"] == pytest.approx(alpha, rel=1e-14)  # same formula, rounding
    assert out["launch"]["terminal_velocity"] == pytest.approx(math.sqrt(9.8 / alpha), rel=1e-14)
    vx0, vy0 = 13.7 * math.cos(math.radians(20)), 13.7 * math.sin(math.radians(20))
    p = ds.QuadraticDrag(vx0 + 5, vy0 - 1, alpha=alpha, g=9.8, fluid_velocity=(-5.0, 1.0))
    ref = reference_numbers(p)
    for key, value in ref.items():
        # DOP853 rtol 1e-12 vs continued series rtol 1e-12
        assert out["flight"][key] == pytest.approx(value, rel=1e-9), key
    for key, value in vacuum(13.7, 20, 9.8).items():
        assert out["vacuum"][key] == pytest.approx(value, rel=1e-13), key  # closed form, rounding
    R = out["convergence"]["radius"]
    assert R == pytest.approx(abs(ds.convergence.singularity(p, method="original")), rel=1e-8)
    # weak drag at a low angle: R is close to |u0|/g = 1.86 s (the complex zero of the
    # vacuum speed), the flight lasts about 2 vy0/g = 0.96 s
    assert out["convergence"]["one_series_covers_flight"] is True and R > ref["time"]


def test_help_documents_every_option():
    res = run("flight", "--help")
    assert res.returncode == 0
    for option in ("--speed", "--angle", "--terminal-velocity", "--mass", "--diameter",
                   "--drag-coefficient", "--air-density", "--g", "--wind-x", "--wind-y",
                   "--plot", "--json"):
        assert option in res.stdout, option
    for unit in ("m/s", "degrees", "kg", "kg/m^3", "m/s^2"):
        assert unit in res.stdout, unit


BAD = [
    (["--speed", "-1", "--angle", "30", "--terminal-velocity", "30"], "--speed"),
    (["--speed", "0", "--angle", "30", "--terminal-velocity", "30"], "--speed"),
    (["--speed", "10", "--angle", "95", "--terminal-velocity", "30"], "--angle"),
    (["--speed", "10", "--angle", "90", "--terminal-velocity", "30"], "--angle"),
    (["--speed", "10", "--angle", "-20", "--terminal-velocity", "30"], "--angle"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "30", "--wind-x", "5"], "--wind-x"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "30", "--wind-x", "7"], "--wind-x"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "-3"], "--terminal-velocity"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "0"], "--terminal-velocity"),
    (["--speed", "10", "--angle", "60"], "drag"),
    (["--speed", "10", "--angle", "60", "--mass", "1", "--diameter", "0.1"], "--drag-coefficient"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "30", "--mass", "1"], "either"),
    (["--speed", "10", "--angle", "60", "--mass", "1", "--diameter", "-0.1",
      "--drag-coefficient", "0.4"], "--diameter"),
    (["--speed", "10", "--angle", "60", "--mass", "1", "--diameter", "0.1",
      "--drag-coefficient", "0.4", "--air-density", "0"], "--air-density"),
    (["--speed", "nan", "--angle", "60", "--terminal-velocity", "30"], "--speed"),
    (["--speed", "10", "--angle", "inf", "--terminal-velocity", "30"], "--angle"),
    (["--speed", "10", "--angle", "60", "--terminal-velocity", "30", "--g", "-9.8"], "--g"),
    (["--speed", "ten", "--angle", "60", "--terminal-velocity", "30"], "--speed"),
    (["--angle", "60", "--terminal-velocity", "30"], "--speed"),
    (["--speed", "20", "--angle", "45", "--terminal-velocity", "10", "--wind-y", "10"], "--wind-y"),
    (["--speed", "20", "--angle", "45", "--terminal-velocity", "10", "--wind-y", "9.9999"],
     "does not land"),
]


@pytest.mark.parametrize("args, name", BAD)
def test_bad_input_in_process(args, name, capsys):
    """Every bad input: non-zero status, one line on stderr naming the option."""
    try:
        status = cli.main(["flight", *args])
    except SystemExit as exc:  # argparse's errors exit
        status = exc.code
    err = capsys.readouterr().err
    assert status != 0
    assert err.count("\n") == 1 and err.startswith("error: "), err
    assert name in err


@pytest.mark.parametrize("index", [2, 5, 14])  # angle 95, wind = ux, nan
def test_bad_input_subprocess(index):
    args, name = BAD[index]
    res = run("flight", *args)
    assert res.returncode != 0
    assert "Traceback" not in res.stderr
    assert len(res.stderr.splitlines()) == 1 and res.stderr.startswith("error: "), res.stderr
    assert name in res.stderr
    assert res.stdout == ""
