"""Old path of :mod:`cogtf_bench.driving.config`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.driving import config as _new

moved.reexport(__name__, _new, globals())
