"""Old path of :mod:`cogtf_bench.environments.carla_towns`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.environments import carla_towns as _new

moved.reexport(__name__, _new, globals())
