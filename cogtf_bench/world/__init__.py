"""The simulated world: towns, SUMO co-simulation, traffic, ego dynamics, scenarios."""
