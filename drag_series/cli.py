r"""The command line: ``python -m drag_series flight ...``.

Given a launch in physical units (SI), what happens?  ``flight`` prints the
time of flight, the range, the apex time and height of the projectile under
quadratic drag (from :meth:`~drag_series.problem.Problem.flight`: the paper's series
``eq:Phiterms`` re-expanded along the motion), the convergence radius of the
series of :math:`\Phi` about the launch (:func:`drag_series.convergence.radius`)
and whether that one series covers the whole flight, and the flight without
air for comparison; ``--plot FILE.png`` draws the trajectory against the
vacuum parabola, ``--json`` prints the same numbers for machines.

Physics in SI units: :math:`\alpha = g/v_t^2` from ``--terminal-velocity``, or
:math:`\alpha = C_d\varrho A/(2m)`, :math:`A = \pi d^2/4`, from ``--mass``,
``--diameter``, ``--drag-coefficient`` and ``--air-density``
(:mod:`drag_series.examples`).  Bad input ends the program with exit status 2
and a one-line message on stderr.

Example::

    python -m drag_series flight --speed 40 --angle 60 --terminal-velocity 40 --plot my_launch.png
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import warnings

import numpy as np

from . import _validate as check
from . import examples

__all__ = ["main", "build_parser", "flight_report", "format_report", "plot_flight",
           "InputError"]

#: exit status of bad input (argparse's convention)
EXIT_INPUT = 2
#: exit status when the output file cannot be written
EXIT_OUTPUT = 1
#: longest flight [s] that ``flight`` follows before it gives up
MAX_FLIGHT_TIME = 1000.0


class InputError(ValueError):
    """Bad command-line input; the message names the option and the condition."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are ONE line on stderr (no usage block)."""

    def error(self, message):
        sys.stderr.write(f"error: {message} (see {self.prog} --help)\n")
        sys.exit(EXIT_INPUT)


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m drag_series`` with its subcommands."""
    parser = _Parser(
        prog="python -m drag_series",
        description="Projectile motion with quadratic drag from the power series of "
                    "Ray & Froehlich (2015), in SI units.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    f = sub.add_parser(
        "flight", help="time of flight, range and apex of a launch from the ground",
        description="Time of flight, range, apex and the convergence radius of the "
                    "series of Phi for a launch from the ground (y = 0) under quadratic "
                    "drag, compared with the flight without air.  Give the drag either "
                    "as --terminal-velocity or as --mass, --diameter and "
                    "--drag-coefficient of a sphere.",
        epilog="Example: python -m drag_series flight --speed 40 --angle 60 "
               "--terminal-velocity 40 --plot my_launch.png")
    launch = f.add_argument_group("launch")
    launch.add_argument("--speed", type=_finite, required=True, metavar="V0",
                        help="launch speed |v0| relative to the ground, in m/s (> 0)")
    launch.add_argument("--angle", type=_finite, required=True, metavar="DEG",
                        help="launch angle above the horizontal, in degrees, in (0, 90) "
                             "(the paper allows (-90, 90); from the ground an angle "
                             "<= 0 lands at once)")
    launch.add_argument("--g", type=_finite, default=examples.G, metavar="G",
                        help=f"gravitational acceleration, in m/s^2 (> 0; default {examples.G})")
    drag = f.add_argument_group("drag (either --terminal-velocity, or --mass, --diameter "
                                "and --drag-coefficient)")
    drag.add_argument("--terminal-velocity", type=_finite, metavar="VT",
                      help="terminal velocity v_t, in m/s (> 0); alpha = g/v_t^2")
    drag.add_argument("--mass", type=_finite, metavar="M",
                      help="mass of the projectile, in kg (> 0)")
    drag.add_argument("--diameter", type=_finite, metavar="D",
                      help="diameter of the (spherical) projectile, in m (> 0); "
                           "cross-section A = pi D^2/4")
    drag.add_argument("--drag-coefficient", type=_finite, metavar="CD",
                      help="drag coefficient C_d, dimensionless (> 0); "
                           "alpha = C_d rho A/(2 M)")
    drag.add_argument("--air-density", type=_finite, default=examples.AIR_DENSITY,
                      metavar="RHO", help="density rho of the air, in kg/m^3 (> 0; default "
                                          f"{examples.AIR_DENSITY}; used with --mass)")
    wind = f.add_argument_group("wind (uniform fluid velocity V)")
    wind.add_argument("--wind-x", type=_finite, default=0.0, metavar="VX",
                      help="horizontal wind velocity, in m/s (default 0; positive: "
                           "tail wind); the horizontal speed relative to the air "
                           "V0 cos(angle) - VX must be > 0")
    wind.add_argument("--wind-y", type=_finite, default=0.0, metavar="VY",
                      help="vertical wind velocity, in m/s (default 0; positive: updraft, which "
                           "must be weaker than the terminal velocity)")
    out = f.add_argument_group("output")
    out.add_argument("--plot", metavar="FILE.png",
                     help="write a PNG figure of the trajectory and the vacuum parabola "
                          "(axes in m) to FILE.png")
    out.add_argument("--json", action="store_true",
                     help="print the results as JSON (lengths in m, times in s) "
                          "instead of text")
    return parser


def _require(condition: bool, message: str):
    if not condition:
        raise InputError(message)


def _problem_from_args(args):
    """The launch as a QuadraticDrag in SI units, with every option checked."""
    _require(args.speed > 0, f"--speed must be > 0 m/s, got {args.speed:g}")
    _require(-90 < args.angle < 90,
             f"--angle must lie in (-90, 90) degrees, got {args.angle:g}")
    _require(args.angle > 0,
             f"--angle must be > 0 degrees for a launch from the ground (at an angle "
             f"<= 0 the projectile lands at once), got {args.angle:g}")
    _require(args.g > 0, f"--g must be > 0 m/s^2, got {args.g:g}")
    sphere = {"--mass": args.mass, "--diameter": args.diameter,
              "--drag-coefficient": args.drag_coefficient}
    given = [k for k, v in sphere.items() if v is not None]
    if args.terminal_velocity is not None:
        _require(not given, f"give either --terminal-velocity or --mass, --diameter and "
                            f"--drag-coefficient, not both (got --terminal-velocity and "
                            f"{', '.join(given)})")
        _require(args.terminal_velocity > 0,
                 f"--terminal-velocity must be > 0 m/s, got {args.terminal_velocity:g}")
    else:
        missing = [k for k, v in sphere.items() if v is None]
        _require(not missing, "the drag is missing: give --terminal-velocity, or --mass, "
                              "--diameter and --drag-coefficient (missing: "
                              f"{', '.join(missing)})")
        for name, value in sphere.items():
            _require(value > 0, f"{name} must be > 0, got {value:g}")
        _require(args.air_density > 0, f"--air-density must be > 0 kg/m^3, got {args.air_density:g}")
    ux0 = args.speed * math.cos(math.radians(args.angle)) - args.wind_x
    rounding = 64 * sys.float_info.epsilon * (args.speed + abs(args.wind_x))
    _require(ux0 > rounding, f"the horizontal speed relative to the air, --speed*cos(--angle) "
                             f"- --wind-x = {ux0:.3g} m/s, must be > 0 beyond rounding error "
                             f"(the paper's condition eq:initcond_ux)")
    problem = examples.launch(args.speed, args.angle, args.terminal_velocity, mass=args.mass,
                              diameter=args.diameter, drag_coefficient=args.drag_coefficient,
                              fluid_density=args.air_density, g=args.g,
                              wind=(args.wind_x, args.wind_y))
    vt = examples.terminal_velocity(problem.alpha, problem.g)
    _require(args.wind_y < vt, f"--wind-y = {args.wind_y:g} m/s is an updraft at least as strong "
                               f"as the terminal velocity {vt:.6g} m/s: the projectile never lands")
    return problem


def flight_report(problem, t_max: float = MAX_FLIGHT_TIME) -> dict:
    r"""The numbers that ``flight`` prints, for one launch from the ground
    (a :class:`~drag_series.quadratic.QuadraticDrag` in SI units, e.g. from
    :func:`drag_series.examples.launch`): a JSON-ready dict with

    * ``launch``: speed [m/s], angle [deg], g [m/s^2], alpha [1/m], terminal
      velocity :math:`\sqrt{g/\alpha}` [m/s], wind [m/s];
    * ``flight``: ``time``, ``range``, ``apex_time``, ``apex_height`` from
      :meth:`~drag_series.problem.Problem.flight` (the series continued along the motion);
    * ``vacuum``: the same without air (:func:`drag_series.examples.vacuum_flight`);
    * ``convergence``: ``radius`` [s] of the series of :math:`\Phi` about
      :math:`t = 0` (:func:`drag_series.convergence.radius`) and
      ``one_series_covers_flight`` (radius > time of flight).

    Raises ``ValueError`` if the projectile has not landed by ``t_max`` [s]
    (e.g. in an updraft that nearly balances the terminal velocity).
    """
    from . import convergence
    check.single_launch(problem, "flight_report")
    vx0, vy0 = (float(np.asarray(c)) for c in problem.initial_state()[2:])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # no landing: NaN, reported below
        f = problem.flight(t_max=t_max)
    if not np.isfinite(f.time):
        raise ValueError(f"the projectile does not land within t_max = {t_max:g} s")
    vac = examples.vacuum_flight(problem)
    R = float(convergence.radius(problem))
    alpha, g = float(problem.alpha), float(problem.g)
    return {
        "launch": {"speed": math.hypot(vx0, vy0), "angle": math.degrees(math.atan2(vy0, vx0)),
                   "g": g, "alpha": alpha, "terminal_velocity": math.sqrt(g / alpha),
                   "wind": list(problem.fluid_velocity)},
        "flight": {"time": float(f.time), "range": float(f.range),
                   "apex_time": float(f.apex_time), "apex_height": float(f.apex_height)},
        "vacuum": {"time": vac.time, "range": vac.range, "apex_time": vac.apex_time,
                   "apex_height": vac.apex_height},
        "convergence": {"radius": R, "one_series_covers_flight": bool(R > float(f.time))},
    }


def format_report(report: dict) -> str:
    """The text output of ``flight`` (numbers to 9 significant digits)."""
    L, F, V, C = (report[k] for k in ("launch", "flight", "vacuum", "convergence"))
    rows = [("time of flight [s]", "time"), ("range [m]", "range"),
            ("apex time [s]", "apex_time"), ("apex height [m]", "apex_height")]
    lines = [
        f"launch: speed {L['speed']:.6g} m/s at {L['angle']:.6g} deg from the ground, "
        f"g = {L['g']:.6g} m/s^2, wind ({L['wind'][0]:.6g}, {L['wind'][1]:.6g}) m/s",
        f"quadratic drag: alpha = {L['alpha']:.6g} 1/m, terminal velocity "
        f"{L['terminal_velocity']:.6g} m/s",
        "",
        f"{'':22s}{'with drag':>16s}{'no drag':>16s}",
    ]
    lines += [f"{label:22s}{F[key]:16.9g}{V[key]:16.9g}" for label, key in rows]
    lines += [
        f"drag changes the range by {100 * (F['range'] / V['range'] - 1):+.3g} % and the "
        f"time of flight by {100 * (F['time'] / V['time'] - 1):+.3g} %",
        "",
        f"convergence radius of the series of Phi about t = 0: R = {C['radius']:.9g} s",
    ]
    if C["one_series_covers_flight"]:
        lines.append(f"R > time of flight ({F['time']:.6g} s): yes, the single series "
                     "about the launch converges over the whole flight.")
    else:
        lines.append(f"R < time of flight ({F['time']:.6g} s): no, the single series "
                     f"about the launch diverges after t = {C['radius']:.6g} s; the numbers "
                     "above come from re-expanding the series along the motion.")
    return "\n".join(lines)


def plot_flight(problem, report: dict, path: str, points: int = 400):
    """Write a PNG (matplotlib's Agg canvas) of the trajectory
    (:meth:`~drag_series.problem.Problem.trajectory` over the whole flight)
    against the vacuum parabola, axes in metres, to ``path``; the point
    ``t = R`` where the single series stops converging is marked when
    ``R`` < time of flight."""
    # an explicit Agg canvas, not pyplot: no global backend switch, no open figures
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    L, F, V, C = (report[k] for k in ("launch", "flight", "vacuum", "convergence"))
    t = np.linspace(0.0, F["time"], points)
    x, y = problem.trajectory(t)[:2]
    vx0, vy0 = (float(np.asarray(c)) for c in problem.initial_state()[2:])
    tv = np.linspace(0.0, V["time"], points)
    fig = Figure(figsize=(8, 5))
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    ax.plot(x, y, label=f"quadratic drag (range {F['range']:.4g} m)")
    ax.plot(vx0 * tv, vy0 * tv - 0.5 * L["g"] * tv ** 2, "--",
            label=f"no drag (range {V['range']:.4g} m)")
    if not C["one_series_covers_flight"]:
        xr, yr = problem.trajectory([C["radius"]])[:2]
        ax.plot(xr, yr, "o", label=f"t = R = {C['radius']:.3g} s: limit of the series about t = 0")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_ylim(0.0, 1.3 * max(F["apex_height"], V["apex_height"]))
    ax.set_title(f"v0 = {L['speed']:.4g} m/s, angle {L['angle']:.4g} deg, "
                 f"v_t = {L['terminal_velocity']:.4g} m/s, g = {L['g']:.4g} m/s^2, "
                 f"wind ({L['wind'][0]:.3g}, {L['wind'][1]:.3g}) m/s", fontsize=10)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(path, format="png", dpi=100)


def _flight(args) -> int:
    problem = _problem_from_args(args)
    report = flight_report(problem)
    if args.plot:
        try:
            plot_flight(problem, report, args.plot)
        except OSError as err:
            sys.stderr.write(f"error: cannot write --plot file {args.plot!r}: "
                             f"{err.strerror or err}\n")
            return EXIT_OUTPUT
        report["plot"] = args.plot
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(format_report(report))
        if args.plot:
            print(f"figure written to {args.plot}")
    return 0


def main(argv=None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); returns
    the exit status (0 success, 2 bad input, 1 output file not writable).
    Input errors are reported as one line ``error: ...`` on stderr."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "flight":
            return _flight(args)
    except ValueError as err:   # InputError and the package's own checks
        message = " ".join(str(err).split())
        sys.stderr.write(f"error: {message}\n")
        return EXIT_INPUT
    raise AssertionError(f"unknown command {args.command!r}")  # pragma: no cover
