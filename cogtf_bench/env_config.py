"""Moved to :mod:`cogtf_bench.environments.config`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.environments import config as _new

moved.reexport(__name__, _new, globals())
