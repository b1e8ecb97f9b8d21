"""The privileged expert: a route follower that stops for lights, vehicles and pedestrians."""

from cogtf_bench.expert.agent import ExpertAgent, ExpertConfig

__all__ = ["ExpertAgent", "ExpertConfig"]
