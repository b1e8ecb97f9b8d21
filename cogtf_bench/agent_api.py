"""Old path of :mod:`cogtf_bench.driving.agent`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.driving import agent as _new

moved.reexport(__name__, _new, globals())
