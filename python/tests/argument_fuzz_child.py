"""Calls every public function, constructor and method of robodyn with hostile arguments.

Run by test_argument_fuzz.py in a child process, so a crash (SIGSEGV, abort) fails the test
with the name of the call that caused it instead of killing pytest. Every call may raise any
Python exception — that is the contract — but must return or raise: never crash, never hang.
Before each call its description is written to the file named by argv[2], so the parent can
name the culprit.
"""
import inspect
import json
import math
import pathlib
import sys
import types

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
        np.asfortranarray(np.zeros((nv, nv))),  # column-major: other strides than a C matrix
        np.zeros(nv)[::-1],                 # negative stride
        readonly(np.zeros(nv)),
        np.zeros(nv, dtype=np.complex128),
        np.zeros(nv, dtype=bool),
        np.zeros(nv, dtype=object),
        np.float64("nan"),                  # a numpy scalar, 0-d
        np.array(1.0),                      # a 0-d array
        np.zeros((nv, 0)),
        -2**63,
        2**64,
        b"\x00" * 8,
        {"q": None},
    ]


def readonly(a):
    a.flags.writeable = False
    return a


def live_objects(models):
    atlas = rd.Mechanism.from_urdf(f"{models}/atlas/atlas.urdf", floating=True)
    acrobot = rd.Mechanism.from_urdf(f"{models}/rbd_test_urdf/Acrobot.urdf")
    state = rd.MechanismState(atlas)
    rd.set_atlas_nominal_configuration(state)
    small = rd.MechanismState(acrobot)
    points = rd.contact_points_from_collisions(atlas)
    contact = rd.SoftContact(atlas, points, [rd.HalfSpace.ground()] if hasattr(rd.HalfSpace, "ground")
                             else [rd.HalfSpace(np.zeros(3), np.array([0.0, 0.0, 1.0]))])
    builder = rd.qp.ProblemBuilder()
    x = builder.variable("x", 2) if hasattr(builder, "variable") else None
    pd = rd.make_pd_hold(state)
    visualizer = rd.Visualizer("127.0.0.1", 0)  # loopback, any free port
    mesh = next(iter(sorted(pathlib.Path(models).rglob("*.obj"))), None)
    # Objects no constructor round finds by itself (they need an index, a point, a callable).
    return {"atlas": atlas, "acrobot": acrobot, "state": state, "small": small, "contact": contact,
            "points": points, "result": rd.DynamicsResult(atlas), "pd": pd,
            "builder": builder, "x": x, "visualizer": visualizer, "dual": rd.Dual(0.5, 1.0),
            "robot_view": rd.MechanismVisualizer(atlas, visualizer),
            "standing": rd.StandingController(atlas, points, state),
            "function": rd.FunctionController(atlas, lambda t, s, tau: None),
            "periodic": rd.PeriodicController(0.01, pd, atlas.nv), "timed": rd.TimedController(pd),
            "angular": rd.AngularAccelerationTask(atlas, 1), "joint_task": rd.JointAccelerationTask(atlas, 1),
            "point_task": rd.PointAccelerationTask(atlas, 1, np.zeros(3)),
            "spatial": rd.SpatialAccelerationTask(atlas, 1),
            "support": rd.ContactSupport("p", 1, np.zeros(3)),
            "mesh": rd.MeshFile.load(str(mesh)) if mesh else None,
            "state_map": attempt(lambda: rd.reroot(acrobot, acrobot.bodies[-1].name)[1])}


def attempt(make):
    try:
        return make()
    except Exception:
        return None


def bound_modules():
    """Every module whose functions and classes are bound C++: the extension and its submodules."""
    ext = rd._robodyn
    return [("rd", ext)] + [("rd." + n, getattr(ext, n)) for n in sorted(dir(ext))
                            if isinstance(getattr(ext, n), types.ModuleType)]


def bound_classes():
    out = {}
    for prefix, module in bound_modules():
        for name in sorted(dir(module)):
            obj = getattr(module, name)
            if inspect.isclass(obj) and not issubclass(obj, BaseException) and not name.startswith("_") \
                    and name not in SKIP:
                out[f"{prefix}.{name}"] = obj
    return out


def harvest(value, pool, classes):
    """Adds the bound objects in a call's result (or its list/tuple/dict) to the pool."""
    items = value if isinstance(value, (list, tuple)) else list(value.values()) if isinstance(value, dict) else [value]
    for item in items[:8]:
        if any(type(item) is c for c in classes.values()) and not any(p is item for p in pool):
            pool.append(item)


def discover_instances(objects, classes, log):
    """A live instance of as many bound classes as possible: the fixtures, then every class's
    constructor tried with () and with one to three fixtures, then what calls without
    arguments return (bodies, joints, frames, options, results, …). Two rounds, so an object
    found in the first can build or yield others in the second."""
    pool = [o for o in objects.values() if o is not None]
    good = [objects[k] for k in ("atlas", "state", "acrobot", "small", "points", "builder", "x") if objects[k] is not None]
    for _ in range(2):
        for cls in classes.values():
            if any(type(o) is cls for o in pool):
                continue
            for args in [()] + [(a,) for a in good] + [(a, b) for a in good for b in good] + \
                    [(objects["atlas"], objects["points"], objects["state"])]:
                log.write(f"discovery: {cls.__name__}({[type(a).__name__ for a in args]})\n")
                try:
                    harvest(cls(*args), pool, classes)
                    break
                except Exception:
                    pass
        for instance in list(pool):
            for attr in public_members(type(instance)):
                log.write(f"discovery: {type(instance).__name__}().{attr}\n")
                try:
                    member = getattr(instance, attr)
                    harvest(member() if callable(member) else member, pool, classes)
                except Exception:
                    pass
    return pool


