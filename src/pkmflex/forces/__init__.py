"""Forces over the redundant actuators: the distributions, their exact per-sample solvers, the
chains that run them in the chunk loop, and the payload a machine can carry."""
