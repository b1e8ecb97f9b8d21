"""Moved to :mod:`cogtf_bench.environments.registration`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.environments import registration as _new

moved.reexport(__name__, _new, globals())
