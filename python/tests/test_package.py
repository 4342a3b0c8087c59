"""The package: every bound name has a docstring and a stub entry; stubs ship with it."""
import pathlib

import robodyn as rd
from robodyn import _robodyn, qp

PACKAGE = pathlib.Path(rd.__file__).parent


def public(module):
    return [n for n in dir(module) if not n.startswith("__") and not isinstance(getattr(module, n), type(rd))]


def test_docstrings_everywhere():
    for module in (_robodyn, _robodyn.qp, _robodyn.dual):
        undocumented = [n for n in public(module) if not (getattr(module, n).__doc__ or "").strip()]
        assert not undocumented, undocumented


def test_stubs_cover_the_module():
    for module, stub in ((_robodyn, "_robodyn.pyi"), (_robodyn.qp, "qp.pyi"), (_robodyn.dual, "dual.pyi")):
        text = (PACKAGE / stub).read_text()
        missing = [n for n in public(module) if n not in text]
        assert not missing, (stub, missing)
    assert (PACKAGE / "py.typed").exists()


def test_signatures_in_help():
    assert "mass_matrix(state: robodyn._robodyn.MechanismState, out: object = None)" in rd.mass_matrix.__doc__
    assert qp.Problem.solve.__doc__.strip()
