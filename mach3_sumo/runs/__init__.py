"""What the commands run: a batch evaluation (`evaluate`), suites, sweeps, layout comparisons, rendering an
episode, and attaching to a user's running SUMO."""
