"""Closed-loop evaluation: the leaderboard runner, learned driving agents, results files."""
