"""`import drag_series` and float64 trajectories and flights load neither sympy nor matplotlib (they
take a second or more to import); symbolic work loads sympy on first use."""
import subprocess
import sys


def run(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout.strip()


def test_float64_work_loads_neither_sympy_nor_matplotlib():
    out = run("import sys, drag_series as ds\n"
              "p = ds.QuadraticDrag.from_launch([1.0, 2.0], 45.0)\n"
              "p.trajectory([0.5, 1.0]); p.flight()\n"
              "print('sympy' in sys.modules, 'matplotlib' in sys.modules)")
    assert out == "False False"


def test_symbolic_work_loads_sympy_on_first_use():
    out = run("import sys, drag_series as ds\n"
              "c = ds.QuadraticDrag(1.0, 1.0).symbolic_coefficients(3)\n"
              "print('sympy' in sys.modules, len(c))")
    assert out == "True 4"
