"""Motion: planned and given trajectories, the simulation along them, the forward dynamics
integrated in time, tracking under force limits, and simulations streamed to files."""
