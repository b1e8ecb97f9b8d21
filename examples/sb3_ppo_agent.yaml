# A Stable-Baselines3 policy as a leaderboard agent (examples/sb3_ppo.py writes the checkpoint):
#   cogtf-bench evaluate --agent examples/sb3_ppo_agent.yaml --checkpoint runs/sb3/ppo.zip ...
name: PPO (Stable-Baselines3, low-dimensional)
class: cogtf_bench.driving.sb3:SB3Agent
params: {algorithm: PPO}
