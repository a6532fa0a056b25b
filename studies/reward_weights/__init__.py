"""The reward-weights study: the trade-off the default weights of RHES-v0 make over fixed loads."""
