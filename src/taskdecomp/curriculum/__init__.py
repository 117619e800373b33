"""Start states: where an episode begins (the plan starts, a reverse curriculum over the
sub-tasks)."""
