"""Old path of :mod:`cogtf_bench.environments.core`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.environments import core as _new

moved.reexport(__name__, _new, globals())
