"""Moved to :mod:`cogtf_bench.environments.carla_towns`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.environments import carla_towns as _new

moved.reexport(__name__, _new, globals())
