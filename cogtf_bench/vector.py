"""Moved to :mod:`cogtf_bench.environments.vector`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.environments import vector as _new

moved.reexport(__name__, _new, globals())
