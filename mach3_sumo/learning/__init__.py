"""The learned HLL: TD3 with local and global (GAT) twin critics, its replay buffer, checkpoints and training loop."""
