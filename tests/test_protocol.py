"""The drivers work on any problem through the protocol of
:class:`drag_series.problem.Problem`: problems defined outside the package get
trajectory and flight from the same drivers (checked against DOP853 on their
own equations of motion)."""
import numpy as np
from scipy.integrate import solve_ivp

import drag_series as ds


class LabelledDrag(ds.QuadraticDrag):
    """A user's subclass that changes nothing of the physics: it keeps the
    compiled stepper (the drivers do not test the concrete class)."""

    label = "my projectile"


class EngineOnlyDrag(ds.QuadraticDrag):
    """A user's subclass that declines the compiled stepper: the float64 drivers
    then run the lazy engine on its resolvent (the path of every new problem)."""

    def kernel_parameters(self):
        return None


def dop853(problem, t):
    s0 = [float(np.asarray(c)) for c in problem.initial_state()]
    sol = solve_ivp(lambda _, s: problem.equations_of_motion(_, s), (0, t[-1]), s0,
                    method="DOP853", rtol=1e-13, atol=1e-15, t_eval=t)
    return sol.y


def test_subclasses_get_trajectory_and_flight_from_the_same_drivers():
    t = np.linspace(0.0, 2.0, 9)
    for cls in (LabelledDrag, EngineOnlyDrag):
        p = cls.from_launch(1.3, 55.0, alpha=0.9, g=1.1, fluid_velocity=(0.2, -0.1))
        got = np.array(p.trajectory(t))
        assert np.max(np.abs(got - dop853(p, t))) < 1e-11
        f = p.flight(height=0.3)
        # the landing satisfies the equations: y(t_land) = 0 from DOP853
        y_land = dop853(p, np.array([0.0, float(f.time)]))[1, -1] + 0.3
        assert abs(y_land) < 1e-11
    a = LabelledDrag.from_launch(1.3, 55.0).flight()
    b = EngineOnlyDrag.from_launch(1.3, 55.0).flight()
    assert abs(a.time - b.time) < 1e-12 and abs(a.range - b.range) < 1e-12


def test_a_subclass_gets_the_radius_from_the_same_locators():
    """The singularity layer recognises a problem by its drag_law, not its class:
    the radius of a subclass from the first integral equals the one located on
    the ORIGINAL equations in complex time (DOP853 along a complex path)."""
    p = LabelledDrag.from_launch(1.0, 60.0)
    R = ds.convergence.radius(p)
    assert abs(R - ds.convergence.radius(p, method="original")) < 1e-8 * R
    assert R == ds.convergence.radius(ds.QuadraticDrag.from_launch(1.0, 60.0))
