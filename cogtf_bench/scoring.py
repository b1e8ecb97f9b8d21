"""Old path of :mod:`cogtf_bench.leaderboard.scoring`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.leaderboard import scoring as _new

moved.reexport(__name__, _new, globals())
