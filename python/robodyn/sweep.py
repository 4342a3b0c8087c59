"""Push-recovery sweep: the robot under its balancing controller pushed with each force along
K equally spaced horizontal directions, run through robodyn.batch (threads or Dask).

    python3 -m robodyn.sweep --push-forces 100,200,300 --push-directions 8 --duration 2 \\
        [--urdf FILE --feet l_foot,r_foot] [--workers N | --scheduler tcp://HOST:PORT] \\
        [--json] [--plot map.png]

--json prints {"results": [{"force", "direction": [x, y, z], "standing", "max_foot_slip",
"com_excursion", "status", "message"}], "wall_time", ...}; --plot draws the polar
push-recovery map (direction x force, stood/fell) as a PNG. A bad option is one line on
stderr and exit status 2; scenarios that could not run at all give exit status 1.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

from . import batch


class _Parser(argparse.ArgumentParser):
    """argparse with the project's error style: one line, what and where, exit status 2."""

    def error(self, message):
        sys.stderr.write("robodyn.sweep: error: %s\n" % message)
        sys.exit(2)


def _forces(text: str) -> list:
    try:
        forces = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected comma-separated numbers [N], got %r" % text)
    if not forces or not all(math.isfinite(f) and f >= 0 for f in forces):
        raise argparse.ArgumentTypeError("expected finite forces >= 0 [N], got %r" % text)
    return forces


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError("expected an integer >= 1, got %r" % text)
    return n


def _time(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        t = float("nan")
    if not (math.isfinite(t) and 0 <= t <= 86400):
        raise argparse.ArgumentTypeError("expected a time in [0, 86400] s, got %r" % text)
    return t


def parse_arguments(argv):
    p = _Parser(prog="python3 -m robodyn.sweep", description=__doc__.split("\n\n")[0])
    p.add_argument("--push-forces", type=_forces, required=True, metavar="F1,F2,...",
                   help="push magnitudes [N]")
    p.add_argument("--push-directions", type=_positive_int, required=True, metavar="K",
                   help="equally spaced horizontal directions, the first along +x")
    p.add_argument("--duration", type=_time, default=2.0, help="simulated time per run [s]")
    p.add_argument("--push-time", type=_time, default=0.5, help="when the push starts [s]")
    p.add_argument("--push-duration", type=_time, default=0.1, help="how long it lasts [s]")
    p.add_argument("--body", default="pelvis", help="the body pushed (and the QP's pelvis)")
    p.add_argument("--urdf", help="the robot (default: Atlas)")
    p.add_argument("--feet", help="comma-separated foot bodies for the QP controller")
    p.add_argument("--controller", default="qp", choices=["qp", "pd-hold"])
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=0, help="threads (0: one per core)")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a Dask scheduler")
    p.add_argument("--json", action="store_true", help="print one JSON document on stdout")
    p.add_argument("--plot", metavar="MAP.png", help="write the polar push-recovery map")
    args = p.parse_args(argv)
    if args.workers < 0:
        p.error("argument --workers: expected an integer >= 0, got %d" % args.workers)
    if args.urdf and not os.path.isfile(args.urdf):
        p.error("argument --urdf: %s: no such file" % args.urdf)
    if args.scheduler and "://" not in args.scheduler:
        p.error("argument --scheduler: expected tcp://HOST:PORT, got %r" % args.scheduler)
    if args.plot and not args.plot.lower().endswith(".png"):
        p.error("argument --plot: expected a .png file name, got %r" % args.plot)
    return args


def directions(k: int) -> list:
    """K unit vectors in the ground plane, 2 pi / K apart, the first along +x."""
    return [[math.cos(2 * math.pi * i / k), math.sin(2 * math.pi * i / k), 0.0] for i in range(k)]


def scenarios(args) -> list:
    controller = batch.Controller(name=args.controller, pelvis=args.body)
    if args.feet:
        controller.feet = [f.strip() for f in args.feet.split(",") if f.strip()]
    out = []
    for force in args.push_forces:
        for d in directions(args.push_directions):
            out.append(batch.Scenario(
                urdf=args.urdf, duration=args.duration, controller=controller,
                push=batch.Push(body=args.body, force=tuple(force * x for x in d),
                                start=args.push_time, duration=args.push_duration)))
    return out


def plot_map(records: list, path: str, title: str) -> None:
    """Polar map: angle = push direction, radius = force; stood (o) or fell (x)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    for stood, marker, colour, label in ((True, "o", "tab:green", "stood"),
                                         (False, "x", "tab:red", "fell")):
        pts = [r for r in records if r["standing"] == stood]
        if pts:
            ax.scatter([math.atan2(r["direction"][1], r["direction"][0]) for r in pts],
                       [r["force"] for r in pts], marker=marker, c=colour, s=60, label=label)
    ax.set_rmin(0)
    ax.set_rmax(1.1 * max(r["force"] for r in records) or 1.0)
    ax.set_title(title, pad=20)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.12), ncol=2)
    ax.text(math.radians(67.5), ax.get_rmax() * 1.02, "force [N]", fontsize=8)
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def _run(args, work):
    if not args.scheduler:
        return batch.run(work, workers=args.workers, progress=None if not args.json else False)
    from distributed import Client
    with Client(args.scheduler, timeout="10s") as client:
        return batch.run(work, client=client, progress=None if not args.json else False)


def main(argv=None) -> int:
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    work = scenarios(args)
    start = time.monotonic()
    try:
        results = _run(args, work)
    except (OSError, TimeoutError) as e:
        sys.stderr.write("robodyn.sweep: error: --scheduler %s: %s\n" % (args.scheduler, e))
        return 1
    wall = time.monotonic() - start
    records = [{"force": f, "direction": d, "standing": r["standing"],
                "max_foot_slip": r["max_foot_slip"], "com_excursion": r["com_excursion"],
                "status": r["status"], "message": r["message"]}
               for (f, d), r in zip(((f, d) for f in args.push_forces
                                     for d in directions(args.push_directions)), results)]
    errors = [r for r in records if r["status"] == "error"]
    if len(errors) == len(records):
        sys.stderr.write("robodyn.sweep: error: %s\n" % errors[0]["message"])
        return 1
    if args.plot:
        plot_map(records, args.plot, "push recovery: %s, %g s push at %g s" % (
            os.path.basename(args.urdf) if args.urdf else "Atlas", args.push_duration, args.push_time))
    if args.json:
        json.dump({"results": records, "wall_time": wall, "scenarios": len(records),
                   "workers": args.workers, "scheduler": args.scheduler}, sys.stdout)
        sys.stdout.write("\n")
    else:
        for f in args.push_forces:
            row = [r for r in records if r["force"] == f]
            print("%8.1f N  %s  %d/%d stood" % (f, "".join("o" if r["standing"] else "x" for r in row),
                                              sum(r["standing"] for r in row), len(row)))
        print("%d scenarios in %.2f s (%.1f scenarios/s)" % (len(records), wall, len(records) / wall))
    return 0


if __name__ == "__main__":
    sys.exit(main())
