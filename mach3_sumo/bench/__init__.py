"""Benchmarks that print figures and ratios against baselines measured in the same run: `cosim`, `stack`,
`train` and `attach`, one module each (`mach3-sumo bench --part PART`)."""
