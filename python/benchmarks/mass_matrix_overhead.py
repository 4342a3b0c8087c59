"""Python-call overhead of robodyn.mass_matrix on Atlas: the time per call from Python
(timeit) minus the time per call of the same C++ call in a C++ loop (_time_mass_matrix),
both with the state's caches kept, so the difference is the binding's cost alone.

    PYTHONPATH=build/python python3 python/benchmarks/mass_matrix_overhead.py
"""
import os
import pathlib
import timeit

import robodyn as rd

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("ROBODYN_MODELS_DIR", ROOT / "models"))


def best_of(stmt, names, number, repeat=15):
    # A statement string, not a lambda, so no extra Python frame is timed.
    return min(timeit.repeat(stmt, globals=names, number=number, repeat=repeat)) / number


def main():
    atlas = rd.Mechanism.from_urdf(str(MODELS / "atlas" / "atlas.urdf"), floating=True)
    state = rd.MechanismState(atlas)
    state.set_random(1)
    result = rd.DynamicsResult(atlas)
    out = result.mass_matrix
    n = 20000
    cpp = min(rd._robodyn._time_mass_matrix(state, n) for _ in range(15))
    names = {"mass_matrix": rd.mass_matrix, "state": state, "result": result, "out": out}
    into_result = best_of("mass_matrix(state, result)", names, n)
    into_array = best_of("mass_matrix(state, out)", names, n)
    new_array = best_of("mass_matrix(state)", names, n)
    print(f"C++ loop:                         {cpp * 1e6:7.3f} us per call")
    for name, t in (("mass_matrix(state, result)", into_result), ("mass_matrix(state, out)", into_array),
                    ("mass_matrix(state)", new_array)):
        print(f"{name:32s}  {t * 1e6:7.3f} us  (overhead {(t - cpp) * 1e6:6.3f} us)")


if __name__ == "__main__":
    main()
