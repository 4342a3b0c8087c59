"""Calls every public function, constructor and method of robodyn with hostile arguments.

Run by test_argument_fuzz.py in a child process, so a crash (SIGSEGV, abort) fails the test
with the name of the call that caused it instead of killing pytest. Every call may raise any
Python exception — that is the contract — but must return or raise: never crash, never hang.
Before each call its description is written to the file named by argv[2], so the parent can
name the culprit.
"""
import inspect
import math
import sys

import numpy as np

import robodyn as rd

SKIP = {
    # Serve or block by design; their arguments are checked by the hostile-argument round of
    # the functions they call.
    "wait_for_clients", "serve_forever", "open_browser",
    # Runs ahead of time by the given durations; fuzzed separately with small values below.
    "simulate", "simulate_uncertain",
}


def hostile_values(nv):
    """Arguments nobody should pass: None, wrong dtypes, byte order, shapes, strides, NaN."""
    return [
        None,
        float("nan"),
        float("inf"),
        -1,
        2**62,
        "x",
        object(),
        np.zeros(nv, dtype=">f8"),          # big-endian float64: same type number, other bytes
        np.zeros(nv, dtype=np.float32),
        np.zeros(nv, dtype=np.int64),
        np.zeros((nv, 2)),
        np.zeros(2 * nv)[::2],              # strided view
        np.zeros(nv + 1),
        np.zeros(0),
        np.full(nv, np.nan),
        [1.0, 2.0],
    ]


def live_objects(models):
    atlas = rd.Mechanism.from_urdf(f"{models}/atlas/atlas.urdf", floating=True)
    acrobot = rd.Mechanism.from_urdf(f"{models}/rbd_test_urdf/Acrobot.urdf")
    state = rd.MechanismState(atlas)
    rd.set_atlas_nominal_configuration(state)
    small = rd.MechanismState(acrobot)
    points = rd.contact_points_from_collisions(atlas)
    contact = rd.SoftContact(atlas, points, [rd.HalfSpace.ground()] if hasattr(rd.HalfSpace, "ground")
                             else [rd.HalfSpace(np.zeros(3), np.array([0.0, 0.0, 1.0]))])
    return {"atlas": atlas, "acrobot": acrobot, "state": state, "small": small, "contact": contact,
            "result": rd.DynamicsResult(atlas), "pd": rd.make_pd_hold(state)}


def calls(objects):
    """(description, callable) for every public function, class and bound method."""
    out = []
    for name in sorted(dir(rd)):
        if name.startswith("_") or name in SKIP:
            continue
        obj = getattr(rd, name)
        if inspect.isclass(obj):
            if issubclass(obj, BaseException):
                continue
            out.append((f"rd.{name}(...)", obj))
            for instance_name, instance in objects.items():
                if isinstance(instance, obj):
                    for attr in sorted(dir(obj)):
                        if attr.startswith("_") or attr in SKIP:
                            continue
                        try:
                            member = getattr(instance, attr)
                        except Exception:  # a property that refuses the state is fine
                            continue
                        if callable(member):
                            out.append((f"{instance_name}.{attr}(...)", member))
        elif callable(obj):
            out.append((f"rd.{name}(...)", obj))
    return out


def main():
    models, log_path = sys.argv[1], sys.argv[2]
    objects = live_objects(models)
    nv = objects["atlas"].nv
    log = open(log_path, "w", buffering=1)
    good_first = [objects["state"], objects["atlas"], objects["small"]]
    count = 0
    for description, f in calls(objects):
        for bad in hostile_values(nv):
            argument_lists = [(bad,), (bad, bad), (bad, bad, bad)]
            argument_lists += [(g, bad) for g in good_first] + [(g, bad, bad) for g in good_first]
            argument_lists += [(g, bad, bad, bad) for g in good_first]
            for args in argument_lists:
                log.write(f"{description} with {[type(a).__name__ for a in args]} "
                          f"{[getattr(a, 'dtype', '') for a in args]}\n")
                try:
                    f(*args)
                except Exception:
                    pass
                count += 1
    # The long-running entry points, with hostile arguments but short horizons.
    state = objects["state"]
    for bad in hostile_values(nv):
        for kwargs in ({"controller": bad}, {"contact": bad}, {"dt": bad}, {"sample_interval": bad},
                       {"integrator": bad}, {"realtime_rate": bad}):
            if isinstance(bad, (int, float)) and not isinstance(bad, bool) and "dt" not in kwargs \
                    and "sample_interval" not in kwargs and "realtime_rate" not in kwargs:
                continue
            log.write(f"simulate(state, 0.01, **{ {k: type(v).__name__ for k, v in kwargs.items()} })\n")
            try:
                rd.simulate(state, 0.01, **kwargs)
            except Exception:
                pass
            count += 1
        for final_time in (float("nan"), -1.0, 1e300):
            log.write(f"simulate(state, {final_time})\n")
            try:
                rd.simulate(state, final_time, dt=1e-3)
            except Exception:
                pass
    log.write(f"done: {count} calls\n")
    print(count)


if __name__ == "__main__":
    main()
