"""Old path of :mod:`cogtf_bench.environments.vector`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.environments import vector as _new

moved.reexport(__name__, _new, globals())
