"""What an agent is and how one is loaded: the interface every driver implements and the agent
configs of agents/ (the data folder of the leaderboard rows).

``agent_files`` (the one reader of agents/*.yaml) < ``agent`` (``Agent``, the observation keys)
< ``config`` (which class drives a row, with which parameters), ``sb3`` (a Stable-Baselines3
policy as an agent). The drivers themselves live with their concern (control/, expert/,
evaluation/model_agent.py). Each module keeps its own layer (docs/design.md §2), so this file
imports nothing.
"""
