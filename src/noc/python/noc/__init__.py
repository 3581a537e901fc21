"""noc: fonts baked into neural outline caches, their SDF textures, atlases and text.

The work is done by the extension noc._noc (the C++ library through pybind11); this package
re-exports it. Its type stubs are noc/_noc.pyi."""
from noc import _noc
from noc._noc import *  # noqa: F401,F403 (the extension's public names are the package's)
from noc._noc import __version__  # noqa: F401

__doc__ = _noc.__doc__ or __doc__
__all__ = [name for name in dir(_noc) if not name.startswith("_")]

# The classes name the package, not the extension (noc.Pack, noc.Error in reprs and tracebacks).
for _name in __all__:
    _obj = getattr(_noc, _name)
    if isinstance(_obj, type):
        try:
            _obj.__module__ = "noc"
        except (AttributeError, TypeError):
            pass
del _name, _obj
