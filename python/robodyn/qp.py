"""Parameterized QPs (Parametron.jl-style): describe once with a ProblemBuilder, freeze into a
Problem, re-solve every tick; parameters are Python functions called lazily at each solve."""
from ._robodyn import qp as _qp

globals().update({name: getattr(_qp, name) for name in dir(_qp) if not name.startswith("__")})
__all__ = [name for name in dir(_qp) if not name.startswith("_")]
