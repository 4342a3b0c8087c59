"""Forward-mode derivatives with the Dual scalar: directional derivatives of the dynamics at
(q + eps dq, v + eps dv), the scalar functions of robodyn.Dual (sin, cos, sqrt, exp, ...)."""
from ._robodyn import dual as _dual

globals().update({name: getattr(_dual, name) for name in dir(_dual) if not name.startswith("__")})
__all__ = [name for name in dir(_dual) if not name.startswith("_")]
