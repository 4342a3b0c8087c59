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
from . import batch  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]


def _visualizer_html(self, height=480):
    """The viewer inline in a notebook: an IFrame of its URL."""
    return ('<iframe src="%s" style="width: 100%%; height: %dpx; border: none"></iframe>'
            % (self.url, height))


def _visualizer_repr_html(self):
    return "<p>Visualizer (closed)</p>" if self.closed else _visualizer_html(self)


Visualizer.iframe_html = _visualizer_html
Visualizer._repr_html_ = _visualizer_repr_html
