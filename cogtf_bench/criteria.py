"""Old path of :mod:`cogtf_bench.leaderboard.criteria`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.leaderboard import criteria as _new

moved.reexport(__name__, _new, globals())