def public_members(cls):
    return [a for a in sorted(dir(cls)) if not a.startswith("_") and a not in SKIP]


def writable_properties(cls):
    return [a for a in public_members(cls)
            if isinstance(inspect.getattr_static(cls, a, None), property) and inspect.getattr_static(cls, a).fset]


def calls(objects, log):
    """(description, callable, coverage key) for every bound function and class of every bound
    module, every public method of every live instance, and the pure-Python batch API."""
    out = []
    for prefix, module in bound_modules():
        for name in sorted(dir(module)):
            if name.startswith("_") or name in SKIP:
                continue
            obj = getattr(module, name)
            if inspect.isclass(obj) and issubclass(obj, BaseException):
                continue
            if callable(obj):
                out.append((f"{prefix}.{name}(...)", obj, f"{prefix}.{name}"))
    classes = bound_classes()
    names = {c: n for n, c in classes.items()}
    for instance in discover_instances(objects, classes, log):
        cls_name = names.get(type(instance), type(instance).__name__)
        for attr in public_members(type(instance)):
            try:
                member = getattr(instance, attr)
            except Exception:  # a property that refuses the state is fine
                continue
            if callable(member):
                out.append((f"{cls_name}().{attr}(...)", member, f"{cls_name}.{attr}"))
    out += [("rd.batch.run(...)", rd.batch.run, "rd.batch.run"),
            ("rd.batch.to_dataframe(...)", rd.batch.to_dataframe, "rd.batch.to_dataframe")]
    return out, classes


def set_properties(objects, classes, hostile, log, reached):
    """Assigns every hostile value to every writable property of every live instance."""
    names = {c: n for n, c in classes.items()}
    count = 0
    for instance in discover_instances(objects, classes, log):
        cls_name = names.get(type(instance), type(instance).__name__)
        for attr in writable_properties(type(instance)):
            reached.add(f"{cls_name}.{attr}")
            for bad in hostile:
                log.write(f"{cls_name}().{attr} = {type(bad).__name__} {getattr(bad, 'dtype', '')}\n")
                try:
                    setattr(instance, attr, bad)
                except Exception:
                    pass
                count += 1
    return count


def batch_scenarios(hostile):
    """Hostile scenario lists for robodyn.batch.run: each key given each hostile value (zero
    duration, so a scenario that is accepted ends at once)."""
    keys = ["urdf", "ground", "q", "v", "controller", "push", "contact", "duration", "integrator", "dt",
            "record_trajectory", "sample_interval", "no_such_key"]
    nested = {"controller": ["name", "rate", "feet", "pd_frequency"], "push": ["body", "force", "start"],
              "contact": ["stiffness", "mu"]}
    out = [[bad] for bad in hostile]
    for bad in hostile:
        for key in keys:
            out.append([{"duration": 0.0, key: bad}])
        for key, fields in nested.items():
            out += [[{"duration": 0.0, key: {f: bad}}] for f in fields]
    return out


def coverage(classes, reached):
    """The bound functions and class members no call reached."""
    missing = []
    for prefix, module in bound_modules():
        for name in sorted(dir(module)):
            obj = getattr(module, name)
            if name.startswith("_") or name in SKIP or (inspect.isclass(obj) and issubclass(obj, BaseException)):
                continue
            if callable(obj) and f"{prefix}.{name}" not in reached:
                missing.append(f"{prefix}.{name}")
    for cls_name, cls in classes.items():
        for attr in public_members(cls):
            member = inspect.getattr_static(cls, attr)
            is_callable = callable(member) or isinstance(member, (staticmethod, classmethod))
            settable = isinstance(member, property) and member.fset
            # An inherited member counts when reached on any subclass (no base-class instance exists).
            subclasses = [n for n, c in classes.items() if issubclass(c, cls)]
            if (is_callable or settable) and not any(f"{n}.{attr}" in reached for n in subclasses):
                missing.append(f"{cls_name}.{attr}")
    return missing


def main():
    models, log_path = sys.argv[1], sys.argv[2]
    objects = live_objects(models)
    nv = objects["atlas"].nv
    hostile = hostile_values(nv)
    log = open(log_path, "w", buffering=1)
    good_first = [objects["state"], objects["atlas"], objects["small"]]
    count = 0
    reached = set()
    all_calls, classes = calls(objects, log)
    for description, f, key in all_calls:
        reached.add(key)
        if key == "rd.batch.run":
            for scenarios in batch_scenarios(hostile):
                log.write(f"{description} with {scenarios!r:.200}\n")
                try:
                    f(scenarios, workers=1, progress=False)
                except Exception:
                    pass
                count += 1
            continue
        method = "()." in description  # a bound method: fewer argument shapes (runtime)
        for bad in hostile:
            argument_lists = [(bad,), (bad, bad), (bad, bad, bad)]
            argument_lists += [(g, bad) for g in good_first] + [(g, bad, bad) for g in good_first]
            if method:
                argument_lists = argument_lists[:4]
            else:
                argument_lists += [(g, bad, bad, bad) for g in good_first]
            for args in argument_lists:
                log.write(f"{description} with {[type(a).__name__ for a in args]} "
                          f"{[getattr(a, 'dtype', '') for a in args]}\n")
                try:
                    f(*args)
                except Exception:
                    pass
                count += 1
    count += set_properties(objects, classes, hostile, log, reached)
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
    objects["visualizer"].close() if hasattr(objects["visualizer"], "close") else None
    missing = coverage(classes, reached | {"rd.simulate", "rd.simulate_uncertain"})
    log.write(f"done: {count} calls\n")
    print(json.dumps({"calls": count, "reached": len(reached), "not_reached": missing}))


if __name__ == "__main__":
    main()
