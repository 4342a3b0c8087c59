"""robodyn: rigid-body dynamics, soft-contact simulation, a browser viewer, parameterized
QPs and a QP balancing controller -- the C++ core, called from Python.

State rule: ``MechanismState.q`` and ``.v`` are read-only numpy views of the C++ memory.
Change them by assignment (``state.q = x``), ``set_q``, or inside
``with state.edit_q() as q: ...`` (algorithms refuse the state until the block ends, then
every cache is refreshed). ``state.s`` has no caches and is a writable view.
"""
from ._robodyn import *  # noqa: F401,F403
from ._robodyn import Visualizer
from . import qp  # noqa: F401
from . import dual  # noqa: F401
from . import batch  # noqa: F401



def models_dir():
    """The folder of the models shipped with robodyn (atlas/atlas.urdf, ...): $ROBODYN_MODELS_DIR
    if set, else the copy inside the installed package (pip), else the install tree's
    share/robodyn/models (the .deb, `cmake --install`), else the source checkout's models/."""
    import os
    import pathlib
    here = pathlib.Path(__file__).resolve().parent
    candidates = [os.environ.get("ROBODYN_MODELS_DIR"), here / "models",
                  here.parents[3] / "share" / "robodyn" / "models" if len(here.parents) > 3 else None,
                  here.parents[2] / "models" if len(here.parents) > 2 else None]
    for candidate in candidates:
        if candidate and (pathlib.Path(candidate) / "atlas" / "atlas.urdf").is_file():
            return str(candidate)
    raise FileNotFoundError("robodyn: cannot find the shipped models (tried %s); set ROBODYN_MODELS_DIR"
                            % ", ".join(str(c) for c in candidates if c))


__all__ = [name for name in dir() if not name.startswith("_")]


def _visualizer_html(self, height=480):
    """The viewer inline in a notebook: an IFrame of its URL."""
    return ('<iframe src="%s" style="width: 100%%; height: %dpx; border: none"></iframe>'
            % (self.url, height))


def _visualizer_repr_html(self):
    return "<p>Visualizer (closed)</p>" if self.closed else _visualizer_html(self)


Visualizer.iframe_html = _visualizer_html
Visualizer._repr_html_ = _visualizer_repr_html
